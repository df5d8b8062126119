// crush: phase 3 of the cycle -- compatible energy update, end-of-step geometry and EOS, and in
// the same pass the time-step candidate and the failure checks (one reduction, one launch).
#include <cmath>
#include <cstdint>

#include "mesh/geometry.hpp"
#include "hydro/hydro.hpp"
#include "core/ordered_sum.hpp"

namespace crush {

namespace {

// The reduction's value: the smallest candidate and its location (zone * kLocStride + code).
// Ties go to the smaller location whatever order threads join in, so the dynamically scheduled
// launch names the same zone on any number of threads.
struct MinLocV {
  Real val;
  std::int64_t loc;
};
KOKKOS_INLINE_FUNCTION bool min_loc_better(Real v, std::int64_t loc, Real best_v, std::int64_t best_loc) {
  return v < best_v || (v == best_v && loc < best_loc);
}

// G: the geometry policy (geometry.hpp). RZ: the work of each node's force is weighted by the
// node's node_w (its true over its area mass), the volumes are per radian, and the deviator's hoop
// component is evolved from its own rate.
template <int G>
struct ZoneEnd {
  using Gm = crush::Geometry<G>;
  Mesh mesh;
  ZoneState zs;
  Real dt = 0.0, cfl = 0.0, cflv = 0.0;
  bool do_work = false, strength_fields = false;
  KOKKOS_INLINE_FUNCTION int mesh_zones() const { return mesh.num_zones; }

  // The end-of-step geometry of a zone, or of a pack of kSimdWidth zones (simd.hpp): positions,
  // step-averaged velocities, energy after the compatible work, area, corner areas, length
  // scale, density.
  template <class T>
  struct Geometry {
    QuadT<T> q;
    T ub[4], vb[4], e, area, ac[4], dl, rho;  // ac: corner volumes (planar) or areas (rz)
  };
  template <class T>
  KOKKOS_INLINE_FUNCTION void geometry(Geometry<T>& g, T e0, T m, const T fx[4], const T fy[4], const T w[4]) const {
    T work = fill<T>(0.0);
    if (do_work) {
      if constexpr (G == kRz)
        for (int k = 0; k < 4; ++k) work -= w[k] * (fx[k] * g.ub[k] + fy[k] * g.vb[k]);
      else
        for (int k = 0; k < 4; ++k) work -= fx[k] * g.ub[k] + fy[k] * g.vb[k];
    }
    g.e = e0;
    g.e += dt * work / m;
    g.area = Gm::zone_volume(g.q);
    // the corners are only checked for a positive size: in rz their planar areas (with the volume
    // checked > 0, r >= 0) tell the same, at a quarter of the cost of the four first moments
    if constexpr (G == kRz) corner_areas(g.q, g.ac);
    else Gm::corner_volumes(g.q, g.ac);
    g.dl = quad_char_length(g.q);
    g.rho = m / g.area;
  }

