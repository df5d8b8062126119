// crush: a prescribed pressure on a boundary (boundaries[].type: pressure) -- a node-force
// contributor. Each loaded boundary edge (a -> b, in its zone's counter-clockwise order, so its
// outward normal is (dy, -dx)) pushes on the material with p(t) |edge|, half on each node, along
// the inward normal, at the step's half-step positions; p(t) = p min(1, t / ramp) (ramp 0: p from
// the start). Nodes gather their edges through a CSR in edge order (no atomics). Its work, with the
// step's final ubar, enters the energy balance (each node's share weighted by node_work_weight).
#pragma once
#include "core/ordered_sum.hpp"
#include <vector>

#include "hydro/integrator.hpp"

namespace crush {

class PressureBoundary : public NodeForceContributor {
 public:
  // edges: (a, b) pairs; t0: the time the run starts at (a restart's). Over ranks, `owned` (per
  // local node) keeps the work to the nodes this rank owns (a ghost's is its owner's).
  PressureBoundary(const std::vector<std::pair<int, int>>& edges, Real p, Real ramp, Real t0,
                   const std::vector<char>* owned = nullptr);
  const char* name() const override { return "pressure_work"; }
  bool adds_forces() const override { return true; }
  void apply(const Mesh& mesh, const ZoneState& zs, Real dt) override;
  void after_advance(const Mesh& mesh, Real dt) override;
  Real energy_in() const override { return work_; }
  // the pressure at time t
  Real pressure(Real t) const { return ramp_ > 0.0 && t < ramp_ ? p_ * t / ramp_ : p_; }
  // each loaded node's term of the last step's work (0 where not counted), and the nodes
  const View1<Real>* work_terms() const override { return &terms_; }
  const View1<int>* work_nodes() const override { return &nodes_; }

 private:
  int ne_ = 0, nn_ = 0;
  View1<int> ea_, eb_;             // the edges' nodes
  View1<int> nodes_, off_, list_;  // the loaded nodes, and each node's edges (CSR, ascending)
  View1<Real> fx_, fy_;            // each loaded node's force this step
  View1<Real> counted_;            // 1 where the node's work is this rank's (always, on one process)
  View1<Real> terms_;              // each loaded node's work term this step
  Real p_ = 0.0, ramp_ = 0.0, t_ = 0.0, work_ = 0.0;
  OrderedSum sum_;  // the work, the same on any number of threads
};

}  // namespace crush
