// crush: a material = solid/gas EOS (+ later porous and strength models), as plain data that
// lives in a device View indexed by zone_mat. The integrator only ever calls material_eval, so a
// model is added here without touching the time integrator.
#pragma once
#include "eos.hpp"

namespace crush {

struct Material {
  EosParams eos;
};

KOKKOS_INLINE_FUNCTION EosResult material_eval(const Material& m, Real rho, Real e) {
  return eos_eval(m.eos, rho, e);
}

}  // namespace crush
