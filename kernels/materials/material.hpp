// crush: a material = solid/gas EOS, optionally wrapped by a porous model (+ strength, next), as
// plain data in a device View indexed by zone_mat. The integrator only calls material_update,
// so a model is added here without touching the time integrator.
#pragma once
#include "materials/eos.hpp"
#include "materials/porous.hpp"
#include "materials/relaxation.hpp"
#include "materials/strength.hpp"

namespace crush {

struct Material {
  EosParams eos;
  PorousParams porous;
  StrengthParams strength;
};

template <class T>
struct MaterialResultT {
  T p{};
  T cs2{};               // for dt and viscosity (frozen for porous materials)
  T cs2_path{};          // slope dp/drho along the zone's path, for the half-step pressure
  T cs2_eq{};            // equilibrium sound speed^2 (= cs2 without porosity)
  T chi = fill<T>(1.0);  // solid fraction after the update
  T chi_lag{};           // chi - chi_eq (rate-dependent compaction; 0 without)
  IntT<T> iters{};
  IntT<T> converged = choose(fill_mask<T>(true), 1, 0);
  IntT<T> status{};      // kEosOk
};
using MaterialResult = MaterialResultT<Real>;

// The classical P-alpha solve is written for one zone: on a pack, lane by lane. w < 1: relax
// from chi_old toward the equilibrium by w (relaxation.hpp).
KOKKOS_INLINE_FUNCTION PorousResult palpha_lanes(const EosParams& s, const PorousParams& m, Real rho, Real e,
                                                 Real chi_old, Real w) {
  const PorousResult q = palpha_eval(s, m, rho, e, chi_old);
  return w < 1.0 ? palpha_relax(s, m, rho, e, chi_old, q, w) : q;
}
#if CRUSH_HOST_SIMD
inline PorousResultT<VReal> palpha_lanes(const EosParams& s, const PorousParams& m, VReal rho, VReal e,
                                         VReal chi_old, Real w) {
  PorousResultT<VReal> r;
  for (int i = 0; i < kSimdWidth; ++i) {
    const PorousResult q = palpha_lanes(s, m, rho[i], e[i], chi_old[i], w);
    r.p[i] = q.p, r.chi[i] = q.chi, r.delta[i] = q.delta, r.phi[i] = q.phi, r.chi_lag[i] = q.chi_lag;
    r.cs2[i] = q.cs2, r.cs2_path[i] = q.cs2_path, r.cs2_eq[i] = q.cs2_eq;
    r.iters[i] = q.iters, r.converged[i] = q.converged, r.compacting[i] = q.compacting, r.status[i] = q.status;
  }
  return r;
}
#endif

// Evaluate the material at (rho, e) given the zone's previous solid fraction: one zone, or a pack
// of zones of the same material. dt: the step over which a rate-dependent porous model relaxes
// (0: no relaxation, as in zone_init; without relaxation dt is not used).
template <class T>
KOKKOS_INLINE_FUNCTION MaterialResultT<T> material_update(const Material& m, T rho, T e, T chi_old, Real dt = 0.0) {
  MaterialResultT<T> r;
  if (m.porous.type == kPorousNone) {
    const EosResultT<T> s = eos_eval(m.eos, rho, e);
    r.p = s.p;
    r.cs2 = r.cs2_path = r.cs2_eq = s.cs2;
    r.status = s.status;
    return r;
  }
  // rate independent (tau = 0), or dt >> tau: w = 1, the equilibrium result as it is
  const Real w = m.porous.tau > 0.0 ? relax_weight(dt, m.porous.tau) : 1.0;
  PorousResultT<T> pr;
  if (m.porous.type == kPorousMK) {
    pr = mk_eval(m.eos, m.porous, rho, e, chi_old);
    if (w < 1.0) pr = mk_relax(m.eos, m.porous, rho, e, chi_old, pr, w);
  } else {
    pr = palpha_lanes(m.eos, m.porous, rho, e, chi_old, w);
  }
  r.p = pr.p;
  r.cs2 = pr.cs2;
  r.cs2_path = pr.cs2_path;
  r.cs2_eq = pr.cs2_eq;
  r.chi = pr.chi;
  r.chi_lag = pr.chi_lag;
  r.iters = pr.iters;
  r.converged = pr.converged;
  r.status = pr.status;
  return r;
}

// Initial solid fraction of a material (1 if not porous).
KOKKOS_INLINE_FUNCTION Real material_initial_chi(const Material& m) {
  if (m.porous.type == kPorousMK) return m.porous.chi_ref;
  if (m.porous.type == kPorousPAlpha) return 1.0 / m.porous.alpha0;
  return 1.0;
}

// Specific internal energy giving pressure p at bulk density rho and solid fraction chi.
KOKKOS_INLINE_FUNCTION Real material_energy_from_pressure(const Material& m, Real rho, Real p, Real chi) {
  if (m.porous.type == kPorousNone) return eos_energy_from_pressure(m.eos, rho, p);
  const Real es = eos_energy_from_pressure(m.eos, rho / chi, p / chi);  // P = chi P_s
  return m.porous.type == kPorousMK ? es + mk_B(m.porous, chi) : es;
}

}  // namespace crush
