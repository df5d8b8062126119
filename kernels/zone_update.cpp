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

  KOKKOS_INLINE_FUNCTION void operator()(const int z, MinLocV& best) const {
    Quad q;
    Real ub[4], vb[4];
    Real e = ze(z);
    Real work = 0.0;
    for (int k = 0; k < 4; ++k) {
      const int n = zn(z, k);
      q.x[k] = nx(n);
      q.y[k] = ny(n);
      ub[k] = nub(n);
      vb[k] = nvb(n);
      if (do_work) work -= cfx(4 * z + k) * ub[k] + cfy(4 * z + k) * vb[k];
    }
    const Real m = zmass(z);
    e += dt * work / m;
    const Real area_old = zarea(z);
    const Real area = quad_area(q);
    Real ac[4];
    corner_areas(q, ac);
    int fail = kFailNone;
    if (!(kmath::isfinite(area) && kmath::isfinite(e))) fail = kFailNaN;  // a NaN/Inf node or energy
    else if (!(area > 0.0)) fail = kFailNegativeArea;
    else if (!(ac[0] > 0.0 && ac[1] > 0.0 && ac[2] > 0.0 && ac[3] > 0.0)) fail = kFailNegativeCorner;
    const Real rho = m / area;
    const Material& mat = mats(zmat(z));
    const MaterialResult r = material_update(mat, rho, e, zchi(z));
    if (fail == kFailNone && r.status != kEosOk) fail = kFailEosRange;
    if (fail == kFailNone && !r.converged) fail = kFailPorousSolve;
    if (fail == kFailNone && !(kmath::isfinite(e) && kmath::isfinite(r.p) && kmath::isfinite(r.cs2)))
      fail = kFailNaN;
    Real cs2 = r.cs2 > 0.0 ? r.cs2 : 0.0;
    if (mat.strength.type != kYieldNone) {
      if (do_work && fail == kFailNone) {
        // strain rate and spin from the step-averaged velocity on the half-step geometry
        Quad qh;
        for (int k = 0; k < 4; ++k) qh.x[k] = q.x[k] - 0.5 * dt * ub[k], qh.y[k] = q.y[k] - 0.5 * dt * vb[k];
        const VelGrad g = quad_velocity_gradient(qh, ub, vb);
        DevStress s0;
        s0.xx = sxx(z), s0.yy = syy(z), s0.xy = sxy(z);
        const ReturnResult rr = strength_update(mat.strength, s0, g, dt, r.p, zeps(z));
        sxx(z) = rr.s.xx, syy(z) = rr.s.yy, sxy(z) = rr.s.xy;
        if (!kmath::isfinite(rr.s.xx + rr.s.yy + rr.s.xy)) fail = kFailNaN;
        if (rr.plastic) {
          zeps(z) += rr.deps_p;
          zwp(z) += rr.y * rr.deps_p / rho;
        }
      }
      cs2 += 4.0 * mat.strength.G / (3.0 * rho);  // longitudinal sound speed
    }
    const Real cs = kmath::sqrt(cs2);
    zarea(z) = area;
    zrho(z) = rho;
    ze(z) = e;
    zp(z) = r.p;
    zcs(z) = cs;
    zdp(z) = r.cs2_path;  // slope along the zone's path, for the next half-step pressure
    zchi(z) = r.chi;
    zit(z) = r.iters;
    if (r.iters > zitmax(z)) zitmax(z) = r.iters;
    Real cand;
    int code;
    if (fail != kFailNone) {
      cand = -static_cast<Real>(fail);
      code = fail;
    } else {
      const Real dl = quad_char_length(q);
      Real sig = zdu(z) > cs ? zdu(z) : cs;
      sig = sig > 1.0e-300 ? sig : 1.0e-300;
      cand = cfl * dl / sig;
      code = kDtCfl;
      if (do_work && area_old > 0.0) {
        const Real dvov = kmath::fabs(area - area_old) / area_old;
        if (dvov > 0.0) {
          const Real dtv = cflv * dt / dvov;
          if (dtv < cand) {
            cand = dtv;
            code = kDtVolume;
          }
        }
      }
    }
    if (cand < best.val) {
      best.val = cand;
      best.loc = z * kLocStride + code;
    }
  }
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
  Kokkos::parallel_reduce(name, RangePolicy(0, mesh.num_zones), f, MinLocT(best));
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
