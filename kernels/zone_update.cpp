// crush: phase 3 of the cycle -- compatible energy update, end-of-step geometry and EOS, and in
// the same pass the time-step candidate and the failure checks (one reduction, one launch).
#include <cmath>

#include "geometry.hpp"
#include "hydro.hpp"

namespace crush {

namespace {

using MinLocT = Kokkos::MinLoc<Real, int>;
using MinLocV = typename MinLocT::value_type;

struct ZoneEnd {
  ZoneNodes zn;
  View1<Real> nx, ny, nub, nvb, cfx, cfy;
  View1<int> zmat;
  View1<Real> zmass, zarea, zrho, ze, zp, zcs, zdp, zdu, zchi;
  View1<int> zit, zitmax;
  View1<Real> sxx, syy, sxy, zeps, zwp;
  Kokkos::View<Material*, MemSpace> mats;
  Real dt, cfl, cflv;
  bool do_work;

  // The end-of-step geometry of a zone, or of a pack of kSimdWidth zones (simd.hpp): positions,
  // step-averaged velocities, energy after the compatible work, area, corner areas, length
  // scale, density.
  template <class T>
  struct Geometry {
    QuadT<T> q;
    T ub[4], vb[4], e, area, ac[4], dl, rho;
  };
  template <class T>
  KOKKOS_INLINE_FUNCTION void geometry(Geometry<T>& g, T e0, T m, const T fx[4], const T fy[4]) const {
    T work = fill<T>(0.0);
    if (do_work)
      for (int k = 0; k < 4; ++k) work -= fx[k] * g.ub[k] + fy[k] * g.vb[k];
    g.e = e0;
    g.e += dt * work / m;
    g.area = quad_area(g.q);
    corner_areas(g.q, g.ac);
    g.dl = quad_char_length(g.q);
    g.rho = m / g.area;
  }

