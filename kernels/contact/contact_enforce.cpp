// crush: contact enforcement -- projection of the predicted positions, selection, the pairs and their
// incidence CSR, the relaxed Jacobi sweeps of the normal impulses, the node forces and the dt vote.
#include "contact/contact.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "contact/contact_detail.hpp"
#include "hydro/node_advance.hpp"

namespace crush {

using namespace contact_detail;

namespace {
// What the enforcement reports of a step: the pairs that pushed, the deepest overlap left, and the
// dt vote (the smallest dt, ties to the smaller slave id, whatever order the threads join in).
struct ContactTally {
  int active;
  Real pen, dt;
  Gid id;
};
KOKKOS_INLINE_FUNCTION void tally_init(ContactTally& a) {
  a.active = 0, a.pen = 0.0;
  a.dt = 1.7976931348623157e308;
  a.id = 9223372036854775807LL;
}
KOKKOS_INLINE_FUNCTION void tally_join(ContactTally& a, const ContactTally& b) {
  a.active += b.active;
  a.pen = b.pen > a.pen ? b.pen : a.pen;
  if (VoteMin::better(b.dt, b.id, a.dt, a.id)) a.dt = b.dt, a.id = b.id;
}
// one selected pair's part: its overlap after the impulses, and its vote from the start of the step
KOKKOS_INLINE_FUNCTION void tally_pair(ContactTally& r, Real over, Real vrel, Real lx, Real ly, Real frac, Gid id) {
  r.pen = over > r.pen ? over : r.pen;
  if (!(vrel < 0.0)) return;  // not closing
  const Real d = frac * kmath::sqrt(lx * lx + ly * ly) / -vrel;
  if (VoteMin::better(d, id, r.dt, r.id)) r.dt = d, r.id = id;
}
#define CRUSH_TALLY_REDUCER                                                                   \
  using value_type = ContactTally;                                                            \
  KOKKOS_INLINE_FUNCTION void init(value_type& a) const { tally_init(a); }                   \
  KOKKOS_INLINE_FUNCTION void join(value_type& a, const value_type& b) const { tally_join(a, b); } \
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& a, const volatile value_type& b) const { \
    ContactTally x{a.active, a.pen, a.dt, a.id};                                              \
    const ContactTally y{b.active, b.pen, b.dt, b.id};                                        \
    tally_join(x, y);                                                                         \
    a.active = x.active, a.pen = x.pen, a.dt = x.dt, a.id = x.id;                             \
  }
// over the pairs (built when any pair pushed), reading what the predict pass gathered
struct PairTally {
  CRUSH_TALLY_REDUCER
  View1<char> own;  // a pair counts on the process that owns its slave
  View1<int> slave, ia, ib;
  View1<Real> xi, nx, ny, gs, imp, dux, duy, x0, y0, u0, v0;
  View1<int> bnodes;
  Gid gid0;
  Real frac, dt;
  KOKKOS_INLINE_FUNCTION void operator()(const int k, value_type& r) const {
    const int i = slave(k), a = ia(k), b = ib(k);
    if (!own(i)) return;
    if (imp(k) > 0.0) ++r.active;
    const Real e = xi(k);
    const Real drel = (dux(i) - (1.0 - e) * dux(a) - e * dux(b)) * nx(k) + (duy(i) - (1.0 - e) * duy(a) - e * duy(b)) * ny(k);
    const Real vrel = (u0(i) - (1.0 - e) * u0(a) - e * u0(b)) * nx(k) + (v0(i) - (1.0 - e) * v0(a) - e * v0(b)) * ny(k);
    tally_pair(r, -(gs(k) + dt * drel), vrel, x0(b) - x0(a), y0(b) - y0(a), frac, gid0 + bnodes(i));
  }
};
// over the selected slots, when no pair pushed (every impulse 0: the overlap is the predicted one)
struct SlotTally {
  CRUSH_TALLY_REDUCER
  View1<char> own;
  View1<int> first, cand, sel, n0, n1, bidx;
  View1<Real> xi, nx, ny, gstar, x0, y0, u0, v0;
  View1<int> bnodes;
  Gid gid0;
  Real frac;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, value_type& r) const {
    if (!own(i)) return;
    for (int slot = first(i); slot < first(i + 1); ++slot) {
      if (!sel(slot)) continue;
      const int g = cand(slot), a = bidx(n0(g)), b = bidx(n1(g));
      const Real e = xi(slot);
      const Real vrel = (u0(i) - (1.0 - e) * u0(a) - e * u0(b)) * nx(slot) + (v0(i) - (1.0 - e) * v0(a) - e * v0(b)) * ny(slot);
      tally_pair(r, -gstar(slot), vrel, x0(b) - x0(a), y0(b) - y0(a), frac, gid0 + bnodes(i));
    }
  }
};
#undef CRUSH_TALLY_REDUCER
}  // namespace


