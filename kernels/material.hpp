// crush: a material = solid/gas EOS, optionally wrapped by a porous model (+ strength, next), as
// plain data in a device View indexed by zone_mat. The integrator only calls material_update,
// so a model is added here without touching the time integrator.
#pragma once
#include "eos.hpp"
#include "porous.hpp"
#include "strength.hpp"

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
  IntT<T> iters{};
  IntT<T> converged = choose(fill_mask<T>(true), 1, 0);
  IntT<T> status{};      // kEosOk
};
using MaterialResult = MaterialResultT<Real>;

// The classical P-alpha solve is written for one zone: on a pack, lane by lane.
KOKKOS_INLINE_FUNCTION PorousResult palpha_lanes(const EosParams& s, const PorousParams& m, Real rho, Real e,
                                                 Real chi_old) {
  return palpha_eval(s, m, rho, e, chi_old);
}
#if CRUSH_HOST_SIMD
inline PorousResultT<VReal> palpha_lanes(const EosParams& s, const PorousParams& m, VReal rho, VReal e,
                                         VReal chi_old) {
  PorousResultT<VReal> r;
  for (int i = 0; i < kSimdWidth; ++i) {
    const PorousResult q = palpha_eval(s, m, rho[i], e[i], chi_old[i]);
    r.p[i] = q.p, r.chi[i] = q.chi, r.delta[i] = q.delta, r.phi[i] = q.phi;
    r.cs2[i] = q.cs2, r.cs2_path[i] = q.cs2_path, r.cs2_eq[i] = q.cs2_eq;
    r.iters[i] = q.iters, r.converged[i] = q.converged, r.compacting[i] = q.compacting, r.status[i] = q.status;
  }
  return r;
}
#endif

// Evaluate the material at (rho, e) given the zone's previous solid fraction: one zone, or a pack
// of zones of the same material.
template <class T>
KOKKOS_INLINE_FUNCTION MaterialResultT<T> material_update(const Material& m, T rho, T e, T chi_old) {
  MaterialResultT<T> r;
  if (m.porous.type == kPorousNone) {
    const EosResultT<T> s = eos_eval(m.eos, rho, e);
    r.p = s.p;
    r.cs2 = r.cs2_path = r.cs2_eq = s.cs2;
    r.status = s.status;
    return r;
  }
  const PorousResultT<T> pr = m.porous.type == kPorousMK ? mk_eval(m.eos, m.porous, rho, e, chi_old)
                                                         : palpha_lanes(m.eos, m.porous, rho, e, chi_old);
  r.p = pr.p;
  r.cs2 = pr.cs2;
  r.cs2_path = pr.cs2_path;
  r.cs2_eq = pr.cs2_eq;
  r.chi = pr.chi;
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
