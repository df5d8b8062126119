#include "hydro/integrator.hpp"

#include "hydro/edge_limiter.hpp"

namespace crush {

namespace {
struct Region {  // a Kokkos profiling region for the scope
  explicit Region(const char* name) { Kokkos::Profiling::pushRegion(name); }
  ~Region() { Kokkos::Profiling::popRegion(); }
};
}  // namespace

DtVote HydroCycle::step(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt) {
  Region cycle("crush::cycle");
  {
    Region r("crush::forces");
    require_geometry(hp);
    if (hp.viscosity == kViscosityEdge && hp.edge_limiter) edge_limiter(mesh);
    zone_forces(mesh, zs, hp, dt);
  }
  const bool rz = hp.geometry == kRz;
  bool split = always_split_ || rz;
  for (const auto& c : contributors_) split = split || c->adds_forces();
  {
    Region r("crush::nodes");
    if (split) gather_node_forces(mesh, rz, dt);
    for (const auto& c : contributors_) {
      Region rc(c->name());
      c->apply(mesh, zs, dt);
    }
    if (split) advance_nodes(mesh, dt);
    else gather_and_advance_nodes(mesh, dt);
    for (const auto& c : contributors_) c->after_advance(mesh, dt);
  }
  DtVote vote;
  {
    Region r("crush::zones");
    vote = zone_update(mesh, zs, hp, dt);
  }
  for (const auto& c : contributors_) vote = dt_vote_min(vote, c->dt_vote());
  return vote;
}

DtVote hydro_cycle(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt) {
  static HydroCycle bare;  // no contributors: the fused fast path
  return bare.step(mesh, zs, hp, dt);
}

DtChoice choose_dt(const DtVote& vote, Real dt_prev, Real t, Real t_stop, const StepControl& sc) {
  DtChoice d;
  d.dt = vote.dt;
  d.limiter = vote.cause;
  d.id = vote.id;
  if (dt_prev > 0.0 && sc.growth * dt_prev < d.dt) {
    d.dt = sc.growth * dt_prev;
    d.limiter = kDtGrowth;
    d.id = -1;
  }
  if (sc.dt_max < d.dt) {
    d.dt = sc.dt_max;
    d.limiter = kDtMax;
    d.id = -1;
  }
  const Real left = t_stop - t;
  if (left < d.dt * (1.0 + 1.0e-9)) {  // land exactly on the stop time
    d.dt = left;
    d.limiter = kDtEnd;
    d.id = -1;
  } else if (left < 2.0 * d.dt) {  // avoid a sliver step before the stop time
    d.dt = 0.5 * left;
    d.limiter = kDtEnd;
    d.id = -1;
  }
  return d;
}

}  // namespace crush
