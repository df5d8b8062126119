// crush: contact enforcement -- projection of the predicted positions, the relaxed Jacobi sweeps of
// the normal impulses, the node forces, the work tally and the dt vote. See contact.hpp.
#include "contact/contact.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "hydro/node_advance.hpp"

namespace crush {

namespace {
template <class T>
View1<T> zeros(const char* name, size_t n) {
  return View1<T>(std::string(name), n);
}

// The dt vote's reduction: the smallest dt, ties to the smaller id (the slave node's global id),
// whatever order threads join in.
struct VoteMin {
  struct value_type {
    Real dt;
    Gid id;
  };
  View1<int> bnodes, first, cand, sel, n0, n1, bidx;
  View1<Real> xi, nx, ny;
  View1<Real> x, y, u, v;
  Gid gid0;
  Real frac;
  KOKKOS_INLINE_FUNCTION void init(value_type& a) const {
    a.dt = 1.7976931348623157e308;
    a.id = 9223372036854775807LL;
  }
  KOKKOS_INLINE_FUNCTION static bool better(Real d, Gid i, Real bd, Gid bi) { return d < bd || (d == bd && i < bi); }
  KOKKOS_INLINE_FUNCTION void join(value_type& a, const value_type& b) const {
    if (better(b.dt, b.id, a.dt, a.id)) a = b;
  }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& a, const volatile value_type& b) const {
    if (better(b.dt, b.id, a.dt, a.id)) a.dt = b.dt, a.id = b.id;
  }
  KOKKOS_INLINE_FUNCTION void operator()(const int i, value_type& best) const {
    const int s = bnodes(i);
    for (int slot = first(i); slot < first(i + 1); ++slot) {
      if (!sel(slot)) continue;
      const int g = cand(slot), a = n0(g), b = n1(g);
      const Real w = xi(slot);
      const Real vrel = (u(s) - (1.0 - w) * u(a) - w * u(b)) * nx(slot) + (v(s) - (1.0 - w) * v(a) - w * v(b)) * ny(slot);
      if (!(vrel < 0.0)) continue;  // not closing
      const Real lx = x(b) - x(a), ly = y(b) - y(a);
      const Real d = frac * kmath::sqrt(lx * lx + ly * ly) / -vrel;
      const Gid id = gid0 + s;
      if (better(d, id, best.dt, best.id)) best.dt = d, best.id = id;
    }
  }
};
// The impulse boundary node i receives from the selected pairs it is in (its compact incidences,
// build_pairs), p one per pair along the pair's normal: +p as the slave, -(1 - xi) p and -xi p as
// the segment's start and end node. Each incidence carries its pair, its signed weight (1, -(1 - xi)
// or -xi) and the pair's normal, in the node's order: the sweeps stream them and gather only p.
// (w p n with w negated is the same bits as the subtraction it replaced: negation is exact.)
KOKKOS_INLINE_FUNCTION void incidence_impulse_sum(int i, const View1<int>& ioff, const View1<int>& inc,
                                                  const View1<Real>& iw, const View1<Real>& inx,
                                                  const View1<Real>& iny, const View1<Real>& p, Real& sx, Real& sy) {
  sx = 0.0, sy = 0.0;
  for (int q = ioff(i); q < ioff(i + 1); ++q) {
    const Real wp = iw(q) * p(inc(q));
    sx += wp * inx(q), sy += wp * iny(q);
  }
}

// One Jacobi sweep of n independent updates, f(k) returning update k's residual (at the iterate it
// started from): the residuals' max when a tolerance asks for it (a reduction, exact, so the same on
// any number of threads; on a GPU a host sync), else a plain launch and 0. The impulse sweeps and the
// rebound's share it.
template <class F>
Real jacobi_sweep(const char* name, int n, bool want_max, const F& f) {
  Real m = 0.0;
  if (want_max)
    Kokkos::parallel_reduce(
        name, RangePolicy(0, n),
        KOKKOS_LAMBDA(const int k, Real& mm) {
          const Real r = f(k);
          mm = r > mm ? r : mm;
        },
        Kokkos::Max<Real>(m));
  else
    Kokkos::parallel_for(name, RangePolicy(0, n), KOKKOS_LAMBDA(const int k) { f(k); });
  return m;
}

// node -> its index in the surface's boundary-node list (-1: not on a surface)
View1<int> boundary_index(int num_nodes, const Surface& s) {
  View1<int> bidx("contact_node_bidx", num_nodes);
  Kokkos::deep_copy(bidx, -1);
  const auto bnodes = s.boundary_nodes;
  Kokkos::parallel_for(
      "crush::contact_bidx", RangePolicy(0, s.num_boundary_nodes), KOKKOS_LAMBDA(const int i) { bidx(bnodes(i)) = i; });
  return bidx;
}

}  // namespace

