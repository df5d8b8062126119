// crush: the contact contributor -- its setup (topology, which bodies touch, the capture
// distance), the storage the phases share, and the step: search when due, then enforce. The phases
// are contact_search.cpp, contact_enforce.cpp and contact_rebound.cpp. See contact.hpp.
#include "contact/contact.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "contact/contact_detail.hpp"
#include "hydro/node_advance.hpp"

namespace crush {

using namespace contact_detail;

namespace {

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

Contact::Contact(const Mesh& mesh, const Surface& surface, const ContactParams& p) : p_(p) {
  if (p_.search_every < 1 || p_.iterations < 1 || p_.max_candidates < 1)
    throw std::invalid_argument("contact: search_every, iterations and max_candidates must be positive");
  K_ = p_.max_candidates;
  cause_ = register_dt_cause("contact");
  bind(mesh, surface);
}

void Contact::set_ranks(ContactRanks* ranks, const std::vector<char>& owned) {
  ranks_ = ranks;
  auto h = Kokkos::create_mirror_view(own_);
  for (int i = 0; i < nb_; ++i) h(i) = owned[i];
  Kokkos::deep_copy(own_, h);
}

void Contact::bind(const Mesh& mesh, const Surface& surface) {
  s_ = surface;
  nb_ = s_.num_boundary_nodes;
  nseg_ = s_.num_segments;
  searched_ = false;
  own_ = View1<char>("contact_owned", nb_);
  Kokkos::deep_copy(own_, 1);
  topo_.bidx = boundary_index(mesh.num_nodes, s_);
  {  // each segment's neighbours along its body's boundary loop: the vertex's angle decides which
     // side of it is inside (project_on_segment). Of two candidates (a node where the body pinches),
     // the lower segment id.
    auto h0 = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.seg_node0);
    auto h1 = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.seg_node1);
    auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.seg_body);
    auto off = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.node_seg_offset);
    auto lst = Kokkos::create_mirror_view_and_copy(HostSpace(), s_.node_seg_list);
    auto bi = Kokkos::create_mirror_view_and_copy(HostSpace(), topo_.bidx);
    topo_.seg_q = View1<int>("contact_seg_prev_node", nseg_);
    topo_.seg_c = View1<int>("contact_seg_next_node", nseg_);
    auto hq = Kokkos::create_mirror_view(topo_.seg_q);
    auto hc = Kokkos::create_mirror_view(topo_.seg_c);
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
    Kokkos::deep_copy(topo_.seg_q, hq);
    Kokkos::deep_copy(topo_.seg_c, hc);
  }
  min_seg_ = shortest_surface_segment(mesh, s_);
  const Real lmin = min_seg_;
  if (!(capture_ > 0.0)) capture_ = p_.capture > 0.0 ? p_.capture : 0.5 * lmin;  // (a new binding keeps it)
  if (p_.num_groups > 0) {
    topo_.body_group = View1<int>("contact_body_group", p_.body_group.size());
    topo_.group_mask = View1<char>("contact_group_mask", p_.group_mask.size());
    auto hg = Kokkos::create_mirror_view(topo_.body_group);
    auto hm = Kokkos::create_mirror_view(topo_.group_mask);
    for (size_t i = 0; i < p_.body_group.size(); ++i) hg(i) = p_.body_group[i];
    for (size_t i = 0; i < p_.group_mask.size(); ++i) hm(i) = p_.group_mask[i];
    Kokkos::deep_copy(topo_.body_group, hg);
    Kokkos::deep_copy(topo_.group_mask, hm);
  }
  {  // a body whose every node is fixed is a rigid obstacle: its surface pushes along its own normals
     // only (master, never slave), so a fixed frictionless wall exerts no force along itself
    auto bc = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_bc);
    auto nbd = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_body);
    topo_.rigid = View1<char>("contact_rigid_body", mesh.num_bodies > 0 ? mesh.num_bodies : 1);
    auto hr = Kokkos::create_mirror_view(topo_.rigid);
    for (size_t b = 0; b < hr.extent(0); ++b) hr(b) = 1;
    for (size_t n = 0; n < bc.extent(0); ++n)
      if (bc(n) != kBcFixed) hr(nbd(n)) = 0;
    Kokkos::deep_copy(topo_.rigid, hr);
  }
  cand_.slot_seg = zeros<int>("contact_search_slots", static_cast<size_t>(nb_) * K_);
  cand_.slot_count = zeros<int>("contact_search_count", nb_);
  cand_.first = zeros<int>("contact_cand_first", nb_ + 1);
  node_.dux = zeros<Real>("contact_dux", nb_);
  node_.duy = zeros<Real>("contact_duy", nb_);
  node_.px = zeros<Real>("contact_px", nb_);
  node_.spring_dt = zeros<Real>("contact_spring_load", nb_);
  node_.load = zeros<Real>("contact_node_load", p_.solver == kSweepAccelerated ? nb_ : 0);
  node_.spring_dt_out = zeros<Real>("contact_spring_dt", nb_);
  node_.py = zeros<Real>("contact_py", nb_);
  node_.predx = zeros<Real>("contact_pred_x", nb_);
  node_.predy = zeros<Real>("contact_pred_y", nb_);
  for (View1<Real>* v : {&node_.x0, &node_.y0, &node_.u0, &node_.v0, &node_.minv, &node_.ax, &node_.ay, &node_.u1,
                         &node_.v1, &node_.ub, &node_.vb})
    *v = zeros<Real>("contact_node_gathered", nb_);
  node_.kind = zeros<int>("contact_node_kind", nb_);
  cand_.master_off = zeros<int>("contact_mi_off", nb_ + 1);
  cand_.master_list = zeros<int>("contact_mi_list", 0);
  cand_.seg_id = zeros<int>("contact_sorted_seg", nseg_);
  cand_.seg_body = zeros<int>("contact_sorted_seg_body", nseg_);
  cand_.seg_ax = zeros<Real>("contact_sorted_seg_ax", nseg_);
  cand_.seg_ay = zeros<Real>("contact_sorted_seg_ay", nseg_);
  cand_.seg_tx = zeros<Real>("contact_sorted_seg_tx", nseg_);
  cand_.seg_ty = zeros<Real>("contact_sorted_seg_ty", nseg_);
  cand_.xs = zeros<Real>("contact_search_x", nb_);
  cand_.ys = zeros<Real>("contact_search_y", nb_);
  pairs_.first = zeros<int>("contact_pair_first", nb_ + 1);
  inc_.off = zeros<int>("contact_inc_off", nb_ + 1);
  pairs_.active_nodes = zeros<int>("contact_active_nodes", nb_ + 1);
  pairs_.count_scratch = zeros<int>("contact_pair_count", nb_);
  inc_.count_scratch = zeros<int>("contact_inc_count", nb_);
  rebound_.nodes = zeros<int>("contact_rebound_nodes", nb_);
  node_.wterm = zeros<Real>("contact_node_work", nb_);
  node_.dke = zeros<Real>("contact_node_rebound_work", nb_);
  node_.paired = zeros<int>("contact_node_paired", nb_);
  cand_.capacity = 0;
  cand_.seg = View1<int>();
  reserve_candidates(0);
}

