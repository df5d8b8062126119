// The host SIMD packs (simd.hpp) evaluate kSimdWidth zones in one call of the same templated
// geometry, viscosity, EOS, porous and strength functions the GPU runs per zone. Every lane must equal the scalar call
// bit for bit -- on quads at rest, compressing, expanding, sheared, with a collapsed edge or a
// repeated node -- or the host and GPU builds would drift apart (and the nightly would not know
// which one is right).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "materials/eos.hpp"
#include "materials/material.hpp"
#include "materials/strength.hpp"
#include "sugar_constants.hpp"
#include "hydro/viscosity.hpp"

using namespace crush;

#if CRUSH_HOST_SIMD
namespace {
std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
struct Lanes {
  Quad q[kSimdWidth];
  double u[kSimdWidth][4], v[kSimdWidth][4];
};
// lane i gets case (seed + i) % 6
Lanes make_lanes(std::mt19937& g, int seed) {
  std::uniform_real_distribution<double> d(-0.2, 0.2), s(-1.0, 1.0);
  Lanes L;
  for (int i = 0; i < kSimdWidth; ++i) {
    Quad& q = L.q[i];
    const double bx[4] = {0, 1, 1, 0}, by[4] = {0, 0, 1, 1};
    for (int k = 0; k < 4; ++k) q.x[k] = bx[k] + d(g), q.y[k] = by[k] + d(g);
    const int c = (seed + i) % 6;
    for (int k = 0; k < 4; ++k) {
      const double cx = q.x[k] - 0.5, cy = q.y[k] - 0.5;
      switch (c) {
        case 0: L.u[i][k] = L.v[i][k] = 0.0; break;                           // at rest
        case 1: L.u[i][k] = -cx + 0.1 * s(g), L.v[i][k] = -cy + 0.1 * s(g); break;  // compressing
        case 2: L.u[i][k] = cx, L.v[i][k] = cy; break;                        // expanding
        case 3: L.u[i][k] = s(g), L.v[i][k] = s(g); break;                    // random (shear)
        case 4: L.u[i][k] = -cx, L.v[i][k] = 0.0; break;                      // 1D compression
        default: L.u[i][k] = -cx * s(g), L.v[i][k] = -cy * s(g); break;
      }
    }
    if ((seed + i) % 7 == 3) q.x[2] = q.x[1], q.y[2] = q.y[1];  // collapsed edge (a triangle)
  }
  return L;
}
void pack(const Lanes& L, QuadT<VReal>& q, VReal u[4], VReal v[4]) {
  for (int i = 0; i < kSimdWidth; ++i)
    for (int k = 0; k < 4; ++k) {
      q.x[k][i] = L.q[i].x[k], q.y[k][i] = L.q[i].y[k];
      u[k][i] = L.u[i][k], v[k][i] = L.v[i][k];
    }
}
}  // namespace

TEST(SimdPack, GeometryLanesEqualScalarBitForBit) {
  std::mt19937 g(11);
  for (int trial = 0; trial < 300; ++trial) {
    Lanes L = make_lanes(g, trial);
    // every third pack has a tangled lane (a dart: one side triangle of negative area, so a
    // negative characteristic length)
    if (trial % 3 == 0) L.q[trial % kSimdWidth].x[2] = 0.3, L.q[trial % kSimdWidth].y[2] = 0.3;
    QuadT<VReal> q;
    VReal u[4], v[4];
    pack(L, q, u, v);
    const VReal a = quad_area(q), dl = quad_char_length(q);
    VReal ac[4], gx[4], gy[4], dp[4], fx[4], fy[4];
    corner_areas(q, ac);
    quad_area_gradient(q, gx, gy);
    for (int k = 0; k < 4; ++k) dp[k] = u[k], fx[k] = fy[k] = splat(0.0);
    add_corner_pressure_forces(q, dp, fx, fy);
    for (int i = 0; i < kSimdWidth; ++i) {
      const Quad& s = L.q[i];
      ASSERT_EQ(bits(a[i]), bits(quad_area(s)));
      ASSERT_EQ(bits(dl[i]), bits(quad_char_length(s))) << "lane " << i << " trial " << trial;
      double sac[4], sgx[4], sgy[4], sfx[4] = {0, 0, 0, 0}, sfy[4] = {0, 0, 0, 0};
      corner_areas(s, sac);
      quad_area_gradient(s, sgx, sgy);
      add_corner_pressure_forces(s, L.u[i], sfx, sfy);
      for (int k = 0; k < 4; ++k) {
        ASSERT_EQ(bits(ac[k][i]), bits(sac[k]));
        ASSERT_EQ(bits(gx[k][i]), bits(sgx[k]));
        ASSERT_EQ(bits(gy[k][i]), bits(sgy[k]));
        ASSERT_EQ(bits(fx[k][i]), bits(sfx[k]));
        ASSERT_EQ(bits(fy[k][i]), bits(sfy[k]));
      }
    }
  }
}

