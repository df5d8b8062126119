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

struct MaterialResult {
  Real p = 0.0;
  Real cs2 = 0.0;       // for dt and viscosity (frozen for porous materials)
  Real cs2_path = 0.0;  // slope dp/drho along the zone's path, for the half-step pressure
  Real cs2_eq = 0.0;    // equilibrium sound speed^2 (= cs2 without porosity)
  Real chi = 1.0;       // solid fraction after the update
  int iters = 0;
  int converged = 1;
  int status = kEosOk;
};

// Evaluate the material at (rho, e) given the zone's previous solid fraction.
KOKKOS_INLINE_FUNCTION MaterialResult material_update(const Material& m, Real rho, Real e, Real chi_old) {
  MaterialResult r;
  if (m.porous.type == kPorousNone) {
    const EosResult s = eos_eval(m.eos, rho, e);
    r.p = s.p;
    r.cs2 = r.cs2_path = r.cs2_eq = s.cs2;
    r.status = s.status;
    return r;
  }
  const PorousResult pr = m.porous.type == kPorousMK ? mk_eval(m.eos, m.porous, rho, e, chi_old)
                                                     : palpha_eval(m.eos, m.porous, rho, e, chi_old);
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
