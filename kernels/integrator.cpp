#include "integrator.hpp"

namespace crush {

DtCandidate hydro_cycle(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt) {
  Kokkos::Profiling::pushRegion("crush::cycle");
  Kokkos::Profiling::pushRegion("crush::forces");
  zone_forces(mesh, zs, hp, dt);
  Kokkos::Profiling::popRegion();
  Kokkos::Profiling::pushRegion("crush::nodes");
  node_update(mesh, dt);
  Kokkos::Profiling::popRegion();
  Kokkos::Profiling::pushRegion("crush::zones");
  const DtCandidate c = zone_update(mesh, zs, hp, dt);
  Kokkos::Profiling::popRegion();
  Kokkos::Profiling::popRegion();
  return c;
}

DtChoice choose_dt(const DtCandidate& cand, Real dt_prev, Real t, Real t_stop, const StepControl& sc) {
  DtChoice d;
  d.dt = cand.dt;
  d.limiter = cand.code;
  d.zone = cand.zone;
  if (dt_prev > 0.0 && sc.growth * dt_prev < d.dt) {
    d.dt = sc.growth * dt_prev;
    d.limiter = kDtGrowth;
    d.zone = -1;
  }
  if (sc.dt_max < d.dt) {
    d.dt = sc.dt_max;
    d.limiter = kDtMax;
    d.zone = -1;
  }
  const Real left = t_stop - t;
  if (left < d.dt * (1.0 + 1.0e-9)) {  // land exactly on the stop time
    d.dt = left;
    d.limiter = kDtEnd;
    d.zone = -1;
  } else if (left < 2.0 * d.dt) {  // avoid a sliver step before the stop time
    d.dt = 0.5 * left;
    d.limiter = kDtEnd;
    d.zone = -1;
  }
  return d;
}

}  // namespace crush
