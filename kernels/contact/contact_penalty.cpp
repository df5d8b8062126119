// crush: contact by penalty, in one pass (contact.method: penalty). Each selected pair (a boundary
// node and the nearest segment of another body, as the kinematic method selects them) whose gap at
// the half step is negative gets a damped spring along the pair's normal (section 3 below):
//   f = (-K g_h - c v_1) / (1 + c W dt) >= 0,  K = min(scale rho c^2 L^2 / A, (bound / (cfl tau))^2 / W),
// with the master zone's rho c^2, segment length L, zone area A and crossing time tau = (A / L) / c;
// W the pair's Gershgorin sum of inverse masses over every selected pair at its nodes (a contact
// seen from both bodies counts twice). The spring sits at the half step and the damping is implicit
// for the pair, so it is stable for any damping while sqrt(K W) dt < 2, which the cap keeps under
// `bound` whatever the step; the hydro's step stands. Per step: select, loads, springs, node
// sums (four launches) and the dt reductions. +f n goes to the node, -(1 - xi) f n and -xi f n to
// the segment's ends: momentum is exact. The sums run through the candidates' own slots and master
// incidences (built at the search): no pair list is built per step. The forces' work is tallied
// with the step's ubar (after_advance), so the energy balance closes with the springs' energy and
// the damping's loss inside the contact work; summary.json reports the springs' energy apart.
#include <chrono>
#include <cmath>

#include "contact/contact.hpp"
#include "contact/contact_detail.hpp"
#include "hydro/node_advance.hpp"

namespace crush {

using namespace contact_detail;

namespace {
// The smallest per-node spring bound 1 / sqrt(K w), ties to the lower node id (VoteMin's rule).
struct SpringDtMin {
  using value_type = VoteMin::value_type;
  View1<Real> dt;
  View1<int> bnodes;
  Gid gid0;
  KOKKOS_INLINE_FUNCTION void init(value_type& a) const {
    a.dt = 1.7976931348623157e308;
    a.id = 9223372036854775807LL;
  }
  KOKKOS_INLINE_FUNCTION void join(value_type& a, const value_type& b) const {
    if (VoteMin::better(b.dt, b.id, a.dt, a.id)) a = b;
  }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& a, const volatile value_type& b) const {
    if (VoteMin::better(b.dt, b.id, a.dt, a.id)) a.dt = b.dt, a.id = b.id;
  }
  KOKKOS_INLINE_FUNCTION void operator()(const int i, value_type& b) const {
    const Gid id = gid0 + bnodes(i);
    if (VoteMin::better(dt(i), id, b.dt, b.id)) b.dt = dt(i), b.id = id;
  }
};
}  // namespace