void Contact::reserve_candidates(int n) {
  if (n <= cand_.capacity && cand_.seg.extent(0) > 0) return;
  cand_.capacity = n + n / 2 + 64;  // grow by half at a time: a packing's candidate count drifts slowly
  const size_t c = static_cast<size_t>(cand_.capacity);
  cand_.seg = zeros<int>("contact_cand_seg", c);
  slots_.xi = zeros<Real>("contact_xi", c);
  slots_.nx = zeros<Real>("contact_nx", c);
  slots_.ny = zeros<Real>("contact_ny", c);
  slots_.gstar = zeros<Real>("contact_gstar", c);
  slots_.gt = zeros<Real>("contact_gt", c);
  slots_.w = zeros<Real>("contact_w", c);
  slots_.imp = zeros<Real>("contact_impulse", c);
  pairs_.of_slot = zeros<int>("contact_pair_of_slot", c);
  pairs_.ia = zeros<int>("contact_pair_seg_start", c);
  pairs_.ib = zeros<int>("contact_pair_seg_end", c);
  pairs_.xi = zeros<Real>("contact_pair_xi", c);
  pairs_.nx = zeros<Real>("contact_pair_nx", c);
  pairs_.ny = zeros<Real>("contact_pair_ny", c);
  pairs_.gs = zeros<Real>("contact_pair_gstar", c);
  pairs_.gt = zeros<Real>("contact_pair_gt", c);
  pairs_.w = zeros<Real>("contact_pair_w", c);
  pairs_.imp = zeros<Real>("contact_pair_impulse", c);
  pairs_.kimp = zeros<Real>("contact_pair_rebound_impulse", c);
  pairs_.wg = zeros<Real>("contact_pair_row_sum", p_.solver == kSweepAccelerated ? c : 0);
  pairs_.pold = zeros<Real>("contact_pair_last_iterate", p_.solver == kSweepAccelerated ? c : 0);
  slots_.sel = zeros<int>("contact_selected", c);
  pairs_.slot = zeros<int>("contact_pair_slot", c);
  pairs_.slave = zeros<int>("contact_pair_slave", c);
  inc_.pair = zeros<int>("contact_incidences", 3 * c);
  inc_.w = zeros<Real>("contact_incidence_weight", 3 * c);
  inc_.nx = zeros<Real>("contact_incidence_nx", 3 * c);
  inc_.ny = zeros<Real>("contact_incidence_ny", 3 * c);
  rebound_.pairs = zeros<int>("contact_rebound_pairs", c + 1);
  rebound_.bounce = zeros<int>("contact_pair_bounces", c);
}

void Contact::apply(const Mesh& mesh, const ZoneState& zs, Real dt) {
  if (!searched_ || cycle_ % p_.search_every == 0) search(mesh, dt);
  searched_ = true;
  ++cycle_;
  if (!failure_.empty()) return;
  if (p_.method == kContactPenalty) enforce_penalty(mesh, zs, dt);
  else enforce(mesh, dt);
}

}  // namespace crush