TEST(SimdPack, ViscosityLanesEqualScalarBitForBit) {
  std::mt19937 g(12);
  int compressing = 0;
  for (int kind = 0; kind < 2; ++kind)
    for (int trial = 0; trial < 300; ++trial) {
      const Lanes L = make_lanes(g, trial);
      QuadT<VReal> q;
      VReal u[4], v[4], fx[4], fy[4];
      pack(L, q, u, v);
      VReal rho, cs;
      for (int i = 0; i < kSimdWidth; ++i) rho[i] = 1.0 + 0.1 * i, cs[i] = 0.5 + 0.05 * i;
      for (int k = 0; k < 4; ++k) fx[k] = splat(0.01 * k), fy[k] = splat(-0.02 * k);
      const ViscosityOutT<VReal> o = kind == 0 ? tensor_viscosity(q, u, v, rho, cs, 0.1, 1.0, 5.0 / 3.0, fx, fy)
                                               : edge_viscosity(q, u, v, rho, cs, 0.1, 1.0, 5.0 / 3.0, fx, fy);
      for (int i = 0; i < kSimdWidth; ++i) {
        double sfx[4], sfy[4];
        for (int k = 0; k < 4; ++k) sfx[k] = 0.01 * k, sfy[k] = -0.02 * k;
        const ViscosityOut so = kind == 0 ? tensor_viscosity(L.q[i], L.u[i], L.v[i], rho[i], cs[i], 0.1, 1.0,
                                                             5.0 / 3.0, sfx, sfy)
                                          : edge_viscosity(L.q[i], L.u[i], L.v[i], rho[i], cs[i], 0.1, 1.0,
                                                           5.0 / 3.0, sfx, sfy);
        compressing += so.q > 0.0;
        ASSERT_EQ(bits(o.q[i]), bits(so.q)) << "kind " << kind << " lane " << i << " trial " << trial;
        ASSERT_EQ(bits(o.du[i]), bits(so.du));
        for (int k = 0; k < 4; ++k) {
          ASSERT_EQ(bits(fx[k][i]), bits(sfx[k])) << "kind " << kind << " lane " << i << " trial " << trial;
          ASSERT_EQ(bits(fy[k][i]), bits(sfy[k]));
        }
      }
    }
  EXPECT_GT(compressing, 600);  // the cases really exercise the viscous branch
}
TEST(SimdPack, GathersAndCornerTransposes) {
  std::vector<double> field(64 * kSimdWidth), corners(4 * kSimdWidth);
  for (std::size_t j = 0; j < field.size(); ++j) field[j] = 1.0 + 0.5 * j;
  for (std::size_t j = 0; j < corners.size(); ++j) corners[j] = -3.0 + 0.25 * j;
  // ids: consecutive, scattered, repeated
  VInt ids[3];
  for (int i = 0; i < kSimdWidth; ++i) ids[0][i] = 7 + i, ids[1][i] = (13 * i + 5) % (64 * kSimdWidth), ids[2][i] = 3;
  EXPECT_TRUE(consecutive(ids[0]));
  EXPECT_FALSE(consecutive(ids[1]));
  EXPECT_FALSE(consecutive(ids[2]));
  for (const VInt& id : ids) {
    const VReal a = gather(field.data(), id), b = gather(field.data(), id, consecutive(id));
    for (int i = 0; i < kSimdWidth; ++i) {
      EXPECT_EQ(a[i], field[id[i]]);
      EXPECT_EQ(b[i], field[id[i]]);
    }
  }
  std::vector<int> zn(4 * kSimdWidth);
  for (std::size_t j = 0; j < zn.size(); ++j) zn[j] = static_cast<int>(100 + j);
  VInt corner_ids[4];
  load_corner_ids(zn.data(), corner_ids);  // the corner node ids of a block
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < kSimdWidth; ++i) EXPECT_EQ(corner_ids[k][i], zn[4 * i + k]) << "corner " << k << " lane " << i;
  VReal c[4];
  load_corners(corners.data(), c);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < kSimdWidth; ++i) EXPECT_EQ(c[k][i], corners[4 * i + k]) << "corner " << k << " lane " << i;
  std::vector<double> back(4 * kSimdWidth, 0.0);
  store_corners(back.data(), c);
  EXPECT_EQ(back, corners);
}
TEST(SimdPack, IdealGasLanesEqualScalarBitForBit) {
  EosParams m;
  m.gamma = 5.0 / 3.0;
  VReal rho, e;
  for (int i = 0; i < kSimdWidth; ++i) rho[i] = 0.3 + 0.7 * i, e[i] = (i % 3 == 2 ? -0.1 : 0.05) * (i + 1);
  const EosResultT<VReal> r = ideal_gas_eval(m, rho, e);
  for (int i = 0; i < kSimdWidth; ++i) {
    const EosResult s = ideal_gas_eval(m, rho[i], e[i]);
    EXPECT_EQ(bits(r.p[i]), bits(s.p));
    EXPECT_EQ(bits(r.cs2[i]), bits(s.cs2));  // clamped to 0 where e < 0
    EXPECT_EQ(bits(r.dpdrho[i]), bits(s.dpdrho));
    EXPECT_EQ(bits(r.dpde[i]), bits(s.dpde));
  }
}

