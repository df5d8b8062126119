// The sugar solid used across the porous tests: paper Table I (rho0 1.5805, c0 0.304 cm/us,
// Gamma0 1.04) with s = 2.0 (not published; see inputs/sugar_continuum.yaml).
#pragma once
#include "materials/eos.hpp"

namespace crush_test {

inline crush::EosParams sugar_solid() {
  crush::EosParams s;
  s.type = crush::kEosMieGruneisen;
  s.rho0 = 1.5805, s.c0 = 0.304, s.s = 2.0, s.gamma0 = 1.04;
  return s;
}

}  // namespace crush_test