// the shortest surface segment (the default capture distance is half of it)
Real shortest_surface_segment(const Mesh& mesh, const Surface& s) {
  const auto nx = mesh.node_x, ny = mesh.node_y;
  const auto n0 = s.seg_node0, n1 = s.seg_node1;
  Real lmin = 1.0e300;
  Kokkos::parallel_reduce(
      "crush::contact_shortest_segment", RangePolicy(0, s.num_segments),
      KOKKOS_LAMBDA(const int g, Real& m) {
        const Real dx = nx(n1(g)) - nx(n0(g)), dy = ny(n1(g)) - ny(n0(g));
        const Real l = kmath::sqrt(dx * dx + dy * dy);
        m = l < m ? l : m;
      },
      Kokkos::Min<Real>(lmin));
  return lmin;
}

Contact::Contact(const Mesh& mesh, const Surface& surface, const ContactParams& p) : p_(p), s_(surface) {
  if (p_.search_every < 1 || p_.iterations < 1 || p_.max_candidates < 1)
    throw std::invalid_argument("contact: search_every, iterations and max_candidates must be positive");
  nb_ = s_.num_boundary_nodes;
  K_ = p_.max_candidates;
  nseg_ = s_.num_segments;
  cause_ = register_dt_cause("contact");
  node_bidx_ = boundary_index(mesh.num_nodes, s_);
  {  // each segment's neighbours along its body's boundary loop: the vertex's angle decides which
     // side of it is inside (project_on_segment). Of two candidates (a node where the body pinches),
     // the lower segment id.
    auto h0 = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.seg_node0);
    auto h1 = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.seg_node1);
    auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.seg_body);
    auto off = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.node_seg_offset);
    auto lst = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.node_seg_list);
    auto bi = Kokkos::create_mirror_view_and_copy(HostSpace(), node_bidx_);
    seg_q_ = View1<int>("contact_seg_prev_node", nseg_);
    seg_c_ = View1<int>("contact_seg_next_node", nseg_);
    auto hq = Kokkos::create_mirror_view(seg_q_);
    auto hc = Kokkos::create_mirror_view(seg_c_);
    for (int g = 0; g < nseg_; ++g) {
      int q = -1, c = -1;
      const int a = h0(g), b = h1(g);
      for (int k = off(a); k < off(a + 1) && q < 0; ++k) {
        const int h = lst(k);
        if (h != g && h1(h) == a && hb(h) == hb(g)) q = h0(h);
      }
      for (int k = off(b); k < off(b + 1) && c < 0; ++k) {
        const int h = lst(k);
        if (h != g && h0(h) == b && hb(h) == hb(g)) c = h1(h);
      }
      // (an open end cannot happen on closed loops; were one there, the segment folded back on
      // itself stands in: that vertex then reads as convex, the projection's old rule)
      hq(g) = bi(q >= 0 ? q : b);
      hc(g) = bi(c >= 0 ? c : a);
    }
    Kokkos::deep_copy(seg_q_, hq);
    Kokkos::deep_copy(seg_c_, hc);
  }
  min_seg_ = shortest_surface_segment(mesh, s_);
  const Real lmin = min_seg_;
  capture_ = p_.capture > 0.0 ? p_.capture : 0.5 * lmin;
  if (p_.num_groups > 0) {
    body_group_ = View1<int>("contact_body_group", p_.body_group.size());
    group_mask_ = View1<char>("contact_group_mask", p_.group_mask.size());
    auto hg = Kokkos::create_mirror_view(body_group_);
    auto hm = Kokkos::create_mirror_view(group_mask_);
    for (size_t i = 0; i < p_.body_group.size(); ++i) hg(i) = p_.body_group[i];
    for (size_t i = 0; i < p_.group_mask.size(); ++i) hm(i) = p_.group_mask[i];
    Kokkos::deep_copy(body_group_, hg);
    Kokkos::deep_copy(group_mask_, hm);
  }
  {  // a body whose every node is fixed is a rigid obstacle: its surface pushes along its own normals
     // only (master, never slave), so a fixed frictionless wall exerts no force along itself
    auto bc = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_bc);
    auto nbd = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_body);
    rigid_ = View1<char>("contact_rigid_body", mesh.num_bodies > 0 ? mesh.num_bodies : 1);
    auto hr = Kokkos::create_mirror_view(rigid_);
    for (size_t b = 0; b < hr.extent(0); ++b) hr(b) = 1;
    for (size_t n = 0; n < bc.extent(0); ++n)
      if (bc(n) != kBcFixed) hr(nbd(n)) = 0;
    Kokkos::deep_copy(rigid_, hr);
  }
  tmp_seg_ = zeros<int>("contact_search_slots", static_cast<size_t>(nb_) * K_);
  tmp_count_ = zeros<int>("contact_search_count", nb_);
  cand_first_ = zeros<int>("contact_cand_first", nb_ + 1);
  reserve_candidates(0);
  dux_ = zeros<Real>("contact_dux", nb_);
  duy_ = zeros<Real>("contact_duy", nb_);
  px_ = zeros<Real>("contact_px", nb_);
  py_ = zeros<Real>("contact_py", nb_);
  predx_ = zeros<Real>("contact_pred_x", nb_);
  predy_ = zeros<Real>("contact_pred_y", nb_);
  mi_off_ = zeros<int>("contact_mi_off", nb_ + 1);
  mi_list_ = zeros<int>("contact_mi_list", 0);
  ss_g_ = zeros<int>("contact_sorted_seg", nseg_);
  ss_body_ = zeros<int>("contact_sorted_seg_body", nseg_);
  ss_ax_ = zeros<Real>("contact_sorted_seg_ax", nseg_);
  ss_ay_ = zeros<Real>("contact_sorted_seg_ay", nseg_);
  ss_tx_ = zeros<Real>("contact_sorted_seg_tx", nseg_);
  ss_ty_ = zeros<Real>("contact_sorted_seg_ty", nseg_);
  xs_ = zeros<Real>("contact_search_x", nb_);
  ys_ = zeros<Real>("contact_search_y", nb_);
  pair_first_ = zeros<int>("contact_pair_first", nb_ + 1);
  inc_off_ = zeros<int>("contact_inc_off", nb_ + 1);
  act_ = zeros<int>("contact_active_nodes", nb_ + 1);
  pcount_ = zeros<int>("contact_pair_count", nb_);
  icount_ = zeros<int>("contact_inc_count", nb_);
  rnodes_ = zeros<int>("contact_rebound_nodes", nb_);
}