// load_pack / store_pack (one vector move each, unaligned): every lane, at every offset within a
// cache line, and a store touches exactly its kSimdWidth doubles.
TEST(SimdPack, WholePackMovesAtAnyOffset) {
  std::vector<double> field(4 * kSimdWidth);
  for (std::size_t j = 0; j < field.size(); ++j) field[j] = 0.75 * j - 2.0;
  for (int off = 0; off < kSimdWidth; ++off) {
    const VReal a = load_pack(field.data() + off);
    for (int i = 0; i < kSimdWidth; ++i) EXPECT_EQ(a[i], field[off + i]) << "offset " << off << " lane " << i;
    std::vector<double> out(field.size(), -7.0);
    store_pack(out.data() + off, a + 1.0);
    for (int j = 0; j < static_cast<int>(out.size()); ++j)
      EXPECT_EQ(out[j], j >= off && j < off + kSimdWidth ? field[j] + 1.0 : -7.0) << "offset " << off << " index " << j;
  }
}
TEST(SimdPack, PartialLastBlockRepeatsTheLastZone) {
  const int n = kSimdWidth + kSimdWidth / 2;  // block 1 is partial: half a block (also for 2 lanes)
  Kokkos::View<int* [4], Kokkos::LayoutRight, Kokkos::HostSpace> zn("zn", n);
  Kokkos::View<double*, Kokkos::HostSpace> node("node", 4 * n), corner("corner", 4 * n);
  for (int z = 0; z < n; ++z)
    for (int k = 0; k < 4; ++k) zn(z, k) = 4 * z + (k * 3) % 4, corner(4 * z + k) = 10.0 * z + k;
  for (int j = 0; j < 4 * n; ++j) node(j) = 0.5 * j;
  const int z0 = kSimdWidth;
  const BlockNodes b = block_nodes(zn, z0, n);
  VReal x[4], c[4];
  gather_nodes(node, b, x);
  load_corner_lanes(corner, z0, n, c);
  for (int i = 0; i < kSimdWidth; ++i) {
    const int z = z0 + i < n ? z0 + i : n - 1;
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(x[k][i], node(zn(z, k)));
      EXPECT_EQ(c[k][i], corner(4 * z + k));
    }
  }
  for (int k = 0; k < 4; ++k) c[k] = c[k] + 1000.0;
  store_corner_lanes(corner, z0, n, c);  // writes the 3 real zones only
  for (int z = 0; z < n; ++z)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(corner(4 * z + k), 10.0 * z + k + (z >= z0 ? 1000.0 : 0.0));
}

