#include "boundary/boundary_work.hpp"

#include <vector>

#include "hydro/node_advance.hpp"

namespace crush {

BoundaryWork::BoundaryWork(const Mesh& m, const std::vector<char>* owned) {
  auto bc = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_bc);
  std::vector<int> ids;
  for (int n = 0; n < m.num_nodes; ++n)
    if (bc(n) == kBcVelocity && (!owned || (*owned)[n])) ids.push_back(n);
  n_ = static_cast<int>(ids.size());
  nodes_ = View1<int>("piston_nodes", n_);
  auto h = Kokkos::create_mirror_view(nodes_);
  for (int i = 0; i < n_; ++i) h(i) = ids[i];
  Kokkos::deep_copy(nodes_, h);
  terms_ = View1<Real>("piston_work_terms", n_);
}

void BoundaryWork::apply(const Mesh& m, const ZoneState&, Real dt) {
  work_ = 0.0;
  if (n_ == 0) return;
  const auto nodes = nodes_;
  const auto off = m.node_corner_offset, list = m.node_corner_list;
  const auto cfx = m.corner_fx, cfy = m.corner_fy, nu = m.node_u, nv = m.node_v;
  const auto bax = m.node_bc_ax, bay = m.node_bc_ay;
  const NodeState st = m;
  const auto terms = terms_;
  work_ = sum_("crush::boundary_work", n_, KOKKOS_LAMBDA(const int i)->Real {
    const int n = nodes(i);
    Real fx = 0, fy = 0;
    for (int j = off(n); j < off(n + 1); ++j) fx += cfx(list(j)), fy += cfy(list(j));
    const Real ub = 0.5 * (nu(n) + bax(n)), vb = 0.5 * (nv(n) + bay(n));  // the advance's ubar
    const Real w = -(node_work_weight(st, n) * (dt * (fx * ub + fy * vb)));
    terms(i) = w;
    return w;
  });
}

}  // namespace crush