void Contact::reserve_candidates(int n) {
  if (n <= cap_ && cand_seg_.extent(0) > 0) return;
  cap_ = n + n / 2 + 64;  // grow by half at a time: a packing's candidate count drifts slowly
  const size_t c = static_cast<size_t>(cap_);
  cand_seg_ = zeros<int>("contact_cand_seg", c);
  xi_ = zeros<Real>("contact_xi", c);
  nx_ = zeros<Real>("contact_nx", c);
  ny_ = zeros<Real>("contact_ny", c);
  gstar_ = zeros<Real>("contact_gstar", c);
  gt_ = zeros<Real>("contact_gt", c);
  w_ = zeros<Real>("contact_w", c);
  imp_ = zeros<Real>("contact_impulse", c);
  pos_ = zeros<int>("contact_pair_of_slot", c);
  p_ia_ = zeros<int>("contact_pair_seg_start", c);
  p_ib_ = zeros<int>("contact_pair_seg_end", c);
  p_xi_ = zeros<Real>("contact_pair_xi", c);
  p_nx_ = zeros<Real>("contact_pair_nx", c);
  p_ny_ = zeros<Real>("contact_pair_ny", c);
  p_gs_ = zeros<Real>("contact_pair_gstar", c);
  p_gt_ = zeros<Real>("contact_pair_gt", c);
  p_w_ = zeros<Real>("contact_pair_w", c);
  p_imp_ = zeros<Real>("contact_pair_impulse", c);
  p_kimp_ = zeros<Real>("contact_pair_rebound_impulse", c);
  sel_ = zeros<int>("contact_selected", c);
  pair_slot_ = zeros<int>("contact_pair_slot", c);
  pair_slave_ = zeros<int>("contact_pair_slave", c);
  inc_ = zeros<int>("contact_incidences", 3 * c);
  inc_w_ = zeros<Real>("contact_incidence_weight", 3 * c);
  inc_nx_ = zeros<Real>("contact_incidence_nx", 3 * c);
  inc_ny_ = zeros<Real>("contact_incidence_ny", 3 * c);
  rebound_ = zeros<int>("contact_rebound_pairs", c + 1);
  bounce_ = zeros<int>("contact_pair_bounces", c);
}

