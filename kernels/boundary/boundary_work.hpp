// crush: the first node-force contributor -- the work done on the system by prescribed-velocity
// nodes (pistons) over each step, for the energy balance. It adds no force: it reads the corner
// forces of its own nodes (a handful) through the CSR, so the cycle keeps its fused node launch.
#pragma once
#include <vector>

#include "core/ordered_sum.hpp"
#include "hydro/integrator.hpp"

namespace crush {

class BoundaryWork : public NodeForceContributor {
 public:
  // the mesh's kBcVelocity nodes; rz: each node's work weighted by node_work_weight (the rz cycle
  // gathers node_w before the contributors act). Over ranks, `owned` (per local node) keeps the
  // nodes this rank owns: a ghost's corners are not all here, and its work is its owner's.
  explicit BoundaryWork(const Mesh& mesh, const std::vector<char>* owned = nullptr);
  const char* name() const override { return "boundary_work"; }
  bool adds_forces() const override { return false; }
  // W = -dt sum f . ubar over the piston nodes, ubar = (u_0 + u_prescribed)/2, f the corner sum
  void apply(const Mesh& mesh, const ZoneState& zs, Real dt) override;
  Real energy_in() const override { return work_; }
  int num_nodes() const { return n_; }
  // each piston node's term of the last step's work, and the nodes (over ranks the work is summed
  // from these in the one-process order: drivers/run/domain.hpp)
  const View1<Real>* work_terms() const override { return &terms_; }
  const View1<int>* work_nodes() const override { return &nodes_; }

 private:
  int n_ = 0;
  View1<int> nodes_;
  View1<Real> terms_;
  Real work_ = 0.0;
  OrderedSum sum_;  // the work, the same on any number of threads
};

}  // namespace crush
