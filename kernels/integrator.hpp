// crush: the time integrator -- one predictor-corrector cycle and the choice of the next dt.
// It knows nothing of decks or files; models are reached only through material_eval.
#pragma once
#include "hydro.hpp"

namespace crush {

struct StepControl {
  Real dt_max = 1.0e300;
  Real growth = 1.2;
};

struct DtChoice {
  Real dt = 0.0;
  int limiter = kDtCfl;  // DtLimit
  int zone = -1;         // zone that set it (cfl / volume), else -1
};

// Advance the mesh and zone state by dt. Returns the time-step candidate (or a failure, dt < 0).
DtCandidate hydro_cycle(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt);

// Next dt from the kernel candidate, the growth limit, dt_max and the time left to `t_stop`.
DtChoice choose_dt(const DtCandidate& cand, Real dt_prev, Real t, Real t_stop, const StepControl& sc);

}  // namespace crush