void Contact::build_pairs() {
  const auto first = cand_first_, moff = mi_off_, mlist = mi_list_, sel = sel_;
  const auto pc = pcount_, ic = icount_, pfirst = pair_first_, ioff = inc_off_, act = act_;
  const auto pslot = pair_slot_, pslave = pair_slave_, inc = inc_;
  const int nb = nb_;
  Kokkos::parallel_for(
      "crush::contact_pair_counts", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
        int ns = 0, nm = 0;
        for (int slot = first(i); slot < first(i + 1); ++slot) ns += sel(slot) ? 1 : 0;
        for (int q = moff(i); q < moff(i + 1); ++q) nm += sel(mlist(q) >> 1) ? 1 : 0;
        pc(i) = ns, ic(i) = ns + nm;
      });
  Kokkos::parallel_scan(
      "crush::contact_pair_scan", RangePolicy(0, nb + 1), KOKKOS_LAMBDA(const int i, int& acc, const bool final) {
        if (final) pfirst(i) = acc;
        if (i < nb) acc += pc(i);
      });
  Kokkos::parallel_scan(
      "crush::contact_inc_scan", RangePolicy(0, nb + 1), KOKKOS_LAMBDA(const int i, int& acc, const bool final) {
        if (final) ioff(i) = acc;
        if (i < nb) acc += ic(i);
      });
  Kokkos::parallel_scan(
      "crush::contact_active_scan", RangePolicy(0, nb + 1), KOKKOS_LAMBDA(const int i, int& acc, const bool final) {
        if (final && i < nb && ic(i) > 0) act(acc) = i;
        if (final && i == nb) act(nb) = acc;  // the count, read back below
        if (i < nb) acc += ic(i) > 0 ? 1 : 0;
      });
  const auto pos = pos_;
  Kokkos::parallel_for(
      "crush::contact_pair_fill", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
        int p = pfirst(i);
        for (int slot = first(i); slot < first(i + 1); ++slot)
          if (sel(slot)) pslot(p) = slot, pslave(p) = i, pos(slot) = p, ++p;
      });
  const auto iw = inc_w_, inx = inc_nx_, iny = inc_ny_;
  const auto xi = xi_, nx = nx_, ny = ny_;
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
  auto h1 = Kokkos::create_mirror_view_and_copy(HostSpace(), Kokkos::subview(pfirst, std::make_pair(nb, nb + 1)));
  auto h2 = Kokkos::create_mirror_view_and_copy(HostSpace(), Kokkos::subview(act, std::make_pair(nb, nb + 1)));
  npair_ = h1(0), nact_ = h2(0);
  // the pairs' data in pair order
  const auto cand = cand_seg_, bidx = node_bidx_;
  const auto n0 = s_.seg_node0, n1 = s_.seg_node1;
  const auto gstar = gstar_, gt = gt_, w = w_;
  const auto pia = p_ia_, pib = p_ib_;
  const auto pxi = p_xi_, pnx = p_nx_, pny = p_ny_, pgs = p_gs_, pgt = p_gt_, pw = p_w_;
  const auto pimp = p_imp_;
  Kokkos::parallel_for(
      "crush::contact_pair_pack", RangePolicy(0, npair_), KOKKOS_LAMBDA(const int k) {
        const int slot = pslot(k), g = cand(slot);
        pia(k) = bidx(n0(g)), pib(k) = bidx(n1(g));
        pxi(k) = xi(slot), pnx(k) = nx(slot), pny(k) = ny(slot);
        pgs(k) = gstar(slot), pgt(k) = gt(slot), pw(k) = w(slot);
        pimp(k) = 0.0;
      });
}

void Contact::apply(const Mesh& mesh, const ZoneState&, Real dt) {
  if (!searched_ || cycle_ % p_.search_every == 0) search(mesh, dt);
  searched_ = true;
  ++cycle_;
  if (!failure_.empty()) return;
  enforce(mesh, dt);
}

