// crush: the node phase of the cycle. Nodes gather their corner forces (CSR, no atomics) into the
// node force fields; the node-force contributors (integrator.hpp) act on those; then the nodes
// apply their boundary conditions and advance velocity and position. When no contributor adds a
// force, the gather and the advance run as one launch (gather_and_advance_nodes): the node forces
// then never go through memory (docs/performance.md, 2026-12-16: the split costs the gas cycle ~x%).
#include "hydro/hydro.hpp"
#include "hydro/node_advance.hpp"

namespace crush {

namespace {

// The node force: the sum of its corners' forces, in the CSR's (ascending) order.
KOKKOS_INLINE_FUNCTION void corner_sum(const View1<int>& off, const View1<int>& list, const View1<Real>& cfx,
                                       const View1<Real>& cfy, int n, Real& fx, Real& fy) {
  fx = 0.0, fy = 0.0;
  for (int j = off(n); j < off(n + 1); ++j) {
    const int c = list(j);
    fx += cfx(c);
    fy += cfy(c);
  }
}

// One node's advance over dt under force (fx, fy): boundary condition, full-step velocity,
// step-averaged velocity, position.
KOKKOS_INLINE_FUNCTION void advance_node(const NodeState& s, int n, Real fx, Real fy, Real dt) {
  const Real u0 = s.node_u(n), v0 = s.node_v(n);
  Real u1, v1;
  node_end_velocity(s, n, fx, fy, dt, u1, v1);
  const Real ub = 0.5 * (u0 + u1), vb = 0.5 * (v0 + v1);
  s.node_ubar(n) = ub;
  s.node_vbar(n) = vb;
  if (kmath::isfinite(ub) && kmath::isfinite(vb)) {  // a NaN velocity leaves the node in place, so
    s.node_x(n) += dt * ub;                           // the failure report has a position to name
    s.node_y(n) += dt * vb;
  }
  s.node_u(n) = u1;
  s.node_v(n) = v1;
}

}  // namespace

void gather_node_forces(const Mesh& mesh, bool rz, Real dt) {
  const auto off = mesh.node_corner_offset, list = mesh.node_corner_list;
  const auto cfx = mesh.corner_fx, cfy = mesh.corner_fy;
  const auto nfx = mesh.node_fx, nfy = mesh.node_fy;
  if (rz) {  // and the mass the node accelerates with and its work weight (geometry.hpp, fields.hpp):
             // off the axis m_V / r (r at the half step) and weight r; on it the area mass, weight 0
    const auto cma = mesh.corner_mass_a, nm = mesh.node_mass, nma = mesh.node_mass_a, nw = mesh.node_w;
    const auto ny = mesh.node_y, nv = mesh.node_v;
    const auto area = mesh.node_rz_area;
    const Real dth = 0.5 * dt;
    Kokkos::parallel_for(
        "crush::gather_node_forces_rz", RangePolicy(0, mesh.num_nodes), KOKKOS_LAMBDA(const int n) {
          Real fx = 0.0, fy = 0.0, ma = 0.0;
          for (int j = off(n); j < off(n + 1); ++j) {
            const int c = list(j);
            fx += cfx(c);
            fy += cfy(c);
            ma += cma(c);
          }
          nfx(n) = fx;
          nfy(n) = fy;
          const Real r = ny(n) + dth * nv(n);
          const bool by_area = area(n) != 0 || !(nm(n) > 0.0) || !(r > 0.0);
          nma(n) = by_area ? ma: nm(n) / r;
          nw(n) = by_area ? (ma > 0.0 ? nm(n) / ma: 0.0): r;
        });
    return;
  }
  Kokkos::parallel_for(
      "crush::gather_node_forces", RangePolicy(0, mesh.num_nodes), KOKKOS_LAMBDA(const int n) {
        Real fx, fy;
        corner_sum(off, list, cfx, cfy, n, fx, fy);
        nfx(n) = fx;
        nfy(n) = fy;
      });
}

void advance_nodes(const Mesh& mesh, Real dt) {
  const NodeState s = mesh;
  Kokkos::parallel_for(
      "crush::advance_nodes", RangePolicy(0, mesh.num_nodes),
      KOKKOS_LAMBDA(const int n) { advance_node(s, n, s.node_fx(n), s.node_fy(n), dt); });
}

void gather_and_advance_nodes(const Mesh& mesh, Real dt) {
  const auto off = mesh.node_corner_offset, list = mesh.node_corner_list;
  const auto cfx = mesh.corner_fx, cfy = mesh.corner_fy;
  const NodeState s = mesh;
  Kokkos::parallel_for(
      "crush::node_update", RangePolicy(0, mesh.num_nodes), KOKKOS_LAMBDA(const int n) {
        Real fx, fy;
        corner_sum(off, list, cfx, cfy, n, fx, fy);
        advance_node(s, n, fx, fy, dt);
      });
}

}  // namespace crush