// The mask tests and the block I/O the zone update writes its state with (AVX-512: one mask test,
// one masked / narrowing store): every mask of the lanes, full blocks and a partial last block.
TEST(SimdPack, MaskTestsAndBlockStores) {
  const int n = 2 * kSimdWidth + kSimdWidth / 2;  // two full blocks and a partial one
  Kokkos::View<double*, Kokkos::HostSpace> f("f", n);
  Kokkos::View<int*, Kokkos::HostSpace> it("it", n), mx("mx", n), mat("mat", n);
  for (unsigned bitsm = 0; bitsm < (1u << kSimdWidth); ++bitsm) {
    VMask m;
    int count = 0;
    for (int i = 0; i < kSimdWidth; ++i) m[i] = (bitsm >> i) & 1u ? -1 : 0, count += (bitsm >> i) & 1u;
    ASSERT_EQ(lane_bits(m), bitsm);
    ASSERT_EQ(any_of(m), bitsm != 0);
    ASSERT_EQ(count_of(m), count);
    for (const int z0 : {0, kSimdWidth, 2 * kSimdWidth}) {
      VReal x;
      VMask k;
      for (int z = 0; z < n; ++z) f(z) = -1.0, it(z) = -7, mx(z) = 3, mat(z) = 2;
      for (int i = 0; i < kSimdWidth; ++i) x[i] = 10.0 + i, k[i] = (i * 5 + bitsm) % 7;  // counts 0..6
      ZoneIO<VReal>::store_if(f, z0, n, m, x);
      ZoneIO<VReal>::store_int(it, z0, n, k);
      ZoneIO<VReal>::max_int(mx, z0, n, k);
      for (int z = 0; z < n; ++z) {
        const int i = z - z0;
        const bool in = i >= 0 && i < kSimdWidth;
        ASSERT_EQ(f(z), in && ((bitsm >> i) & 1u) ? 10.0 + i : -1.0) << "store_if z0 " << z0 << " z " << z;
        ASSERT_EQ(it(z), in ? static_cast<int>(k[i]) : -7) << "store_int z0 " << z0 << " z " << z;
        ASSERT_EQ(mx(z), in && k[i] > 3 ? static_cast<int>(k[i]) : 3) << "max_int z0 " << z0 << " z " << z;
      }
      // one material, unless lane i of the block differs (a partial block is never "one material")
      const bool full = z0 + kSimdWidth <= n;
      ASSERT_EQ(block_material(mat, z0, n), full ? 2 : -1);
      if (full && bitsm < static_cast<unsigned>(kSimdWidth)) {
        mat(z0 + static_cast<int>(bitsm)) = 5;
        ASSERT_EQ(block_material(mat, z0, n), -1) << "lane " << bitsm;
      }
    }
  }
}

namespace {
VReal lanes_of(const std::vector<double>& a, int i0) {  // a[i0 + i], wrapping around
  VReal r;
  for (int i = 0; i < kSimdWidth; ++i) r[i] = a[(i0 + i) % a.size()];
  return r;
}
}  // namespace

