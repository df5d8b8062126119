// crush: the time integrator -- one predictor-corrector cycle as a list of named phases, the
// node-force seam, and the choice of the next dt. It knows nothing of decks or files; models are
// reached only through material_update, and new node forces only through contributors.
//
// How a cycle runs (HydroCycle::step; this list is the one copy in the code, and
// docs/architecture.md "How a cycle runs" says what each phase reads and writes):
//   0. edge_limiter         the edge viscosity's limiter psi per zone edge (edge viscosity only)
//   1. zone_forces          corner forces at the half step (pressure, deviator, hourglass, Q)
//   2. gather_node_forces   node_fx/fy = sum of the node's corner forces (CSR, no atomics)
//   3. contributors, in the order added: boundary work, pressure loads, contact, then the MPI
//      shared-node sum (later); each may read and add to node_fx/fy, vote on dt and report the
//      energy it put in
//   4. advance_nodes        boundary conditions, velocity, position (then each contributor's
//                           after_advance, e.g. the contact work with the final ubar)
//   5. zone_update          compatible energy, geometry, EOS and strength, the zones' dt vote
// The step's dt vote is the minimum of the zones' and the contributors' votes (dt_vote.hpp).
// When no contributor adds a force, 2 and 4 run fused in one launch (the fast path).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "hydro/hydro.hpp"

namespace crush {

// A node-force contributor: acts between the gather of the node forces and the node advance.
class NodeForceContributor {
 public:
  virtual ~NodeForceContributor() = default;
  virtual const char* name() const = 0;
  // true: it changes node_fx/node_fy (contact, the MPI sum), so the cycle gathers them into their
  // fields first; false: it only reads forces of its own nodes (and reads the corners itself)
  virtual bool adds_forces() const = 0;
  // called every step after the gather, before the advance (node_u, node_v still at the step start)
  virtual void apply(const Mesh& mesh, const ZoneState& zs, Real dt) = 0;
  // called every step after the node advance (node_ubar is the step's final one), e.g. to tally work
  virtual void after_advance(const Mesh& /*mesh*/, Real /*dt*/) {}
  // its vote on the next dt (none by default)
  virtual DtVote dt_vote() const { return DtVote{}; }
  // "" or why the run must stop (a capacity exceeded, ...): the run loop stops with exit 3 and this
  virtual std::string failure() const { return ""; }
  // energy it put into the system over the last step (Mbar cm^3 per cm of depth)
  virtual Real energy_in() const { return 0.0; }
  // that energy as one term per node, terms(i) at node nodes(i) (over ranks it is summed in the
  // one-process order from these: drivers/run/domain.hpp); null where it is not kept per node
  virtual const View1<Real>* work_terms() const { return nullptr; }
  virtual const View1<int>* work_nodes() const { return nullptr; }
};

class HydroCycle {
 public:
  void add(std::unique_ptr<NodeForceContributor> c) { contributors_.push_back(std::move(c)); }
  const std::vector<std::unique_ptr<NodeForceContributor>>& contributors() const { return contributors_; }
  // Always run the gather and the advance as separate launches (to measure the split; results
  // are bit-identical either way).
  void set_always_split(bool on) { always_split_ = on; }
  // Advance the mesh and zone state by dt. Returns the step's dt vote (or a failure, dt < 0).
  DtVote step(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt);

 private:
  std::vector<std::unique_ptr<NodeForceContributor>> contributors_;
  bool always_split_ = false;
};

// One cycle with no contributors (tests and benchmarks of the bare hydro).
DtVote hydro_cycle(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt);

struct StepControl {
  Real dt_max = 1.0e300;
  Real growth = 1.2;
};

struct DtChoice {
  Real dt = 0.0;
  int limiter = kDtCfl;  // the cause (dt_vote.hpp)
  Gid id = -1;           // global id of what set it (a zone for cfl / volume), else -1
};

// Next dt from the step's vote, the growth limit, dt_max and the time left to `t_stop`.
DtChoice choose_dt(const DtVote& vote, Real dt_prev, Real t, Real t_stop, const StepControl& sc);

}  // namespace crush
