// crush: after the node advance -- the contact work with the step's final velocities, and the
// rebound of the pairs that pushed and were closing at the step start.
#include "contact/contact.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "contact/contact_detail.hpp"
#include "hydro/node_advance.hpp"

namespace crush {

using namespace contact_detail;

void Contact::after_advance(const Mesh& mesh, Real dt) {
  const auto t0 = std::chrono::steady_clock::now();  // counts as enforcement time
  const NodeState st = mesh;
  const auto bnodes = s_.boundary_nodes;
  const auto dux = node_.dux, duy = node_.duy, px = node_.px, py = node_.py;
  const int nb = nb_;
  const Real omega = p_.relaxation;
  // 1. the work of the contact forces with the step's final ubar: dt sum (2P/dt) . ubar (exact: the
  //    compatible update charges it to the kinetic energy)
  //    In rz each node's share is weighted by node_work_weight (its kinetic energy moves by that).
  const auto u1 = node_.u1, v1 = node_.v1, ub = node_.ub, vb = node_.vb;
  const bool masked = ranks_ != nullptr;
  const auto wterm = node_.wterm, dkes = node_.dke;
  const auto paired = node_.paired;
  const auto own = own_;
  const Real work = sum_("crush::contact_work", nb, KOKKOS_LAMBDA(const int i)->Real {
    const int n = bnodes(i);
    dux(i) = duy(i) = 0.0;
    // the end and mean velocities, in boundary order, for the rebound
    u1(i) = st.node_u(n), v1(i) = st.node_v(n), ub(i) = st.node_ubar(n), vb(i) = st.node_vbar(n);
    const Real t = node_work_weight(st, n) * (2.0 * (px(i) * st.node_ubar(n) + py(i) * st.node_vbar(n)));
    if (masked) wterm(i) = t, dkes(i) = 0.0, paired(i) = 0;  // (the owners' terms, summed by domain.cpp)
    return t;
  });
  // 2. A pair that pushed this step closed its gap in ubar; the end velocity u = 2 ubar - u_0 then
  //    carries the approach reversed (u_rel -> -u_rel: a node-level bounce that would ring undamped).
  //    A velocity-only impulse K per pair, 0 <= K <= 2P (the pair stays net compressive), takes out
  //    the separating normal velocity: an inelastic contact, as two merged nodes would be. Positions
  //    and ubar are untouched (the zones' work is unchanged); the kinetic energy it removes,
  //    1/2 mu s^2 per pair, is contact dissipation.
  if (stats_.active == 0 || p_.method == kContactPenalty) {  // no pair pushed (or a damped spring): no rebound
    work_ = work;
    stats_.enforce_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return;
  }
  const auto pslot = pairs_.slot, pslave = pairs_.slave, ioff = inc_.off, inc = inc_.pair, act = pairs_.active_nodes;
  const auto iw = inc_.w, inx = inc_.nx, iny = inc_.ny;
  const auto pia = pairs_.ia, pib = pairs_.ib;
  const auto pxi = pairs_.xi, pnx = pairs_.nx, pny = pairs_.ny, pw = pairs_.w, pimp = pairs_.imp, kimp = pairs_.kimp;
  // the pairs that bounce, once (the sweeps used to test every pair every sweep): a pair that
  // pushed and was closing at the step start (u_0 = 2 ubar - u); one that was at rest or opening is
  // released by its own stress (the release wave), never held. In pair order: the same sweeps.
  const auto reb = rebound_.pairs, bounce = rebound_.bounce;
  const int np = pairs_.count;
  const bool accel = p_.solver == kSweepAccelerated;
  const auto wg = pairs_.wg, kold = pairs_.pold;  // accelerated: the row sums, the last projected iterate
  int nreb = 0;
  Kokkos::parallel_scan(
      "crush::contact_rebound_pairs", RangePolicy(0, np), KOKKOS_LAMBDA(const int k, int& acc, const bool final) {
        const int i = pslave(k);
        kimp(k) = 0.0;
        if (accel) kold(k) = 0.0;
        bool yes = pimp(k) > 0.0;
        if (yes) {
          const int a = pia(k), b = pib(k);
          const Real e = pxi(k);
          const Real ox = 2.0 * (ub(i) - (1.0 - e) * ub(a) - e * ub(b)) - (u1(i) - (1.0 - e) * u1(a) - e * u1(b));
          const Real oy = 2.0 * (vb(i) - (1.0 - e) * vb(a) - e * vb(b)) - (v1(i) - (1.0 - e) * v1(a) - e * v1(b));
          yes = ox * pnx(k) + oy * pny(k) < 0.0;
        }
        if (final && yes) reb(acc) = k;
        if (final) bounce(k) = yes ? 1 : 0;
        acc += yes ? 1 : 0;
      },
      nreb);
  // the nodes with an incidence on a bouncing pair: the only ones whose rebound sums can be nonzero
  // (every other node's change stays the 0 it was given in 1)
  const auto rnodes = rebound_.nodes;
  const auto kind = node_.kind;
  const auto minv = node_.minv, rax = node_.ax, ray = node_.ay;
  int nrn = 0;
  Kokkos::parallel_scan(
      "crush::contact_rebound_nodes", RangePolicy(0, pairs_.num_active), KOKKOS_LAMBDA(const int j, int& acc, const bool final) {
        const int i = act(j);
        bool any = false;
        for (int q = ioff(i); q < ioff(i + 1) && !any; ++q) any = bounce(inc(q)) != 0;
        if (final && any) rnodes(acc) = i;
        acc += any ? 1 : 0;
      },
      nrn);
  // converged as the main sweeps: no pair's residual normal velocity would move its gap by more
  // than tol in a step
  const Real tol = p_.rebound_tolerance * capture_;
  int swept = 0;
  // one bouncing pair's update from the iterate kimp holds, in the box [0, 2P], as the impulse
  // sweeps' (contact_enforce.cpp: c / d the relaxation over the pair's inverse mass for Jacobi, 1
  // over the row sum with the momentum for the accelerated sweeps); returns its residual (a
  // separating pair not yet at its cap, or one held back that is closing)
  const auto pd = accel ? wg : pw;
  const Real c = accel ? 1.0 : omega;
  // the rebound impulses pull: the slave back along -n, the segment's nodes along +n
  const NodeSums rebound_f{rnodes, ioff, inc, kind, iw, inx, iny, kimp, minv, rax, ray, px, py, dux, duy, -1.0, false};
  const auto rebound_sums = [&rebound_f, nrn, this, dux, duy]() {
    Kokkos::parallel_for("crush::contact_rebound_sums", RangePolicy(0, nrn), rebound_f);
    if (ranks_) ranks_->from_owners({dux, duy});  // the held nodes' sums, their owners'
  };
  Momentum momentum;
  Real beta = 0.0;
  for (int it = 0; it < p_.iterations; ++it) {
    beta = accel ? momentum.next(it + 1 == p_.iterations) : 0.0;
    const auto rebound_update = KOKKOS_LAMBDA(const int j)->Real {  // (beta: this sweep's, by value)
      const int k = reb(j), i = pslave(k);
      const int ia = pia(k), ib = pib(k);
      const Real e = pxi(k);
      const Real vx = u1(i) + dux(i) - (1.0 - e) * (u1(ia) + dux(ia)) - e * (u1(ib) + dux(ib));
      const Real vy = v1(i) + duy(i) - (1.0 - e) * (v1(ia) + duy(ia)) - e * (v1(ib) + duy(ib));
      const Real vn = vx * pnx(k) + vy * pny(k), y = kimp(k);
      const Real cap = 2.0 * pimp(k);
      const Real r = masked && !own(i) ? 0.0 : dt * (vn > 0.0 ? (y < cap ? vn : 0.0) : (y > 0.0 ? -vn : 0.0));
      Real kn = y + c * vn / pd(k);
      kn = kn < 0.0 ? 0.0 : (kn > cap ? cap : kn);
      if (accel) {
        kimp(k) = kn + beta * (kn - kold(k));
        kold(k) = kn;
      } else {
        kimp(k) = kn;
      }
      return r;
    };
    Real moved = jacobi_sweep("crush::contact_rebound_impulses", nreb, tol > 0.0, rebound_update);
    if (ranks_ && tol > 0.0) {
      std::vector<double> m{moved};
      ranks_->max(m);
      moved = m[0];
    }
    ++swept;
    rebound_sums();
    if (tol > 0.0 && moved <= tol) break;
  }
  if (accel && beta != 0.0) {  // stopped early: the last projected iterate
    Kokkos::parallel_for(
        "crush::contact_rebound_projected", RangePolicy(0, nreb), KOKKOS_LAMBDA(const int j) {
          const int k = reb(j);
          kimp(k) = kold(k);
        });
    rebound_sums();
  }
  stats_.rebound_sweeps += swept, ++stats_.rebound_steps;
  // (a node in no pair has no rebound: its velocity stays as it is)
  const Real dke = sum_("crush::contact_rebound_apply", pairs_.num_active, KOKKOS_LAMBDA(const int j)->Real {
    const int i = act(j), n = bnodes(i);
    const Real a0 = u1(i), b0 = v1(i), a1 = a0 + dux(i), b1 = b0 + duy(i);
    st.node_u(n) = a1;
    st.node_v(n) = b1;
    const Real e = 0.5 * st.node_mass(n) * ((a1 * a1 - a0 * a0) + (b1 * b1 - b0 * b0));
    if (masked) dkes(i) = e, paired(i) = 1;
    return e;
  });
  work_ = work + dke;
  stats_.enforce_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace crush