TEST(SimdPack, MieGruneisenLanesEqualScalarBitForBit) {
  const EosParams m = crush_test::sugar_solid();
  std::vector<double> rho, e;
  for (int i = 0; i < 61; ++i) {  // tension, compression, and beyond the Hugoniot's validity (rho > 3.16)
    rho.push_back(1.0 + 0.04 * i);
    e.push_back(i % 4 == 0 ? 0.0 : 1e-3 * ((i * 7) % 11) - 2e-3);
  }
  int out_of_range = 0;
  for (int i0 = 0; i0 < 61; ++i0) {
    const VReal r = lanes_of(rho, i0), en = lanes_of(e, 3 * i0);
    const EosResultT<VReal> pr = eos_eval(m, r, en);
    const VReal eta = 1.0 - m.rho0 / r;
    const MgPressureT<VReal> pe = mie_gruneisen_p_eta(m, eta, en);
    for (int i = 0; i < kSimdWidth; ++i) {
      const EosResult s = eos_eval(m, r[i], en[i]);
      const MgPressureT<double> se = mie_gruneisen_p_eta(m, eta[i], en[i]);
      ASSERT_EQ(bits(pr.p[i]), bits(s.p)) << r[i];
      ASSERT_EQ(bits(pr.cs2[i]), bits(s.cs2));
      ASSERT_EQ(bits(pr.dpdrho[i]), bits(s.dpdrho));
      ASSERT_EQ(bits(pr.dpde[i]), bits(s.dpde));
      ASSERT_EQ(pr.status[i], s.status);
      ASSERT_EQ(bits(pe.p[i]), bits(se.p));
      ASSERT_EQ(bits(pe.dpdeta[i]), bits(se.dpdeta));
      ASSERT_EQ(pe.status[i], se.status);
      out_of_range += s.status != kEosOk;
    }
  }
  EXPECT_GT(out_of_range, 10);
}

// The MK solve in lock step: lanes that start at rest, compact from chi_ref or from a partly
// compacted state, end near full density (the 1 - chi variable), or run out of iterations, mixed
// in one pack, each give the bits of their own one-zone solve.
TEST(SimdPack, PorousSolveLanesEqualScalarBitForBit) {
  const EosParams solid = crush_test::sugar_solid();
  // variants 4, 5: MK and P-alpha with rate-dependent compaction (tau 0.01 us over a 0.003 us step)
  for (int variant = 0; variant < 6; ++variant) {
    Material mat;
    mat.eos = solid;
    PorousParams& m = mat.porous;
    const double dt = variant >= 4 ? 0.003 : 0.0;
    if (variant >= 4) m.tau = 0.01;
    if (variant < 3 || variant == 4) {
      m.type = kPorousMK;
      m.p_c = 1.18e-3, m.chi_ref = 0.65, m.p_ref = 1e-6, m.v_ref = 1 / 1.5805;
      m.reversible = variant == 1;
      if (variant == 2) m.max_iter = 2;  // some lanes do not converge
      mk_prepare(m);
    } else {
      m.type = kPorousPAlpha;
      m.alpha0 = 1 / 0.65, m.p_e = 1e-6, m.p_sat = 3e-3;
    }
    std::vector<double> rho, e, chi_old;
    for (int i = 0; i < 97; ++i) {
      rho.push_back(0.65 * 1.5805 * (0.98 + 0.0075 * i));  // expanded to beyond full density
      e.push_back(i % 5 == 0 ? 0.0 : 2e-5 * ((i * 13) % 17));
      chi_old.push_back(i % 3 == 0 ? 0.65 : (i % 3 == 1 ? 0.7 + 0.0029 * i : 1.0 - 1e-9 * (i + 1)));
    }
    int iterated = 0, mixed = 0, unconverged = 0, phi_branch = 0, lagging = 0;
    for (int i0 = 0; i0 < 97; ++i0) {
      const VReal r = lanes_of(rho, i0), en = lanes_of(e, 5 * i0), c0 = lanes_of(chi_old, 7 * i0);
      const MaterialResultT<VReal> pr = material_update(mat, r, en, c0, dt);
      int lo = 1000, hi = -1;
      for (int i = 0; i < kSimdWidth; ++i) {
        const MaterialResult s = material_update(mat, r[i], en[i], c0[i], dt);
        ASSERT_EQ(bits(pr.p[i]), bits(s.p)) << "variant " << variant << " rho " << r[i] << " e " << en[i] << " chi0 " << c0[i];
        ASSERT_EQ(bits(pr.chi[i]), bits(s.chi));
        ASSERT_EQ(bits(pr.cs2[i]), bits(s.cs2));
        ASSERT_EQ(bits(pr.cs2_path[i]), bits(s.cs2_path));
        ASSERT_EQ(bits(pr.cs2_eq[i]), bits(s.cs2_eq));
        ASSERT_EQ(bits(pr.chi_lag[i]), bits(s.chi_lag));
        ASSERT_EQ(pr.iters[i], s.iters);
        ASSERT_EQ(pr.converged[i], s.converged);
        ASSERT_EQ(pr.status[i], s.status);
        iterated += s.iters > 0, unconverged += !s.converged, phi_branch += s.chi > 0.99, lagging += s.chi_lag < 0.0;
        lo = std::min(lo, s.iters), hi = std::max(hi, s.iters);
      }
      mixed += hi > lo;
    }
    printf("variant %d: %d iterated, %d mixed packs, %d unconverged, %d near full density\n", variant, iterated, mixed, unconverged, phi_branch);
    EXPECT_GT(iterated, 12 * kSimdWidth) << variant;
    EXPECT_GT(mixed, kSimdWidth > 2 ? 20 : 5) << variant;  // packs whose lanes needed different iteration counts
    if (variant < 3 || variant == 4) EXPECT_GT(phi_branch, 2 * kSimdWidth) << variant;
    if (variant == 2) EXPECT_GT(unconverged, kSimdWidth);
    if (variant >= 4) EXPECT_GT(lagging, 4 * kSimdWidth) << variant;  // the relaxation did act
  }
}