void Contact::build_pairs() {
  const auto first = cand_.first, moff = cand_.master_off, mlist = cand_.master_list, sel = slots_.sel;
  const auto pc = pairs_.count_scratch, ic = inc_.count_scratch, pfirst = pairs_.first, ioff = inc_.off, act = pairs_.active_nodes;
  const auto pslot = pairs_.slot, pslave = pairs_.slave, inc = inc_.pair;
  const int nb = nb_;
  Kokkos::parallel_for(
      "crush::contact_pair_counts", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
        int ns = 0, nm = 0;
        for (int slot = first(i); slot < first(i + 1); ++slot) ns += sel(slot) ? 1 : 0;
        for (int q = moff(i); q < moff(i + 1); ++q) nm += sel(mlist(q) >> 1) ? 1 : 0;
        pc(i) = ns, ic(i) = ns + nm;
      });
  // one scan for both offsets: the pair count in the high 32 bits, the incidence count in the low
  // (each total is below 2^31: they index Views of int)
  using I64 = long long;
  I64 totals = 0;
  Kokkos::parallel_scan(
      "crush::contact_pair_scan", RangePolicy(0, nb + 1),
      KOKKOS_LAMBDA(const int i, I64& acc, const bool final) {
        if (final) pfirst(i) = static_cast<int>(acc >> 32), ioff(i) = static_cast<int>(acc & 0xffffffffLL);
        if (i < nb) acc += (static_cast<I64>(pc(i)) << 32) + static_cast<I64>(ic(i));
      },
      totals);
  int num_active = 0;
  Kokkos::parallel_scan(
      "crush::contact_active_scan", RangePolicy(0, nb),
      KOKKOS_LAMBDA(const int i, int& acc, const bool final) {
        if (final && ic(i) > 0) act(acc) = i;
        acc += ic(i) > 0 ? 1 : 0;
      },
      num_active);
  pairs_.count = static_cast<int>(totals >> 32), pairs_.num_active = num_active;
  // the pairs in slave order, with what the sweeps read copied from their slots (contiguous: the
  // slot arrays are gathered once, not every sweep), and slot -> pair
  const auto pos = pairs_.of_slot;
  const auto cand = cand_.seg, bidx = topo_.bidx;
  const auto n0 = s_.seg_node0, n1 = s_.seg_node1;
  const auto xi = slots_.xi, nx = slots_.nx, ny = slots_.ny, gstar = slots_.gstar, gt = slots_.gt, w = slots_.w;
  const auto pia = pairs_.ia, pib = pairs_.ib;
  const auto pxi = pairs_.xi, pnx = pairs_.nx, pny = pairs_.ny, pgs = pairs_.gs, pgt = pairs_.gt, pw = pairs_.w;
  const auto pimp = pairs_.imp;
  Kokkos::parallel_for(
      "crush::contact_pair_fill", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
        int k = pfirst(i);
        for (int slot = first(i); slot < first(i + 1); ++slot) {
          if (!sel(slot)) continue;
          const int g = cand(slot);
          pslot(k) = slot, pslave(k) = i, pos(slot) = k;
          pia(k) = bidx(n0(g)), pib(k) = bidx(n1(g));
          pxi(k) = xi(slot), pnx(k) = nx(slot), pny(k) = ny(slot);
          pgs(k) = gstar(slot), pgt(k) = gt(slot), pw(k) = w(slot);
          pimp(k) = 0.0;
          ++k;
        }
      });
  const auto iw = inc_.w, inx = inc_.nx, iny = inc_.ny;
  Kokkos::parallel_for(
      "crush::contact_incidence_fill", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
        int q = ioff(i);
        for (int slot = first(i); slot < first(i + 1); ++slot)
          if (sel(slot)) inc(q) = pos(slot), iw(q) = 1.0, inx(q) = nx(slot), iny(q) = ny(slot), ++q;
        for (int m = moff(i); m < moff(i + 1); ++m) {
          const int slot = mlist(m) >> 1;
          if (sel(slot)) {
            inc(q) = pos(slot), iw(q) = (mlist(m) & 1) ? -xi(slot) : -(1.0 - xi(slot));
            inx(q) = nx(slot), iny(q) = ny(slot), ++q;
          }
        }
      });
}

