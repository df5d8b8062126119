// The host SIMD packs (simd.hpp) evaluate kSimdWidth zones in one call of the same templated
// geometry and viscosity functions the GPU runs per zone. Every lane must equal the scalar call
// bit for bit -- on quads at rest, compressing, expanding, sheared, with a collapsed edge or a
// repeated node -- or the host and GPU builds would drift apart (and the nightly would not know
// which one is right).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "eos.hpp"
#include "viscosity.hpp"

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
    const Lanes L = make_lanes(g, trial);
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
  for (int k = 0; k < 4; ++k) {
    const VInt n = gather_int(zn.data() + k, 4);
    for (int i = 0; i < kSimdWidth; ++i) EXPECT_EQ(n[i], zn[4 * i + k]);
  }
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

TEST(SimdPack, PartialLastBlockRepeatsTheLastZone) {
  const int n = kSimdWidth + 3;  // block 1 holds 3 zones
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
#else
TEST(SimdPack, IdealGasLanesEqualScalarBitForBit) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, PartialLastBlockRepeatsTheLastZone) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, GathersAndCornerTransposes) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, GeometryLanesEqualScalarBitForBit) { GTEST_SKIP() << "no host SIMD packs in this build"; }
TEST(SimdPack, ViscosityLanesEqualScalarBitForBit) { GTEST_SKIP() << "no host SIMD packs in this build"; }
#endif