void Contact::enforce_penalty(const Mesh& mesh, const ZoneState& zs, Real dt) {
  const NodeState st = mesh;
  const auto bnodes = s_.boundary_nodes;
  const int nb = nb_;
  {  // a node that may have moved more than half the margin since the search: search again
    const auto xs = cand_.xs, ys = cand_.ys;
    Real from_search = 0.0, this_step = 0.0;
    Kokkos::parallel_reduce(
        "crush::contact_penalty_skin", RangePolicy(0, nb),
        KOKKOS_LAMBDA(const int i, Real& d2s, Real& d2n) {
          const int n = bnodes(i);
          const Real mx = dt * st.node_u(n), my = dt * st.node_v(n);
          const Real ax = st.node_x(n) + mx - xs(i), ay = st.node_y(n) + my - ys(i);
          d2s = ax * ax + ay * ay > d2s ? ax * ax + ay * ay : d2s;
          d2n = mx * mx + my * my > d2n ? mx * mx + my * my : d2n;
        },
        Kokkos::Max<Real>(from_search), Kokkos::Max<Real>(this_step));
    if (4.0 * from_search > skin_ * skin_) {
      search(mesh, dt, 2.5 * std::sqrt(this_step));
      ++stats_.searches_triggered;
    }
  }
  if (!failure_.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  const auto nfx = mesh.node_fx, nfy = mesh.node_fy;
  const auto zn = mesh.zone_nodes;
  const auto n0 = s_.seg_node0, n1 = s_.seg_node1, sbody = s_.seg_body, szone = s_.seg_zone;
  const auto cand = cand_.seg, first = cand_.first, bidx = topo_.bidx, segq = topo_.seg_q, segc = topo_.seg_c;
  const auto moff = cand_.master_off, mlist = cand_.master_list;
  const auto xi = slots_.xi, nx = slots_.nx, ny = slots_.ny, gstar = slots_.gstar, w = slots_.w, f = slots_.imp;
  const auto sel = slots_.sel;
  const auto px = node_.px, py = node_.py;
  const auto zrho = zs.zone_rho, zcs = zs.zone_cs;
  const Real capture = capture_, scale = p_.penalty_scale, zeta = p_.penalty_damping;
  const bool rz = p_.rz;
  const Gid gid0 = mesh.node_gid_offset;
  // 1. per boundary node: project its candidates at the start-of-step positions and keep per master
  //    body the nearest within the capture distance (ties: the lower segment id)
  const auto hp = node_.spring_dt;  // per boundary node: its Gershgorin load (below), then its dt bound
  Kokkos::parallel_for(
      "crush::contact_penalty_select", zone_policy(nb), KOKKOS_LAMBDA(const int i) {
        const int s = bnodes(i);
        const Real sx = st.node_x(s), sy = st.node_y(s);
        for (int slot = first(i); slot < first(i + 1); ++slot) {
          const int g = cand(slot);
          const int qa = n0(g), qb = n1(g), qq = bnodes(segq(g)), qc = bnodes(segc(g));
          const SegmentProjection pr =
              project_on_segment(sx, sy, st.node_x(qq), st.node_y(qq), st.node_x(qa), st.node_y(qa), st.node_x(qb),
                                 st.node_y(qb), st.node_x(qc), st.node_y(qc));
          xi(slot) = pr.xi, nx(slot) = pr.nx, ny(slot) = pr.ny, gstar(slot) = pr.gap;
          f(slot) = 0.0;
          w(slot) = 0.0;
          if (!(pr.gap < capture && pr.gap > -capture)) continue;  // beyond reach: never selected
          // the pair's inverse mass along its normal, each node under its boundary condition (0:
          // the normal is one the conditions forbid, as a symmetry plane's own line: not a pair)
          Real rx, ry;
          node_impulse_response(st, s, pr.nx, pr.ny, rx, ry);
          Real wi = rx * pr.nx + ry * pr.ny;
          node_impulse_response(st, qa, pr.nx, pr.ny, rx, ry);
          wi += (1.0 - pr.xi) * (1.0 - pr.xi) * (rx * pr.nx + ry * pr.ny);
          node_impulse_response(st, qb, pr.nx, pr.ny, rx, ry);
          wi += pr.xi * pr.xi * (rx * pr.nx + ry * pr.ny);
          w(slot) = wi;
        }
        for (int slot = first(i); slot < first(i + 1); ++slot)
          sel(slot) = nearest_of_its_body(i, slot, first, cand, sbody, w, gstar) ? 1 : 0;
      });
  // 2. per boundary node, its load: the weights of the selected pairs it is in (1 as a slave,
  //    1 - xi and xi as a segment's ends) over its mass (0 if held). A pair's Gershgorin row sum
  //    W = L(slave) + (1 - xi) L(a) + xi L(b) bounds how strongly every pair that shares its nodes
  //    moves it: W = w for a pair alone, ~2w for a contact seen from both bodies
  Kokkos::parallel_for(
      "crush::contact_penalty_load", zone_policy(nb), KOKKOS_LAMBDA(const int i) {
        Real load = 0.0;
        for (int slot = first(i); slot < first(i + 1); ++slot) load += sel(slot) ? 1.0 : 0.0;
        for (int q = moff(i); q < moff(i + 1); ++q) {
          const int slot = mlist(q) >> 1;
          if (sel(slot)) load += (mlist(q) & 1) ? xi(slot) : 1.0 - xi(slot);
        }
        const int n = bnodes(i);
        const bool held = st.node_bc(n) == kBcVelocity || st.node_bc(n) == kBcFixed;
        hp(i) = held ? 0.0 : load / st.node_mass_a(n);
      });
  // 3. per selected pair: a damped spring along its normal,
  //      f = (-K g_h - c v_1) / (1 + c W dt),  f >= 0 (never tensile),
  //    g_h the gap the start velocities give at t + dt/2 (the hydro's corner forces are taken at the
  //    half step too: a spring on the start gap gains energy every step, by 1 + (sqrt(K w) dt)^2 / 2
  //    undamped), v_1 the end-of-step normal speed the other forces alone give, so the damping is
  //    backward Euler for the pair (a damping on the start speed is unstable for zeta sqrt(K w) dt
  //    > 1; one on the step's mean speed leaves the node-level ping-pong u_1 = 2 ubar - u_0 to
  //    ring). K = scale rho c^2 L^2 / A of the master zone, at most bound^2 / (W (cfl tau)^2), tau
  //    the zone's crossing time (A / L) / c: the step never exceeds cfl tau, so sqrt(K W) dt <=
  //    bound < 2, inside the half-step spring's stability bound whatever the step, and the spring
  //    does not change with it. c = 2 zeta sqrt(K / w). The statistics with it.
  const Real half_dt = 0.5 * dt, hmax = p_.penalty_dt_bound, courant = p_.courant;
  int active = 0;
  Real pen = 0.0, energy = 0.0;
  VoteMin::value_type stiff;  // the smallest 1.9 / sqrt(K W) over the selected pairs, ties to the lower id
  {
    const auto dtv = node_.spring_dt_out;
    Kokkos::parallel_reduce(
        "crush::contact_penalty_springs", zone_policy(nb),
        KOKKOS_LAMBDA(const int i, int& pushing, Real& m, Real& e) {
          const int s = bnodes(i);
          Real dtmin = 1.7976931348623157e308;
          for (int slot = first(i); slot < first(i + 1); ++slot) {
            if (!sel(slot)) continue;
            // the spring: the master zone's rho c^2 and shape
            const int g = cand(slot), a = n0(g), b = n1(g), z = szone(g);
            const Real e0 = xi(slot), nnx = nx(slot), nny = ny(slot), g0 = gstar(slot);
            const Real lx = st.node_x(b) - st.node_x(a), ly = st.node_y(b) - st.node_y(a), l2 = lx * lx + ly * ly;
            const int z0 = zn(z, 0), z1 = zn(z, 1), z2 = zn(z, 2), z3 = zn(z, 3);
            const Real area = 0.5 * kmath::fabs((st.node_x(z2) - st.node_x(z0)) * (st.node_y(z3) - st.node_y(z1)) -
                                                (st.node_x(z3) - st.node_x(z1)) * (st.node_y(z2) - st.node_y(z0)));
            const Real W = hp(i) + (1.0 - e0) * hp(bidx(a)) + e0 * hp(bidx(b));
            Real k = scale * zrho(z) * zcs(z) * zcs(z) * l2 / area;
            const Real step = courant * area / (kmath::sqrt(l2) * zcs(z));  // cfl tau
            const Real kmax = hmax * hmax / (W * step * step);
            k = k < kmax ? k : kmax;
            if (rz) k *= st.node_y(s) > 0.0 ? st.node_y(s) : 0.0;
            if (!(k > 0.0)) continue;  // on the axis (rz): no area to push through
            const Real d = 1.9 / kmath::sqrt(k * W);  // the guard: only a step beyond cfl tau meets it
            dtmin = d < dtmin ? d : dtmin;
            const Real vn0 = (st.node_u(s) - (1.0 - e0) * st.node_u(a) - e0 * st.node_u(b)) * nnx +
                             (st.node_v(s) - (1.0 - e0) * st.node_v(a) - e0 * st.node_v(b)) * nny;
            const Real gh = g0 + half_dt * vn0;
            if (!(gh < 0.0)) continue;
            Real us, vs, ua, va, ub, vb;  // each node's end velocity under the other forces and its condition
            node_end_velocity(st, s, nfx(s), nfy(s), dt, us, vs);
            node_end_velocity(st, a, nfx(a), nfy(a), dt, ua, va);
            node_end_velocity(st, b, nfx(b), nfy(b), dt, ub, vb);
            const Real vn1 = (us - (1.0 - e0) * ua - e0 * ub) * nnx + (vs - (1.0 - e0) * va - e0 * vb) * nny;
            const Real c = 2.0 * zeta * kmath::sqrt(k / w(slot));
            const Real fo = (-k * gh - c * vn1) / (1.0 + dt * c * W);
            f(slot) = fo > 0.0 ? fo : 0.0;
            if (f(slot) > 0.0) ++pushing;
            m = -g0 > m ? -g0 : m;
            e += g0 < 0.0 ? 0.5 * k * g0 * g0 : 0.0;
          }
          dtv(i) = dtmin;
        },
        Kokkos::Sum<int>(active), Kokkos::Max<Real>(pen), Kokkos::Sum<Real>(energy));
    // the guard's dt bound, min-loc over the boundary nodes (ties to the lower id: any threads)
    Kokkos::parallel_reduce("crush::contact_penalty_dt", RangePolicy(0, nb), SpringDtMin{dtv, bnodes, gid0}, stiff);
  }
  // 2. per boundary node: its own pairs' forces and the ones it takes as a segment's end (its
  //    master incidences, from the search), in slot order; half a step's impulse kept for the work
  Kokkos::parallel_for(
      "crush::contact_penalty_forces", zone_policy(nb), KOKKOS_LAMBDA(const int i) {
        Real sx = 0.0, sy = 0.0;
        for (int slot = first(i); slot < first(i + 1); ++slot) {
          const Real fs = f(slot);
          sx += fs * nx(slot), sy += fs * ny(slot);
        }
        for (int q = moff(i); q < moff(i + 1); ++q) {
          const int slot = mlist(q) >> 1;
          const Real wq = (mlist(q) & 1) ? -xi(slot) : -(1.0 - xi(slot));
          const Real fs = wq * f(slot);
          sx += fs * nx(slot), sy += fs * ny(slot);
        }
        const int n = bnodes(i);
        nfx(n) += sx, nfy(n) += sy;
        // the work tally's impulse: none on a node whose velocity is prescribed or fixed (its kinetic
        // energy does not change: what a force on it does is the driver's, not the contact's)
        const bool moves = st.node_bc(n) != kBcVelocity && st.node_bc(n) != kBcFixed;
        px(i) = moves ? half_dt * sx : 0.0, py(i) = moves ? half_dt * sy : 0.0;
      });
  stats_.active = active;
  stats_.max_active = active > stats_.max_active ? active : stats_.max_active;
  stats_.max_penetration = pen > stats_.max_penetration ? pen : stats_.max_penetration;
  stats_.stored_energy = energy;
  // 3. the dt vote: the closing speed of every selected pair (as the kinematic method), and the springs
  VoteMin v{bnodes, first, cand, sel, n0, n1, bidx, xi, nx, ny, mesh.node_x, mesh.node_y, mesh.node_u, mesh.node_v,
            mesh.node_gid_offset, p_.dt_fraction};
  VoteMin::value_type best;
  Kokkos::parallel_reduce("crush::contact_dt", RangePolicy(0, nb), v, best);
  if (VoteMin::better(stiff.dt, stiff.id, best.dt, best.id)) best = stiff;
  vote_ = DtVote{};
  if (best.dt < 1.0e300) vote_ = DtVote{best.dt, cause_, best.id};
  stats_.enforce_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace crush