  // What the material of one zone gives: pressure, sound speed^2 (with the shear part),
  // path slope, solid fraction, and the failure found, if any.
  struct ZoneEos {
    Real p, cs2, dpdrho, chi;
    int fail;
  };
  // EOS, porous solve, strength update and failure checks of zone z (per zone: the material is
  // the zone's). Writes the strength state and the iteration counts.
  // The failure, if any, of a zone with this geometry and material result (before strength).
  KOKKOS_INLINE_FUNCTION static int fail_code(Real area, Real e, const Real ac[4], const MaterialResult& r) {
    int fail = kFailNone;
    if (!(kmath::isfinite(area) && kmath::isfinite(e))) fail = kFailNaN;  // a NaN/Inf node or energy
    else if (!(area > 0.0)) fail = kFailNegativeArea;
    else if (!(ac[0] > 0.0 && ac[1] > 0.0 && ac[2] > 0.0 && ac[3] > 0.0)) fail = kFailNegativeCorner;
    if (fail == kFailNone && r.status != kEosOk) fail = kFailEosRange;
    if (fail == kFailNone && !r.converged) fail = kFailPorousSolve;
    if (fail == kFailNone && !(kmath::isfinite(e) && kmath::isfinite(r.p) && kmath::isfinite(r.cs2)))
      fail = kFailNaN;
    return fail;
  }
  KOKKOS_INLINE_FUNCTION ZoneEos material(const int z, const Geometry<Real>& g) const {
    const Real rho = g.rho;
    const Material& mat = mats(zmat(z));
    const MaterialResult r = material_update(mat, rho, g.e, zchi(z));
    int fail = fail_code(g.area, g.e, g.ac, r);
    Real cs2 = r.cs2 > 0.0 ? r.cs2 : 0.0;
    if (mat.strength.type != kYieldNone) {
      if (do_work && fail == kFailNone) {
        // strain rate and spin from the step-averaged velocity on the half-step geometry
        Quad qh;
        for (int k = 0; k < 4; ++k)
          qh.x[k] = g.q.x[k] - 0.5 * dt * g.ub[k], qh.y[k] = g.q.y[k] - 0.5 * dt * g.vb[k];
        const VelGrad vg = quad_velocity_gradient(qh, g.ub, g.vb);
        DevStress s0;
        s0.xx = sxx(z), s0.yy = syy(z), s0.xy = sxy(z);
        const ReturnResult rr = strength_update(mat.strength, s0, vg, dt, r.p, zeps(z));
        sxx(z) = rr.s.xx, syy(z) = rr.s.yy, sxy(z) = rr.s.xy;
        if (!kmath::isfinite(rr.s.xx + rr.s.yy + rr.s.xy)) fail = kFailNaN;
        if (rr.plastic) {
          zeps(z) += rr.deps_p;
          zwp(z) += rr.y * rr.deps_p / rho;
        }
      }
      cs2 += 4.0 * mat.strength.G / (3.0 * rho);  // longitudinal sound speed
    }
    zit(z) = r.iters;
    if (r.iters > zitmax(z)) zitmax(z) = r.iters;
    return ZoneEos{r.p, cs2, r.cs2_path, r.chi, fail};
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
      const T dvov = vabs(area - area_old) / area_old;
      const T dtv = cflv * dt / dvov;
      const auto lim = mand(mand(area_old > 0.0, dvov > 0.0), dtv < cand);
      cand = choose(lim, dtv, cand);
      vol = choose(lim, fill<T>(1.0), 0.0);
    }
    return cand;
  }
  KOKKOS_INLINE_FUNCTION static void keep_min(MinLocV& best, int z, int fail, Real cand, Real vol) {
    const int code = fail != kFailNone ? fail : (vol > 0.0 ? kDtVolume : kDtCfl);
    if (fail != kFailNone) cand = -static_cast<Real>(fail);
    if (cand < best.val) {
      best.val = cand;
      best.loc = z * kLocStride + code;
    }
  }

#if CRUSH_HOST_SIMD
  // block b: zones [b W, b W + W) in packs, except the material, which is zone by zone
  KOKKOS_INLINE_FUNCTION void operator()(const int b, MinLocV& best) const {
    constexpr int W = kSimdWidth;
    const int nz = static_cast<int>(zmass.extent(0));
    const int z0 = b * W;
    Geometry<VReal> g;
    VReal fx[4], fy[4];
    const BlockNodes nodes = block_nodes(zn, z0, nz);
    gather_nodes(nx, nodes, g.q.x);
    gather_nodes(ny, nodes, g.q.y);
    gather_nodes(nub, nodes, g.ub);
    gather_nodes(nvb, nodes, g.vb);
    for (int k = 0; k < 4; ++k) fx[k] = fy[k] = splat(0.0);
    if (do_work) {
      load_corner_lanes(cfx, z0, nz, fx);
      load_corner_lanes(cfy, z0, nz, fy);
    }
    geometry(g, load_lanes(ze, z0, nz), load_lanes(zmass, z0, nz), fx, fy);
    VReal p = g.e, cs2 = g.e, dpdrho = g.e, chi = g.e;
    int fail[W];
    // a full block of one ideal gas (no porosity, no strength): the EOS in packs too
    const int mat0 = zmat(z0);
    bool gas = z0 + W <= nz;
    for (int i = 1; i < W && gas; ++i) gas = zmat(z0 + i) == mat0;
    const Material& m0 = mats(mat0);
    gas = gas && m0.eos.type == kEosIdealGas && m0.porous.type == kPorousNone && m0.strength.type == kYieldNone;
    if (gas) {
      const EosResultT<VReal> r = ideal_gas_eval(m0.eos, g.rho, g.e);
      p = r.p;
      dpdrho = r.cs2;  // material_update: the path slope of a plain EOS is its cs^2
      cs2 = choose(r.cs2 > 0.0, r.cs2, 0.0);
      chi = splat(1.0);
      for (int i = 0; i < W; ++i) {
        MaterialResult ri;
        ri.p = r.p[i], ri.cs2 = r.cs2[i];
        const Real ac[4] = {g.ac[0][i], g.ac[1][i], g.ac[2][i], g.ac[3][i]};
        fail[i] = fail_code(g.area[i], g.e[i], ac, ri);
        zit(z0 + i) = 0;
        if (0 > zitmax(z0 + i)) zitmax(z0 + i) = 0;
      }
    }
    for (int i = 0; i < W && !gas; ++i) {
      if (z0 + i >= nz) {  // surplus lanes of the last block: copy lane 0, never stored
        p[i] = p[0], cs2[i] = cs2[0], dpdrho[i] = dpdrho[0], chi[i] = chi[0], fail[i] = fail[0];
        continue;
      }
      Geometry<Real> s;
      for (int k = 0; k < 4; ++k) {
        s.q.x[k] = g.q.x[k][i], s.q.y[k] = g.q.y[k][i];
        s.ub[k] = g.ub[k][i], s.vb[k] = g.vb[k][i], s.ac[k] = g.ac[k][i];
      }
      s.e = g.e[i], s.area = g.area[i], s.dl = g.dl[i], s.rho = g.rho[i];
      const ZoneEos r = material(z0 + i, s);
      p[i] = r.p, cs2[i] = r.cs2, dpdrho[i] = r.dpdrho, chi[i] = r.chi, fail[i] = r.fail;
    }
    const VReal cs = vsqrt(cs2);
    const VReal area_old = load_lanes(zarea, z0, nz);
    store_lanes(zarea, z0, nz, g.area);
    store_lanes(zrho, z0, nz, g.rho);
    store_lanes(ze, z0, nz, g.e);
    store_lanes(zp, z0, nz, p);
    store_lanes(zcs, z0, nz, cs);
    store_lanes(zdp, z0, nz, dpdrho);  // slope along the zone's path, for the next half-step pressure
    store_lanes(zchi, z0, nz, chi);
    VReal vol;
    const VReal cand = dt_candidate(g.dl, cs, load_lanes(zdu, z0, nz), g.area, area_old, vol);
    for (int i = 0; i < W && z0 + i < nz; ++i) keep_min(best, z0 + i, fail[i], cand[i], vol[i]);
  }
#else
  KOKKOS_INLINE_FUNCTION void operator()(const int z, MinLocV& best) const {
    Geometry<Real> g;
    Real fx[4], fy[4];
    for (int k = 0; k < 4; ++k) {
      const int n = zn(z, k);
      g.q.x[k] = nx(n);
      g.q.y[k] = ny(n);
      g.ub[k] = nub(n);
      g.vb[k] = nvb(n);
      fx[k] = do_work ? cfx(4 * z + k) : 0.0;
      fy[k] = do_work ? cfy(4 * z + k) : 0.0;
    }
    geometry(g, ze(z), zmass(z), fx, fy);
    const ZoneEos r = material(z, g);
    const Real cs = kmath::sqrt(r.cs2);
    const Real area_old = zarea(z);
    zarea(z) = g.area;
    zrho(z) = g.rho;
    ze(z) = g.e;
    zp(z) = r.p;
    zcs(z) = cs;
    zdp(z) = r.dpdrho;  // slope along the zone's path, for the next half-step pressure
    zchi(z) = r.chi;
    Real vol;
    const Real cand = dt_candidate(g.dl, cs, zdu(z), g.area, area_old, vol);
    keep_min(best, z, r.fail, cand, vol);
  }
#endif
};

DtCandidate run_zone_end(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt,
                         bool do_work, const char* name) {
  ZoneEnd f{mesh.zone_nodes, mesh.node_x,  mesh.node_y,  mesh.node_ubar, mesh.node_vbar,
            mesh.corner_fx,  mesh.corner_fy, zs.zone_mat, zs.zone_mass,  zs.zone_area,
            zs.zone_rho,     zs.zone_e,    zs.zone_p,    zs.zone_cs,     zs.zone_dpdrho,
            zs.zone_du,      zs.zone_chi,  zs.zone_iters, zs.zone_iters_max, zs.zone_sxx,
            zs.zone_syy,     zs.zone_sxy,  zs.zone_eps_p, zs.zone_wp,      zs.materials,
            dt,              hp.cfl,       hp.cflv,       do_work};
  MinLocV best;
#if CRUSH_HOST_SIMD
  const int n = (mesh.num_zones + kSimdWidth - 1) / kSimdWidth;
#else
  const int n = mesh.num_zones;
#endif
  Kokkos::parallel_reduce(name, RangePolicy(0, n), f, MinLocT(best));
  DtCandidate c;
  c.dt = best.val;
  c.zone = best.loc / kLocStride;
  c.code = best.loc % kLocStride;
  return c;
}

}  // namespace

DtCandidate zone_update(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt) {
  return run_zone_end(mesh, zs, hp, dt, true, "crush::zone_update");
}

DtCandidate zone_init(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp) {
  return run_zone_end(mesh, zs, hp, 0.0, false, "crush::zone_init");
}

Real total_kinetic_energy(const Mesh& mesh) {
  const auto nu = mesh.node_u, nv = mesh.node_v, nm = mesh.node_mass;
  Real ke = 0.0;
  Kokkos::parallel_reduce(
      "crush::kinetic_energy", RangePolicy(0, mesh.num_nodes),
      KOKKOS_LAMBDA(const int n, Real& s) { s += 0.5 * nm(n) * (nu(n) * nu(n) + nv(n) * nv(n)); }, ke);
  return ke;
}

Real total_internal_energy(const ZoneState& zs) {
  const auto zm = zs.zone_mass, ze = zs.zone_e;
  const int nz = static_cast<int>(zm.extent(0));
  Real ie = 0.0;
  Kokkos::parallel_reduce(
      "crush::internal_energy", RangePolicy(0, nz),
      KOKKOS_LAMBDA(const int z, Real& s) { s += zm(z) * ze(z); }, ie);
  return ie;
}

}  // namespace crush
