// Rankine-Hugoniot state of a steady porous compaction wave (MK on the sugar solid), found by
// root-finding on the jump conditions (bisection, not the kernel's Newton solve). e0 = P0 = 0.
#pragma once
#include "materials/material.hpp"
#include "roots.hpp"
#include "sugar_constants.hpp"

namespace crush_test {

struct Jump { double us, p, rho, chi; };

// The MK parameters of inputs/verification/mk_piston.yaml.
inline crush::PorousParams mk_piston_params() {
  crush::PorousParams m;
  m.type = crush::kPorousMK, m.p_c = 1.18e-3, m.chi_ref = 0.65, m.p_ref = 1e-6, m.v_ref = 1 / 1.5805;
  crush::mk_prepare(m);
  return m;
}

// MK: behind the wave P V = g(chi) (equilibrium), so Us = up + g(chi)/up; chi is the root of
// chi P_s(1/(chi V1), e1 - B(chi)) = P1 with the jump conditions giving V1, P1, e1.
inline Jump mk_hugoniot(double up) {
  using namespace crush;
  const EosParams s = sugar_solid();
  const PorousParams m = mk_piston_params();
  const double rho0 = 0.65 * 1.5805, V0 = 1 / rho0;
  auto state = [&](double chi, double& us, double& V1, double& P1) {
    us = up + mk_g(m, chi) / up;
    V1 = V0 * (1 - up / us);
    P1 = rho0 * us * up;
    return 0.5 * P1 * (V0 - V1);  // e1 (e0 = 0)
  };
  const double chi = bisect(
      [&](double c) {
        double us, V1, P1;
        const double e1 = state(c, us, V1, P1);
        return c * eos_eval(s, 1 / (c * V1), e1 - mk_B(m, c)).p - P1;
      },
      0.6500001, 0.99999);
  double us, V1, P1;
  state(chi, us, V1, P1);
  return {us, P1, 1 / V1, chi};
}

}  // namespace crush_test