TEST(SimdPack, StrengthLanesEqualScalarBitForBit) {
  std::mt19937 g(13);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int type = kYieldConstant; type <= kYieldPressure; ++type) {
    StrengthParams m;
    m.type = type;
    m.G = 0.1, m.y0 = 2e-3, m.h = 0.05, m.y_max = 3e-3;  // the cap is reached within some steps
    m.a = 1e-4, m.b = 0.132, m.c = 1.9e-3, m.d = 1e-4;
    int plastic = 0;
    for (int trial = 0; trial < 200; ++trial) {
      DevStressT<VReal> s0;
      VelGradT<VReal> vg;
      VReal p, eps;
      for (int i = 0; i < kSimdWidth; ++i) {
        s0.xx[i] = 2e-3 * d(g), s0.yy[i] = 2e-3 * d(g), s0.xy[i] = 1e-3 * d(g);
        vg.dudx[i] = 0.05 * d(g), vg.dudy[i] = 0.05 * d(g), vg.dvdx[i] = 0.05 * d(g), vg.dvdy[i] = 0.05 * d(g);
        p[i] = 2e-3 + 1e-3 * d(g), eps[i] = 0.01 * (1 + d(g));
      }
      const ReturnResultT<VReal> r = strength_update(m, s0, vg, 0.1, p, eps);
      for (int i = 0; i < kSimdWidth; ++i) {
        const VelGrad gi{vg.dudx[i], vg.dudy[i], vg.dvdx[i], vg.dvdy[i]};
        const ReturnResult s = strength_update(m, DevStress{s0.xx[i], s0.yy[i], s0.xy[i]}, gi, 0.1, p[i], eps[i]);
        ASSERT_EQ(bits(r.s.xx[i]), bits(s.s.xx)) << "type " << type << " trial " << trial << " lane " << i;
        ASSERT_EQ(bits(r.s.yy[i]), bits(s.s.yy));
        ASSERT_EQ(bits(r.s.xy[i]), bits(s.s.xy));
        ASSERT_EQ(bits(r.deps_p[i]), bits(s.deps_p));
        ASSERT_EQ(bits(r.y[i]), bits(s.y));
        ASSERT_EQ(r.plastic[i], s.plastic);
        plastic += s.plastic;
      }
    }
    printf("yield type %d: %d of %d lanes plastic\n", type, plastic, 200 * kSimdWidth);
    EXPECT_GT(plastic, 200 * kSimdWidth / 10) << type;
    EXPECT_LT(plastic, 200 * kSimdWidth * 9 / 10) << type;  // and some lanes stay elastic
  }
}
#else
TEST(SimdPack, MieGruneisenLanesEqualScalarBitForBit) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, PorousSolveLanesEqualScalarBitForBit) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, StrengthLanesEqualScalarBitForBit) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, IdealGasLanesEqualScalarBitForBit) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, WholePackMovesAtAnyOffset) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, PartialLastBlockRepeatsTheLastZone) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, MaskTestsAndBlockStores) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, GathersAndCornerTransposes) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, GeometryLanesEqualScalarBitForBit) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, ViscosityLanesEqualScalarBitForBit) { GTEST_SKIP() << "no host SIMD packs in this build"; }
#endif