  // What the material of a zone (or of each lane) gives: pressure, sound speed^2 (with the
  // shear part), path slope, solid fraction, and the failure found, if any.
  template <class T>
  struct ZoneEos {
    T p, cs2, dpdrho, chi;
    IntT<T> fail;
  };
  // The failure, if any, of a zone with this geometry and material result (before strength).
  template <class T>
  KOKKOS_INLINE_FUNCTION static IntT<T> fail_code(T area, T e, const T ac[4], const MaterialResultT<T>& r) {
    IntT<T> fail{};
    const auto nan = mnot(mand(visfinite(area), visfinite(e)));  // a NaN/Inf node or energy
    fail = choose(nan, kFailNaN, fail);
    const auto neg = mand(mnot(nan), mnot(area > 0.0));
    fail = choose(neg, kFailNegativeArea, fail);
    const auto corners = mand(mand(ac[0] > 0.0, ac[1] > 0.0), mand(ac[2] > 0.0, ac[3] > 0.0));
    fail = choose(mand(mnot(mor(nan, neg)), mnot(corners)), kFailNegativeCorner, fail);
    fail = choose(mand(fail == 0, r.status != 0), kFailEosRange, fail);
    fail = choose(mand(fail == 0, r.converged == 0), kFailPorousSolve, fail);
    const auto finite = mand(visfinite(e), mand(visfinite(r.p), visfinite(r.cs2)));
    fail = choose(mand(fail == 0, mnot(finite)), kFailNaN, fail);
    return fail;
  }
  // EOS, porous solve, strength update and failure checks of zone z0 (T = Real) or of the pack of
  // zones from z0, all of material mat. Writes the strength state and the iteration counts.
  template <class T>
  KOKKOS_INLINE_FUNCTION ZoneEos<T> material(const Material& mat, const int z0, const int nz,
                                             const Geometry<T>& g) const {
    using IO = ZoneIO<T>;
    const T rho = g.rho;
    const MaterialResultT<T> r = material_update(mat, rho, g.e, IO::load(zs.zone_chi, z0, nz), dt);
    if (mat.porous.tau > 0.0) IO::store(zs.zone_chi_lag, z0, nz, r.chi_lag);
    IntT<T> fail = fail_code(g.area, g.e, g.ac, r);
    T cs2 = choose(r.cs2 > 0.0, r.cs2, 0.0);
    if (mat.strength.type != kYieldNone) {
      const auto ok = fail == 0;
      if (do_work && any_of(ok)) {
        // strain rate and spin from the step-averaged velocity on the half-step geometry
        QuadT<T> qh;
        for (int k = 0; k < 4; ++k)
          qh.x[k] = g.q.x[k] - 0.5 * dt * g.ub[k], qh.y[k] = g.q.y[k] - 0.5 * dt * g.vb[k];
        const VelGradT<T> vg = quad_velocity_gradient(qh, g.ub, g.vb);
        // planar: s_zz is the plane-strain closure (strength_update forms it), stored for output;
        // rz: s_zz is the hoop component, a state of its own
        DevStressT<T> s0{IO::load(zs.zone_sxx, z0, nz), IO::load(zs.zone_syy, z0, nz), IO::load(zs.zone_sxy, z0, nz)};
        const T eps = IO::load(zs.zone_eps_p, z0, nz);
        ReturnResultT<T> rr;
        if constexpr (G == kRz) {
          s0.zz = IO::load(zs.zone_szz, z0, nz);
          rr = strength_update_rz(mat.strength, s0, vg, rz_hoop_rate(qh, g.ub, g.vb), dt, r.p, eps);
        } else {
          rr = strength_update(mat.strength, s0, vg, dt, r.p, eps);
        }
        IO::store_if(zs.zone_sxx, z0, nz, ok, rr.s.xx);
        IO::store_if(zs.zone_syy, z0, nz, ok, rr.s.yy);
        IO::store_if(zs.zone_sxy, z0, nz, ok, rr.s.xy);
        IO::store_if(zs.zone_szz, z0, nz, ok, rr.s.zz);
        fail = choose(mand(ok, mnot(visfinite(rr.s.xx + rr.s.yy + rr.s.xy))), kFailNaN, fail);
        const auto plastic = mand(ok, rr.plastic != 0);
        if (any_of(plastic)) {
          IO::store_if(zs.zone_eps_p, z0, nz, plastic, eps + rr.deps_p);
          IO::store_if(zs.zone_wp, z0, nz, plastic, IO::load(zs.zone_wp, z0, nz) + rr.y * rr.deps_p / rho);
        }
      }
      cs2 += 4.0 * mat.strength.G / (3.0 * rho);  // longitudinal sound speed
    }
    IO::store_int(zs.zone_iters, z0, nz, r.iters);
    IO::max_int(zs.zone_iters_max, z0, nz, r.iters);
    return ZoneEos<T>{r.p, cs2, r.cs2_path, r.chi, fail};
  }