void Contact::pair_row_sums() {
  // A bound on each row sum of |A|, A the pairs' coupling (the gap change of pair k per unit impulse
  // of pair l: sum over the nodes they share of c_k c_l n_k . R n_l, c the incidence weight, R the
  // node's response under its condition, |R| <= 1/m): per node its incidences' |c| over its mass,
  // then per pair its nodes' loads times its own |c|. D - A is then diagonally dominant, so steps
  // of 1/D never overshoot (the preconditioned Lipschitz constant is at most 1), whatever the pack.
  const auto act = pairs_.active_nodes, ioff = inc_.off;
  const auto iw = inc_.w;
  const auto kind = node_.kind;
  const auto minv = node_.minv, load = node_.load;
  Kokkos::parallel_for(
      "crush::contact_node_loads", RangePolicy(0, pairs_.num_active), KOKKOS_LAMBDA(const int j) {
        const int i = act(j);
        Real s = 0.0;
        for (int q = ioff(i); q < ioff(i + 1); ++q) s += kmath::fabs(iw(q));
        load(i) = kind(i) == kNodeHeld ? 0.0 : s * minv(i);
      });
  if (ranks_) ranks_->from_owners({load});
  const auto pslave = pairs_.slave, pia = pairs_.ia, pib = pairs_.ib;
  const auto pxi = pairs_.xi, wg = pairs_.wg, pold = pairs_.pold;
  Kokkos::parallel_for(
      "crush::contact_pair_row_sums", RangePolicy(0, pairs_.count), KOKKOS_LAMBDA(const int k) {
        const Real e = pxi(k);
        wg(k) = load(pslave(k)) + (1.0 - e) * load(pia(k)) + e * load(pib(k));
        pold(k) = 0.0;
      });
}

