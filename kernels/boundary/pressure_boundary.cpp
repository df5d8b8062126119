#include "boundary/pressure_boundary.hpp"

#include <algorithm>
#include <map>

#include "hydro/node_advance.hpp"

namespace crush {

namespace {
View1<int> to_view(const std::vector<int>& v, const char* name) {
  View1<int> d(std::string(name), v.size());
  auto h = Kokkos::create_mirror_view(d);
  for (size_t i = 0; i < v.size(); ++i) h(i) = v[i];
  Kokkos::deep_copy(d, h);
  return d;
}
}  // namespace

PressureBoundary::PressureBoundary(const std::vector<std::pair<int, int>>& edges, Real p, Real ramp, Real t0,
                                   const std::vector<char>* owned)
    : p_(p), ramp_(ramp), t_(t0) {
  ne_ = static_cast<int>(edges.size());
  std::vector<int> a(ne_), b(ne_);
  std::map<int, std::vector<int>> by_node;
  for (int e = 0; e < ne_; ++e) {
    a[e] = edges[e].first, b[e] = edges[e].second;
    by_node[a[e]].push_back(e);
    by_node[b[e]].push_back(e);
  }
  std::vector<int> nodes, off{0}, list;
  for (const auto& [n, es] : by_node) {
    nodes.push_back(n);
    list.insert(list.end(), es.begin(), es.end());
    off.push_back(static_cast<int>(list.size()));
  }
  nn_ = static_cast<int>(nodes.size());
  ea_ = to_view(a, "pressure_edge_a"), eb_ = to_view(b, "pressure_edge_b");
  nodes_ = to_view(nodes, "pressure_nodes"), off_ = to_view(off, "pressure_node_offset");
  list_ = to_view(list, "pressure_node_edges");
  fx_ = View1<Real>("pressure_fx", nn_), fy_ = View1<Real>("pressure_fy", nn_);
  counted_ = View1<Real>("pressure_counted", nn_);
  terms_ = View1<Real>("pressure_work_terms", nn_);
  auto hc = Kokkos::create_mirror_view(counted_);
  for (int i = 0; i < nn_; ++i) hc(i) = (!owned || (*owned)[nodes[i]]) ? 1.0 : 0.0;
  Kokkos::deep_copy(counted_, hc);
}

void PressureBoundary::apply(const Mesh& mesh, const ZoneState&, Real dt) {
  const Real p = pressure(t_ + 0.5 * dt);
  t_ += dt;
  const auto ea = ea_, eb = eb_, nodes = nodes_, off = off_, list = list_;
  const auto nx = mesh.node_x, ny = mesh.node_y, nu = mesh.node_u, nv = mesh.node_v;
  const auto nfx = mesh.node_fx, nfy = mesh.node_fy;
  const auto fx = fx_, fy = fy_;
  const Real dth = 0.5 * dt;
  Kokkos::parallel_for(
      "crush::pressure_boundary", RangePolicy(0, nn_), KOKKOS_LAMBDA(const int i) {
        Real sx = 0.0, sy = 0.0;
        for (int j = off(i); j < off(i + 1); ++j) {
          const int e = list(j), a = ea(e), b = eb(e);
          const Real dx = (nx(b) + dth * nu(b)) - (nx(a) + dth * nu(a));
          const Real dy = (ny(b) + dth * nv(b)) - (ny(a) + dth * nv(a));
          // half of -p n |edge| with the outward normal n |edge| = (dy, -dx)
          sx -= 0.5 * p * dy;
          sy += 0.5 * p * dx;
        }
        const int n = nodes(i);
        fx(i) = sx, fy(i) = sy;
        nfx(n) += sx;
        nfy(n) += sy;
      });
}

void PressureBoundary::after_advance(const Mesh& mesh, Real dt) {
  const auto nodes = nodes_;
  const auto fx = fx_, fy = fy_, counted = counted_, terms = terms_;
  const NodeState st = mesh;
  work_ = sum_("crush::pressure_work", nn_, KOKKOS_LAMBDA(const int i)->Real {
    const int n = nodes(i);
    const Real w = counted(i) * (node_work_weight(st, n) * (dt * (fx(i) * st.node_ubar(n) + fy(i) * st.node_vbar(n))));
    terms(i) = w;
    return w;
  });
}

}  // namespace crush