void Contact::enforce(const Mesh& mesh, Real dt) {
  {
    const NodeState st = mesh;
    const auto nfx = mesh.node_fx, nfy = mesh.node_fy;
    const auto bnodes = s_.boundary_nodes;
    const auto dux = dux_, duy = duy_, px = px_, py = py_, predx = predx_, predy = predy_;
    const int nb = nb_;
    // 1. where each boundary node would be at the end of the step without contact, and how far that
    //    is from where the last search saw it (squared; and from where it is now)
    const auto xs = xs_, ys = ys_;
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
          const Real ax = predx(i) - xs(i), ay = predy(i) - ys(i);
          const Real bx = predx(i) - st.node_x(n), by = predy(i) - st.node_y(n);
          d2s = ax * ax + ay * ay > d2s ? ax * ax + ay * ay : d2s;
          d2n = bx * bx + by * by > d2n ? bx * bx + by * by : d2n;
        },
        Kokkos::Max<Real>(from_search), Kokkos::Max<Real>(this_step));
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
  const auto cand = cand_seg_, first = cand_first_, bidx = node_bidx_, segq = seg_q_, segc = seg_c_;
  const auto xi = xi_, nx = nx_, ny = ny_, gstar = gstar_, gt = gt_, w = w_, imp = imp_;
  const auto sel = sel_;
  const auto dux = dux_, duy = duy_, px = px_, py = py_, predx = predx_, predy = predy_;
  const auto moff = mi_off_, mlist = mi_list_;
  const int nb = nb_;
  const Real capture = capture_, omega = p_.relaxation, back = p_.recovery_speed * dt;

  // 2. project each candidate; per master body keep the nearest (ties: the lower segment id)
  int pushing = 0;  // selected pairs whose predicted gap is below their target: the only ones that push
  Kokkos::parallel_reduce(
      "crush::contact_project", zone_policy(nb), KOKKOS_LAMBDA(const int i, int& need) {
        const int s = bnodes(i);
        for (int slot = first(i); slot < first(i + 1); ++slot) {
          const int g = cand(slot);
          const int ia = bidx(n0(g)), ib = bidx(n1(g)), iq = segq(g), ic = segc(g);
          const SegmentProjection pr = project_on_segment(predx(i), predy(i), predx(iq), predy(iq), predx(ia),
                                                          predy(ia), predx(ib), predy(ib), predx(ic), predy(ic));
          xi(slot) = pr.xi, nx(slot) = pr.nx, ny(slot) = pr.ny, gstar(slot) = pr.gap;
          imp(slot) = 0.0;
          // beyond the capture distance a candidate is never selected, nor compared with one that
          // is (below): its target and inverse mass are not needed (the mesoscale case: 2/3 of them)
          if (!(pr.gap < capture && pr.gap > -capture)) {
            w(slot) = 0.0, gt(slot) = 0.0;
            continue;
          }
          // the gap at the start of the step, at the same point and along the same normal
          const int a = n0(g), b = n1(g);
          const Real cx = st.node_x(a) + pr.xi * (st.node_x(b) - st.node_x(a));
          const Real cy = st.node_y(a) + pr.xi * (st.node_y(b) - st.node_y(a));
          const Real g0 = (st.node_x(s) - cx) * pr.nx + (st.node_y(s) - cy) * pr.ny;
          // an overlap left over is taken out at no more than recovery_speed (0: kept, never grown)
          gt(slot) = g0 < 0.0 ? (g0 + back < 0.0 ? g0 + back : 0.0) : 0.0;
          // effective inverse mass along the normal, each node under its boundary condition
          Real rx, ry, ws, wa, wb;
          node_impulse_response(st, s, pr.nx, pr.ny, rx, ry);
          ws = rx * pr.nx + ry * pr.ny;
          node_impulse_response(st, a, pr.nx, pr.ny, rx, ry);
          wa = rx * pr.nx + ry * pr.ny;
          node_impulse_response(st, b, pr.nx, pr.ny, rx, ry);
          wb = rx * pr.nx + ry * pr.ny;
          w(slot) = ws + (1.0 - pr.xi) * (1.0 - pr.xi) * wa + pr.xi * pr.xi * wb;
        }
        for (int slot = first(i); slot < first(i + 1); ++slot) {
          const int g = cand(slot);
          // within the capture distance on either side: a pair the search always lists, whatever
          // its margin (a deeper "overlap" -- in practice a node level with a crushed grain's
          // vertex, whose sign is the one segment's -- was kept only when the margin was wide
          // enough to list it, so the results depended on how often the search ran)
          bool best = w(slot) > 0.0 && gstar(slot) < capture && gstar(slot) > -capture;
          for (int o = first(i); o < first(i + 1) && best; ++o) {
            const int h = cand(o);
            if (o == slot || sbody(h) != sbody(g) || !(w(o) > 0.0)) continue;
            const Real a = kmath::fabs(gstar(o)), b = kmath::fabs(gstar(slot));
            if (a < b || (a == b && h < g)) best = false;
          }
          sel(slot) = best ? 1 : 0;
          if (best && gstar(slot) < gt(slot)) ++need;
        }
      },
      Kokkos::Sum<int>(pushing));
  // 3. relaxed Jacobi sweeps: every pair from the same iterate, then every node's sum, in order.
  //    None when no pair would push: every impulse would stay 0 (the same bits, no sweeps).
  //    The sweeps stream the selected pairs and the nodes in them alone (build_pairs); a node in no
  //    selected pair keeps the zero impulse it was given in 1.
  const int sweeps = pushing > 0 ? p_.iterations : 0;
  if (sweeps > 0) build_pairs();
  const auto pslot = pair_slot_, pslave = pair_slave_, ioff = inc_off_, inc = inc_, act = act_;
  const auto iw = inc_w_, inx = inc_nx_, iny = inc_ny_;
  const auto pia = p_ia_, pib = p_ib_;
  const auto pxi = p_xi_, pnx = p_nx_, pny = p_ny_, pgs = p_gs_, pgt = p_gt_, pw = p_w_;
  const auto pimp = p_imp_;
  // converged: every pair within tol of what it asks (a pushing pair at its target gap, an idle one
  // not short of it), at the iterate the sweep started from (that sweep's small update is kept; the
  // max is exact, so the number of sweeps is the same on any number of threads)
  const Real tol = p_.sweep_tolerance * capture_;
  int swept = 0;
  // one pair's update; returns the iterate's residual (a pushing pair off its target, or an idle
  // one short of it)
  const auto pair_update = KOKKOS_LAMBDA(const int k)->Real {
    const int i = pslave(k), ia = pia(k), ib = pib(k);
    const Real e = pxi(k);
    const Real drel = (dux(i) - (1.0 - e) * dux(ia) - e * dux(ib)) * pnx(k) +
                      (duy(i) - (1.0 - e) * duy(ia) - e * duy(ib)) * pny(k);
    const Real gap = pgs(k) + dt * drel;
    const Real r = pimp(k) > 0.0 ? kmath::fabs(pgt(k) - gap) : (pgt(k) > gap ? pgt(k) - gap : 0.0);
    const Real p = pimp(k) + omega * (pgt(k) - gap) / (dt * pw(k));
    pimp(k) = p > 0.0 ? p : 0.0;
    return r;
  };
  for (int it = 0; it < sweeps; ++it) {
    const Real moved = jacobi_sweep("crush::contact_impulses", npair_, tol > 0.0, pair_update);
    ++swept;
    Kokkos::parallel_for(
        "crush::contact_node_sums", zone_policy(nact_), KOKKOS_LAMBDA(const int j) {
          const int i = act(j);
          Real sx, sy;
          incidence_impulse_sum(i, ioff, inc, iw, inx, iny, pimp, sx, sy);
          px(i) = sx, py(i) = sy;
          Real rx, ry;
          node_impulse_response(st, bnodes(i), sx, sy, rx, ry);
          dux(i) = rx, duy(i) = ry;
        });
    if (tol > 0.0 && moved <= tol) break;
  }
  if (swept > 0) {
    stats_.sweeps += swept, ++stats_.sweep_steps;
    stats_.max_sweeps = swept > stats_.max_sweeps ? swept : stats_.max_sweeps;
  }
  if (sweeps > 0)  // the pairs' impulses back to their slots (the statistics, the rebound read them)
    Kokkos::parallel_for(
        "crush::contact_impulse_slots", RangePolicy(0, npair_), KOKKOS_LAMBDA(const int k) { imp(pslot(k)) = pimp(k); });
  // 4. the impulses as node forces: u changes by 2P/m over the step, the positions' ubar by P/m
  const Real two_over_dt = 2.0 / dt;
  Kokkos::parallel_for(
      "crush::contact_forces", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
        const int n = bnodes(i);
        nfx(n) += two_over_dt * px(i);
        nfy(n) += two_over_dt * py(i);
      });
  // 5. statistics: pairs that pushed, the deepest overlap left
  int active = 0;
  Real pen = 0.0;
  Kokkos::parallel_reduce(
      "crush::contact_stats", RangePolicy(0, nb),
      KOKKOS_LAMBDA(const int i, int& a, Real& m) {
        for (int slot = first(i); slot < first(i + 1); ++slot) {
          if (!sel(slot)) continue;
          if (imp(slot) > 0.0) ++a;
          const int g = cand(slot), ia = bidx(n0(g)), ib = bidx(n1(g));
          const Real e = xi(slot);
          const Real drel = (dux(i) - (1.0 - e) * dux(ia) - e * dux(ib)) * nx(slot) +
                            (duy(i) - (1.0 - e) * duy(ia) - e * duy(ib)) * ny(slot);
          const Real over = -(gstar(slot) + dt * drel);
          m = over > m ? over : m;
        }
      },
      Kokkos::Sum<int>(active), Kokkos::Max<Real>(pen));
  stats_.active = active;
  stats_.max_active = active > stats_.max_active ? active : stats_.max_active;
  stats_.max_penetration = pen > stats_.max_penetration ? pen : stats_.max_penetration;
  // 6. the dt vote for the next step: no pair may close more than dt_fraction of its segment
  VoteMin f{bnodes, first, cand, sel, n0, n1, bidx, xi, nx, ny, mesh.node_x, mesh.node_y, mesh.node_u, mesh.node_v,
            mesh.node_gid_offset, p_.dt_fraction};
  VoteMin::value_type best;
  Kokkos::parallel_reduce("crush::contact_dt", RangePolicy(0, nb), f, best);
  vote_ = DtVote{};
  if (best.dt < 1.0e300) vote_ = DtVote{best.dt, cause_, best.id};
  stats_.enforce_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Contact::after_advance(const Mesh& mesh, Real dt) {
  const auto t0 = std::chrono::steady_clock::now();  // counts as enforcement time
  const NodeState st = mesh;
  const auto bnodes = s_.boundary_nodes;
  const auto dux = dux_, duy = duy_, px = px_, py = py_;
  const int nb = nb_;
  const Real omega = p_.relaxation;
  // 1. the work of the contact forces with the step's final ubar: dt sum (2P/dt) . ubar (exact: the
  //    compatible update charges it to the kinetic energy)
  //    In rz each node's share is weighted by node_work_weight (its kinetic energy moves by that).
  Real work = 0.0;
  Kokkos::parallel_reduce(
      "crush::contact_work", RangePolicy(0, nb),
      KOKKOS_LAMBDA(const int i, Real& sum) {
        const int n = bnodes(i);
        sum += node_work_weight(st, n) * (2.0 * (px(i) * st.node_ubar(n) + py(i) * st.node_vbar(n)));
        dux(i) = duy(i) = 0.0;
      },
      work);
  // 2. A pair that pushed this step closed its gap in ubar; the end velocity u = 2 ubar - u_0 then
  //    carries the approach reversed (u_rel -> -u_rel: a node-level bounce that would ring undamped).
  //    A velocity-only impulse K per pair, 0 <= K <= 2P (the pair stays net compressive), takes out
  //    the separating normal velocity: an inelastic contact, as two merged nodes would be. Positions
  //    and ubar are untouched (the zones' work is unchanged); the kinetic energy it removes,
  //    1/2 mu s^2 per pair, is contact dissipation.
  if (stats_.active == 0) {  // no pair pushed: no rebound to take out
    work_ = work;
    stats_.enforce_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return;
  }
  const auto pslot = pair_slot_, pslave = pair_slave_, ioff = inc_off_, inc = inc_, act = act_;
  const auto iw = inc_w_, inx = inc_nx_, iny = inc_ny_;
  const auto pia = p_ia_, pib = p_ib_;
  const auto pxi = p_xi_, pnx = p_nx_, pny = p_ny_, pw = p_w_, pimp = p_imp_, kimp = p_kimp_;
  Kokkos::parallel_for(
      "crush::contact_k_init", RangePolicy(0, npair_), KOKKOS_LAMBDA(const int k) { kimp(k) = 0.0; });
  // the pairs that bounce, once (the sweeps used to test every pair every sweep): a pair that
  // pushed and was closing at the step start (u_0 = 2 ubar - u); one that was at rest or opening is
  // released by its own stress (the release wave), never held. In pair order: the same sweeps.
  const auto reb = rebound_, bounce = bounce_;
  const int np = npair_;
  int nreb = 0;
  Kokkos::parallel_scan(
      "crush::contact_rebound_pairs", RangePolicy(0, np), KOKKOS_LAMBDA(const int k, int& acc, const bool final) {
        const int i = pslave(k), s = bnodes(i);
        bool yes = pimp(k) > 0.0;
        if (yes) {
          const int a = bnodes(pia(k)), b = bnodes(pib(k));
          const Real e = pxi(k);
          const Real ox = 2.0 * (st.node_ubar(s) - (1.0 - e) * st.node_ubar(a) - e * st.node_ubar(b)) -
                          (st.node_u(s) - (1.0 - e) * st.node_u(a) - e * st.node_u(b));
          const Real oy = 2.0 * (st.node_vbar(s) - (1.0 - e) * st.node_vbar(a) - e * st.node_vbar(b)) -
                          (st.node_v(s) - (1.0 - e) * st.node_v(a) - e * st.node_v(b));
          yes = ox * pnx(k) + oy * pny(k) < 0.0;
        }
        if (final && yes) reb(acc) = k;
        if (final) bounce(k) = yes ? 1 : 0;
        acc += yes ? 1 : 0;
      },
      nreb);
  // the nodes with an incidence on a bouncing pair: the only ones whose rebound sums can be nonzero
  // (every other node's change stays the 0 it was given in 1)
  const auto rnodes = rnodes_;
  int nrn = 0;
  Kokkos::parallel_scan(
      "crush::contact_rebound_nodes", RangePolicy(0, nact_), KOKKOS_LAMBDA(const int j, int& acc, const bool final) {
        const int i = act(j);
        bool any = false;
        for (int q = ioff(i); q < ioff(i + 1) && !any; ++q) any = bounce(inc(q)) != 0;
        if (final && any) rnodes(acc) = i;
        acc += any ? 1 : 0;
      },
      nrn);
  // converged as the main sweeps: no pair's residual normal velocity would move its gap by more
  // than tol in a step
  const Real tol = p_.sweep_tolerance * capture_;
  int swept = 0;
  // one bouncing pair's update; returns its residual (a separating pair not yet at its cap, or one
  // held back that is closing)
  const auto rebound_update = KOKKOS_LAMBDA(const int j)->Real {
    const int k = reb(j), i = pslave(k), s = bnodes(i);
    const int ia = pia(k), ib = pib(k), a = bnodes(ia), b = bnodes(ib);
    const Real e = pxi(k);
    const Real vx = st.node_u(s) + dux(i) - (1.0 - e) * (st.node_u(a) + dux(ia)) - e * (st.node_u(b) + dux(ib));
    const Real vy = st.node_v(s) + duy(i) - (1.0 - e) * (st.node_v(a) + duy(ia)) - e * (st.node_v(b) + duy(ib));
    const Real vn = vx * pnx(k) + vy * pny(k), k0 = kimp(k);
    const Real cap = 2.0 * pimp(k);
    const Real r = dt * (vn > 0.0 ? (k0 < cap ? vn : 0.0) : (k0 > 0.0 ? -vn : 0.0));
    const Real kn = k0 + omega * vn / pw(k);
    kimp(k) = kn < 0.0 ? 0.0 : (kn > cap ? cap : kn);
    return r;
  };
  for (int it = 0; it < p_.iterations; ++it) {
    const Real moved = jacobi_sweep("crush::contact_rebound_impulses", nreb, tol > 0.0, rebound_update);
    ++swept;
    Kokkos::parallel_for(
        "crush::contact_rebound_sums", RangePolicy(0, nrn), KOKKOS_LAMBDA(const int j) {
          const int i = rnodes(j);
          Real sx, sy;  // the rebound impulses pull: the slave back along -n, the segment's nodes along +n
          incidence_impulse_sum(i, ioff, inc, iw, inx, iny, kimp, sx, sy);
          sx = -sx, sy = -sy;
          Real rx, ry;
          node_impulse_response(st, bnodes(i), sx, sy, rx, ry);
          dux(i) = rx, duy(i) = ry;
        });
    if (tol > 0.0 && moved <= tol) break;
  }
  stats_.rebound_sweeps += swept, ++stats_.rebound_steps;
  Real dke = 0.0;  // (a node in no pair has no rebound: its velocity stays as it is)
  Kokkos::parallel_reduce(
      "crush::contact_rebound_apply", RangePolicy(0, nact_),
      KOKKOS_LAMBDA(const int j, Real& sum) {
        const int i = act(j), n = bnodes(i);
        const Real u0 = st.node_u(n), v0 = st.node_v(n), u1 = u0 + dux(i), v1 = v0 + duy(i);
        sum += 0.5 * st.node_mass(n) * ((u1 * u1 - u0 * u0) + (v1 * v1 - v0 * v0));
        st.node_u(n) = u1;
        st.node_v(n) = v1;
      },
      dke);
  work_ = work + dke;
  stats_.enforce_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace crush