void Contact::enforce(const Mesh& mesh, Real dt) {
  {
    const NodeState st = mesh;
    const auto nfx = mesh.node_fx, nfy = mesh.node_fy;
    const auto bnodes = s_.boundary_nodes;
    const auto dux = node_.dux, duy = node_.duy, px = node_.px, py = node_.py, predx = node_.predx, predy = node_.predy;
    const int nb = nb_;
    // 1. where each boundary node would be at the end of the step without contact, and how far that
    //    is from where the last search saw it (squared; and from where it is now)
    const auto xs = cand_.xs, ys = cand_.ys;
    const auto x0 = node_.x0, y0 = node_.y0, u0 = node_.u0, v0 = node_.v0;
    const auto minv = node_.minv, rax = node_.ax, ray = node_.ay;
    const auto kind = node_.kind;
    Real from_search = 0.0, this_step = 0.0;
    Kokkos::parallel_reduce(
        "crush::contact_predict", RangePolicy(0, nb),
        KOKKOS_LAMBDA(const int i, Real& d2s, Real& d2n) {
          const int n = bnodes(i);
          Real u1, v1;
          node_end_velocity(st, n, nfx(n), nfy(n), dt, u1, v1);
          predx(i) = st.node_x(n) + dt * (0.5 * (st.node_u(n) + u1));
          predy(i) = st.node_y(n) + dt * (0.5 * (st.node_v(n) + v1));
          dux(i) = duy(i) = px(i) = py(i) = 0.0;
          // what the later phases read of this node, in boundary order
          x0(i) = st.node_x(n), y0(i) = st.node_y(n), u0(i) = st.node_u(n), v0(i) = st.node_v(n);
          const int bc = st.node_bc(n);
          kind(i) = node_kind(bc);
          minv(i) = 1.0 / st.node_mass_a(n);
          rax(i) = bc == kBcSlide ? st.node_bc_ax(n) : 0.0;
          ray(i) = bc == kBcSlide ? st.node_bc_ay(n) : 0.0;
          const Real ax = predx(i) - xs(i), ay = predy(i) - ys(i);
          const Real bx = predx(i) - st.node_x(n), by = predy(i) - st.node_y(n);
          d2s = ax * ax + ay * ay > d2s ? ax * ax + ay * ay : d2s;
          d2n = bx * bx + by * by > d2n ? bx * bx + by * by : d2n;
        },
        Kokkos::Max<Real>(from_search), Kokkos::Max<Real>(this_step));
    if (ranks_) {  // every process's nodes decide
      std::vector<double> m{from_search, this_step};
      ranks_->max(m);
      from_search = m[0], this_step = m[1];
    }
    // a node (and so any point of a segment) that has moved more than half the margin since the
    // search could close a pair the search did not list: search again, from here, with a margin
    // that covers at least this step's motion (the max is exact: the same decision on any threads)
    if (4.0 * from_search > skin_ * skin_) {
      search(mesh, dt, 2.5 * std::sqrt(this_step));
      ++stats_.searches_triggered;
    }
  }
  if (!failure_.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();  // (a search it ran counts as search time)
  const NodeState st = mesh;
  const auto nfx = mesh.node_fx, nfy = mesh.node_fy;
  const auto bnodes = s_.boundary_nodes;
  const auto n0 = s_.seg_node0, n1 = s_.seg_node1, sbody = s_.seg_body;
  const auto cand = cand_.seg, first = cand_.first, bidx = topo_.bidx, segq = topo_.seg_q, segc = topo_.seg_c;
  const auto xi = slots_.xi, nx = slots_.nx, ny = slots_.ny, gstar = slots_.gstar, gt = slots_.gt, w = slots_.w;
  const auto sel = slots_.sel;
  const auto dux = node_.dux, duy = node_.duy, px = node_.px, py = node_.py, predx = node_.predx, predy = node_.predy;
  const auto moff = cand_.master_off, mlist = cand_.master_list;
  const int nb = nb_;
  const Real capture = capture_, omega = p_.relaxation, back = p_.recovery_speed * dt;
  const auto x0 = node_.x0, y0 = node_.y0, minv = node_.minv, rax = node_.ax, ray = node_.ay;
  const auto kind = node_.kind;
  const auto own = own_;
  const bool masked = ranks_ != nullptr;

  // 2. project each candidate; per master body keep the nearest (ties: the lower segment id)
  int pushing = 0;  // selected pairs whose predicted gap is below their target: the only ones that push
  Kokkos::parallel_reduce(
      "crush::contact_project", zone_policy(nb), KOKKOS_LAMBDA(const int i, int& need) {
        for (int slot = first(i); slot < first(i + 1); ++slot) {
          const int g = cand(slot);
          const int ia = bidx(n0(g)), ib = bidx(n1(g)), iq = segq(g), ic = segc(g);
          const SegmentProjection pr = project_on_segment(predx(i), predy(i), predx(iq), predy(iq), predx(ia),
                                                          predy(ia), predx(ib), predy(ib), predx(ic), predy(ic));
          xi(slot) = pr.xi, nx(slot) = pr.nx, ny(slot) = pr.ny, gstar(slot) = pr.gap;
          // beyond the capture distance a candidate is never selected, nor compared with one that
          // is (below): its target and inverse mass are not needed (the mesoscale case: 2/3 of them)
          if (!(pr.gap < capture && pr.gap > -capture)) {
            w(slot) = 0.0, gt(slot) = 0.0;
            continue;
          }
          // the gap at the start of the step, at the same point and along the same normal
          const Real cx = x0(ia) + pr.xi * (x0(ib) - x0(ia));
          const Real cy = y0(ia) + pr.xi * (y0(ib) - y0(ia));
          const Real g0 = (x0(i) - cx) * pr.nx + (y0(i) - cy) * pr.ny;
          // an overlap left over is taken out at no more than recovery_speed (0: kept, never grown)
          gt(slot) = g0 < 0.0 ? (g0 + back < 0.0 ? g0 + back : 0.0) : 0.0;
          // effective inverse mass along the normal, each node under its boundary condition
          Real rx, ry, ws, wa, wb;
          gathered_response(kind(i), minv(i), rax(i), ray(i), pr.nx, pr.ny, rx, ry);
          ws = rx * pr.nx + ry * pr.ny;
          gathered_response(kind(ia), minv(ia), rax(ia), ray(ia), pr.nx, pr.ny, rx, ry);
          wa = rx * pr.nx + ry * pr.ny;
          gathered_response(kind(ib), minv(ib), rax(ib), ray(ib), pr.nx, pr.ny, rx, ry);
          wb = rx * pr.nx + ry * pr.ny;
          w(slot) = ws + (1.0 - pr.xi) * (1.0 - pr.xi) * wa + pr.xi * pr.xi * wb;
        }
        for (int slot = first(i); slot < first(i + 1); ++slot) {
          // within the capture distance on either side: a pair the search always lists, whatever
          // its margin (a deeper "overlap" -- in practice a node level with a crushed grain's
          // vertex, whose sign is the one segment's -- was kept only when the margin was wide
          // enough to list it, so the results depended on how often the search ran)
          const bool best = gstar(slot) < capture && gstar(slot) > -capture &&
                            nearest_of_its_body(i, slot, first, cand, sbody, w, gstar);
          sel(slot) = best ? 1 : 0;
          if (best && gstar(slot) < gt(slot) && own(i)) ++need;
        }
      },
      Kokkos::Sum<int>(pushing));
  if (ranks_) pushing = static_cast<int>(ranks_->sum(pushing));
  // 3. relaxed Jacobi sweeps: every pair from the same iterate, then every node's sum, in order.
  //    None when no pair would push: every impulse would stay 0 (the same bits, no sweeps).
  //    The sweeps stream the selected pairs and the nodes in them alone (build_pairs); a node in no
  //    selected pair keeps the zero impulse it was given in 1.
  const int sweeps = pushing > 0 ? p_.iterations : 0;
  const bool accel = p_.solver == kSweepAccelerated;
  if (sweeps > 0) build_pairs();
  if (sweeps > 0 && accel) pair_row_sums();
  const auto pslot = pairs_.slot, pslave = pairs_.slave, ioff = inc_.off, inc = inc_.pair, act = pairs_.active_nodes;
  const auto iw = inc_.w, inx = inc_.nx, iny = inc_.ny;
  const auto pia = pairs_.ia, pib = pairs_.ib;
  const auto pxi = pairs_.xi, pnx = pairs_.nx, pny = pairs_.ny, pgs = pairs_.gs, pgt = pairs_.gt, pw = pairs_.w;
  const auto pimp = pairs_.imp;
  // converged: every pair within tol of what it asks (a pushing pair at its target gap, an idle one
  // not short of it), at the iterate the sweep started from (that sweep's small update is kept; the
  // max is exact, so the number of sweeps is the same on any number of threads)
  const Real tol = p_.sweep_tolerance * capture_;
  int swept = 0;
  // one pair's update from the iterate y that pimp holds (and the node sums read): the step to its
  // target, scaled by c / d, projected on p >= 0; returns y's residual (a pushing pair off its
  // target, or an idle one short of it). Jacobi: c the relaxation, d the pair's own inverse mass,
  // and p is the next iterate. Accelerated (FISTA): c = 1, d the row sum, and the next iterate is
  // extrapolated, y = p + beta (p - p_last); the last sweep's beta is 0, so the impulses the forces
  // take are the projected ones, never a pull.
  const auto pold = pairs_.pold;
  const auto pd = accel ? pairs_.wg : pw;
  const Real c = accel ? 1.0 : omega;
  const NodeSums node_sums_f{act, ioff, inc, kind, iw, inx, iny, pimp, minv, rax, ray, px, py, dux, duy, 1.0, true};
  const int num_active = pairs_.num_active;
  const auto node_sums = [&node_sums_f, num_active, this, dux, duy]() {
    Kokkos::parallel_for("crush::contact_node_sums", zone_policy(num_active), node_sums_f);
    if (ranks_) ranks_->from_owners({dux, duy});  // the held nodes' sums, their owners'
  };
  Momentum momentum;
  Real beta = 0.0;
  for (int it = 0; it < sweeps; ++it) {
    beta = accel ? momentum.next(it + 1 == sweeps) : 0.0;
    const auto pair_update = KOKKOS_LAMBDA(const int k)->Real {  // (beta: this sweep's, by value)
      const int i = pslave(k), ia = pia(k), ib = pib(k);
      const Real e = pxi(k);
      const Real drel = (dux(i) - (1.0 - e) * dux(ia) - e * dux(ib)) * pnx(k) +
                        (duy(i) - (1.0 - e) * duy(ia) - e * duy(ib)) * pny(k);
      const Real gap = pgs(k) + dt * drel;
      const Real y = pimp(k);
      const Real r = masked && !own(i) ? 0.0 : (y > 0.0 ? kmath::fabs(pgt(k) - gap) : (pgt(k) > gap ? pgt(k) - gap : 0.0));
      Real p = y + c * (pgt(k) - gap) / (dt * pd(k));
      p = p > 0.0 ? p : 0.0;
      if (accel) {
        pimp(k) = p + beta * (p - pold(k));
        pold(k) = p;
      } else {
        pimp(k) = p;
      }
      return r;
    };
    Real moved = jacobi_sweep("crush::contact_impulses", pairs_.count, tol > 0.0, pair_update);
    if (ranks_ && tol > 0.0) {
      std::vector<double> m{moved};
      ranks_->max(m);
      moved = m[0];
    }
    ++swept;
    node_sums();
    if (tol > 0.0 && moved <= tol) break;
  }
  if (accel && beta != 0.0) {  // stopped early: the last projected iterate, not the extrapolated one
    Kokkos::parallel_for(
        "crush::contact_projected", RangePolicy(0, pairs_.count), KOKKOS_LAMBDA(const int k) { pimp(k) = pold(k); });
    node_sums();
  }
  if (swept > 0) {
    stats_.sweeps += swept, ++stats_.sweep_steps;
    stats_.max_sweeps = swept > stats_.max_sweeps ? swept : stats_.max_sweeps;
  }
  // 4. the impulses as node forces: u changes by 2P/m over the step, the positions' ubar by P/m
  const Real two_over_dt = 2.0 / dt;
  Kokkos::parallel_for(
      "crush::contact_forces", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
        const int n = bnodes(i);
        nfx(n) += two_over_dt * px(i);
        nfy(n) += two_over_dt * py(i);
      });
  // 5. statistics (pairs that pushed, the deepest overlap left) and 6. the dt vote for the next step
  //    (no pair may close more than dt_fraction of its segment): over the pairs when they were
  //    built, else over the selected slots (no pair pushed: none has an impulse)
  ContactTally r;
  if (sweeps > 0) {
    PairTally f{own, pslave, pia, pib, pxi, pnx, pny, pgs, pimp, dux, duy, x0, y0, node_.u0, node_.v0, bnodes,
                mesh.node_gid_offset, p_.dt_fraction, dt};
    Kokkos::parallel_reduce("crush::contact_stats_dt", RangePolicy(0, pairs_.count), f, r);
  } else {
    SlotTally f{own, first, cand, sel, n0, n1, bidx, xi, nx, ny, gstar, x0, y0, node_.u0, node_.v0, bnodes,
                mesh.node_gid_offset, p_.dt_fraction};
    Kokkos::parallel_reduce("crush::contact_stats_dt", RangePolicy(0, nb), f, r);
  }
  if (ranks_) {  // every process's pairs
    r.active = static_cast<int>(ranks_->sum(r.active));
    std::vector<double> m{r.pen};
    ranks_->max(m);
    r.pen = m[0];
  }
  stats_.active = r.active;
  stats_.max_active = r.active > stats_.max_active ? r.active : stats_.max_active;
  stats_.max_penetration = r.pen > stats_.max_penetration ? r.pen : stats_.max_penetration;
  vote_ = DtVote{};
  if (r.dt < 1.0e300) vote_ = DtVote{r.dt, cause_, r.id};
  stats_.enforce_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace crush
