// crush: one node's velocity over a step under a force, with its boundary condition -- the rule the
// node advance applies and the contact's prediction of where a node will be (one definition).
#pragma once
#include "mesh/mesh.hpp"

namespace crush {

// End-of-step velocity (u1, v1) of node n (inertia node_mass_a: node_mass in planar, rz: fields.hpp) from its start velocity under force (fx, fy) over dt,
// after its boundary condition (slide: no velocity along the plane normal; fixed; prescribed).
KOKKOS_INLINE_FUNCTION void node_end_velocity(const NodeState& s, int n, Real fx, Real fy, Real dt, Real& u1,
                                              Real& v1) {
  const Real minv = 1.0 / s.node_mass_a(n);
  u1 = s.node_u(n) + dt * fx * minv;
  v1 = s.node_v(n) + dt * fy * minv;
  switch (s.node_bc(n)) {
    case kBcSlide: {
      const Real ax = s.node_bc_ax(n), ay = s.node_bc_ay(n);
      const Real un = u1 * ax + v1 * ay;
      u1 -= un * ax;
      v1 -= un * ay;
    } break;
    case kBcFixed: u1 = v1 = 0.0; break;
    case kBcVelocity: u1 = s.node_bc_ax(n); v1 = s.node_bc_ay(n); break;
    default: break;
  }
}

// The weight of node n's share of a force's work in the energy balance: 1 in planar; in rz node_w
// (m_V over the mass it accelerates with: its radius, 0 on the axis; node_w exists only in rz).
// Every node-force contributor charges its work through this, as zone_update charges the zones'.
KOKKOS_INLINE_FUNCTION Real node_work_weight(const NodeState& s, int n) {
  return s.node_w.extent(0) > 0 ? s.node_w(n) : 1.0;
}

// How node n's velocity responds to an impulse (px, py) under its boundary condition: the part its
// constraint lets through, per unit mass (free: all; slide: the in-plane part; fixed, prescribed: none).
KOKKOS_INLINE_FUNCTION void node_impulse_response(const NodeState& s, int n, Real px, Real py, Real& dx, Real& dy) {
  const Real minv = 1.0 / s.node_mass_a(n);
  switch (s.node_bc(n)) {
    case kBcSlide: {
      const Real ax = s.node_bc_ax(n), ay = s.node_bc_ay(n);
      const Real pn = px * ax + py * ay;
      dx = (px - pn * ax) * minv;
      dy = (py - pn * ay) * minv;
    } break;
    case kBcFixed:
    case kBcVelocity: dx = dy = 0.0; break;
    default: dx = px * minv, dy = py * minv; break;
  }
}

}  // namespace crush