  // Time-step candidate of a zone (or pack): CFL on the length scale with the larger of the sound
  // speed and the viscosity's velocity scale, and the relative volume change. vol: 1 where the
  // volume limit is the smaller.
  template <class T>
  KOKKOS_INLINE_FUNCTION T dt_candidate(T dl, T cs, T du, T area, T area_old, T& vol) const {
    T sig = choose(du > cs, du, cs);
    sig = choose(sig > 1.0e-300, sig, 1.0e-300);
    T cand = cfl * dl / sig;
    vol = fill<T>(0.0);
    if (do_work) {
      // cflv dt / (|dA| / A_old), one divide
      const T da = vabs(area - area_old);
      const T dtv = cflv * dt * area_old / da;
      const auto lim = mand(mand(area_old > 0.0, da > 0.0), dtv < cand);
      cand = choose(lim, dtv, cand);
      vol = choose(lim, fill<T>(1.0), 0.0);
    }
    return cand;
  }
  KOKKOS_INLINE_FUNCTION static void keep_min(MinLocV& best, int z, int fail, Real cand, Real vol) {
    if (fail == kFailNone && !(cand > 0.0)) fail = kFailTangled;  // a negative length scale
    const int code = fail != kFailNone ? fail : (vol > 0.0 ? kDtVolume : kDtCfl);
    if (fail != kFailNone) cand = -static_cast<Real>(fail);
    const std::int64_t loc = static_cast<std::int64_t>(z) * kLocStride + code;
    if (min_loc_better(cand, loc, best.val, best.loc)) {
      best.val = cand;
      best.loc = loc;
    }
  }
  // the reduction (Kokkos 3.x joins through volatile references, 4.x through plain ones)
  using value_type = MinLocV;
  KOKKOS_INLINE_FUNCTION void init(MinLocV& v) const {
    v.val = 1.7976931348623157e308;
    v.loc = 9223372036854775807LL;
  }
  KOKKOS_INLINE_FUNCTION void join(MinLocV& d, const MinLocV& s) const {
    if (min_loc_better(s.val, s.loc, d.val, d.loc)) d.val = s.val, d.loc = s.loc;
  }
  KOKKOS_INLINE_FUNCTION void join(volatile MinLocV& d, const volatile MinLocV& s) const {
    if (min_loc_better(s.val, s.loc, d.val, d.loc)) d.val = s.val, d.loc = s.loc;
  }

#if CRUSH_HOST_SIMD
  // A block of several materials (or the last, partial block), zone by zone. Out of line: the
  // pack body's register allocation then does not carry this rarely taken path.
  __attribute__((noinline)) void mixed_block_material(const int z0, const int nz, const Geometry<VReal>& g,
                                                      ZoneEos<VReal>& r) const {
    for (int i = 0; i < kSimdWidth; ++i) {
      const int z = z0 + i < nz ? z0 + i : nz - 1;  // surplus lanes of the last block: never stored
      Geometry<Real> s;
      for (int k = 0; k < 4; ++k) {
        s.q.x[k] = g.q.x[k][i], s.q.y[k] = g.q.y[k][i];
        s.ub[k] = g.ub[k][i], s.vb[k] = g.vb[k][i], s.ac[k] = g.ac[k][i];
      }
      s.e = g.e[i], s.area = g.area[i], s.dl = g.dl[i], s.rho = g.rho[i];
      const ZoneEos<Real> ri = z0 + i < nz ? material(zs.materials(zs.zone_mat(z)), z, nz, s) : ZoneEos<Real>{};
      r.p[i] = ri.p, r.cs2[i] = ri.cs2, r.dpdrho[i] = ri.dpdrho, r.chi[i] = ri.chi, r.fail[i] = ri.fail;
    }
  }
  // block b: zones [b W, b W + W) in packs (the material too when the block is one material)
  KOKKOS_INLINE_FUNCTION void operator()(const int b, MinLocV& best) const {
    constexpr int W = kSimdWidth;
    const int nz = mesh_zones();
    const int z0 = b * W;
    Geometry<VReal> g;
    VReal fx[4], fy[4], w[4];
    // the fields this block reads, kPrefetchBlocks blocks ahead (simd.hpp)
    prefetch_block<4>(mesh.zone_nodes, z0);
    prefetch_block<4>(mesh.corner_fx, z0), prefetch_block<4>(mesh.corner_fy, z0);
    prefetch_block<1>(zs.zone_e, z0), prefetch_block<1>(zs.zone_mass, z0), prefetch_block<1>(zs.zone_area, z0), prefetch_block<1>(zs.zone_chi, z0);
    prefetch_block<1>(zs.zone_du, z0);
    if (strength_fields)
      prefetch_block<1>(zs.zone_sxx, z0), prefetch_block<1>(zs.zone_syy, z0), prefetch_block<1>(zs.zone_sxy, z0), prefetch_block<1>(zs.zone_eps_p, z0);
    const BlockNodes nodes = block_nodes(mesh.zone_nodes, z0, nz);
    gather_nodes(mesh.node_x, nodes, g.q.x);
    gather_nodes(mesh.node_y, nodes, g.q.y);
    gather_nodes(mesh.node_ubar, nodes, g.ub);
    gather_nodes(mesh.node_vbar, nodes, g.vb);
    for (int k = 0; k < 4; ++k) fx[k] = fy[k] = w[k] = splat(0.0);
    if (do_work) {
      load_corner_lanes(mesh.corner_fx, z0, nz, fx);
      load_corner_lanes(mesh.corner_fy, z0, nz, fy);
      if constexpr (G == kRz) gather_nodes(mesh.node_w, nodes, w);
    }
    geometry(g, load_lanes(zs.zone_e, z0, nz), load_lanes(zs.zone_mass, z0, nz), fx, fy, w);
    // the material: in packs when the block is one material, else zone by zone
    ZoneEos<VReal> r;
    const int mat0 = block_material(zs.zone_mat, z0, nz);
    if (mat0 >= 0)
      r = material(zs.materials(mat0), z0, nz, g);
    else
      mixed_block_material(z0, nz, g, r);
    const VReal p = r.p, cs2 = r.cs2, dpdrho = r.dpdrho, chi = r.chi;
    const VReal cs = vsqrt(cs2);
    const VReal area_old = load_lanes(zs.zone_area, z0, nz);
    store_lanes(zs.zone_area, z0, nz, g.area);
    store_lanes(zs.zone_rho, z0, nz, g.rho);
    store_lanes(zs.zone_e, z0, nz, g.e);
    store_lanes(zs.zone_p, z0, nz, p);
    store_lanes(zs.zone_cs, z0, nz, cs);
    store_lanes(zs.zone_dpdrho, z0, nz, dpdrho);  // slope along the zone's path, for the next half-step pressure
    store_lanes(zs.zone_chi, z0, nz, chi);
    VReal vol;
    const VReal cand = dt_candidate(g.dl, cs, load_lanes(zs.zone_du, z0, nz), g.area, area_old, vol);
    // only a failed lane or one at or below the best so far can change the minimum
    if (any_of(mor(r.fail != 0, cand <= best.val)))
      for (int i = 0; i < W && z0 + i < nz; ++i) keep_min(best, z0 + i, static_cast<int>(r.fail[i]), cand[i], vol[i]);
  }
#else
  KOKKOS_INLINE_FUNCTION void operator()(const int z, MinLocV& best) const {
    Geometry<Real> g;
    Real fx[4], fy[4], w[4];
    for (int k = 0; k < 4; ++k) {
      const int n = mesh.zone_nodes(z, k);
      g.q.x[k] = mesh.node_x(n);
      g.q.y[k] = mesh.node_y(n);
      g.ub[k] = mesh.node_ubar(n);
      g.vb[k] = mesh.node_vbar(n);
      fx[k] = do_work ? mesh.corner_fx(4 * z + k) : 0.0;
      fy[k] = do_work ? mesh.corner_fy(4 * z + k) : 0.0;
      w[k] = (G == kRz && do_work) ? mesh.node_w(n) : 0.0;
    }
    geometry(g, zs.zone_e(z), zs.zone_mass(z), fx, fy, w);
    const ZoneEos<Real> r = material(zs.materials(zs.zone_mat(z)), z, mesh_zones(), g);
    const Real cs = kmath::sqrt(r.cs2);
    const Real area_old = zs.zone_area(z);
    zs.zone_area(z) = g.area;
    zs.zone_rho(z) = g.rho;
    zs.zone_e(z) = g.e;
    zs.zone_p(z) = r.p;
    zs.zone_cs(z) = cs;
    zs.zone_dpdrho(z) = r.dpdrho;  // slope along the zone's path, for the next half-step pressure
    zs.zone_chi(z) = r.chi;
    Real vol;
    const Real cand = dt_candidate(g.dl, cs, zs.zone_du(z), g.area, area_old, vol);
    keep_min(best, z, r.fail, cand, vol);
  }
#endif
};

template <int G>
DtVote run_zone_end_g(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt, bool do_work,
                      const char* name) {
  ZoneEnd<G> f;
  f.mesh = mesh;
  f.zs = zs;
  f.dt = dt;
  f.cfl = hp.cfl;
  f.cflv = hp.cflv;
  f.do_work = do_work;
  f.strength_fields = hp.strength_fields;
  MinLocV best;
#if CRUSH_HOST_SIMD
  const int n = (mesh.num_zones + kSimdWidth - 1) / kSimdWidth;
#else
  const int n = mesh.num_zones;
#endif
  Kokkos::parallel_reduce(name, zone_policy(n), f, best);
  DtVote c;
  c.dt = best.val;
  c.id = mesh.zone_gid(static_cast<int>(best.loc / kLocStride));
  c.cause = static_cast<int>(best.loc % kLocStride);
  return c;
}

DtVote run_zone_end(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt, bool do_work,
                    const char* name) {
  require_geometry(hp);
  return hp.geometry == kRz ? run_zone_end_g<kRz>(mesh, zs, hp, dt, do_work, name)
                            : run_zone_end_g<kPlanar>(mesh, zs, hp, dt, do_work, name);
}

}  // namespace

DtVote zone_update(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt) {
  return run_zone_end(mesh, zs, hp, dt, true, "crush::zone_update");
}

DtVote zone_init(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp) {
  return run_zone_end(mesh, zs, hp, 0.0, false, "crush::zone_init");
}

Real total_kinetic_energy(const Mesh& mesh) {
  const auto nu = mesh.node_u, nv = mesh.node_v, nm = mesh.node_mass;
  OrderedSum sum;  // the same bits on any number of threads (core/ordered_sum.hpp)
  return sum("crush::kinetic_energy", mesh.num_nodes,
             KOKKOS_LAMBDA(const int n)->Real { return 0.5 * nm(n) * (nu(n) * nu(n) + nv(n) * nv(n)); });
}

Real total_internal_energy(const ZoneState& zs) {
  const auto zm = zs.zone_mass, ze = zs.zone_e;
  const int nz = static_cast<int>(zm.extent(0));
  OrderedSum sum;
  return sum("crush::internal_energy", nz, KOKKOS_LAMBDA(const int z)->Real { return zm(z) * ze(z); });
}

}  // namespace crush
