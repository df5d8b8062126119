// crush: the contact search -- a uniform grid over surface segments (sort + scan, no atomics) and
// each boundary node's candidate segments of other bodies, in fixed slots. See contact.hpp.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "contact/contact.hpp"

namespace crush {

namespace {
using I64 = std::int64_t;

// Sort unique keys ascending by their bucket (key / stride, in [0, nbuckets)) and within it, and
// give each bucket's first index: start(c) for c in [0, nbuckets], start(nbuckets) = n. A counting
// sort: the buckets' sizes (integer atomics), a scan, each key to a free place of its bucket
// (integer atomics: the order within a bucket is the threads'), then each bucket sorted by key, so
// the result is the keys' order whatever the threads did. Kokkos's BinSort took 70% of the search at
// 10^4 grains, and grew faster than the pack (1.8x the time per grain from 10^3 to 10^4).
// The first n entries of a scratch View, grown (by a quarter) when it is too small.
template <class T>
View1<T> scratch_of(View1<T>& v, size_t n, const char* name) {
  if (v.extent(0) < n) v = View1<T>(Kokkos::view_alloc(std::string(name), Kokkos::WithoutInitializing), n + n / 4 + 64);
  return Kokkos::subview(v, std::make_pair(size_t(0), n));
}

// keys: the keys to sort (on return: the sorted keys, in `spare`'s memory or its own); spare and
// size_buf: scratch Views of the caller
void bucket_sort(View1<I64>& keys, View1<I64>& spare, View1<int>& size_buf, I64 stride, int nbuckets,
                 const View1<int>& start) {
  const int n = static_cast<int>(keys.extent(0));
  const View1<int> size = scratch_of(size_buf, static_cast<size_t>(nbuckets) + 1, "contact_bucket_size");
  Kokkos::deep_copy(size, 0);
  Kokkos::parallel_for(
      "crush::contact_bucket_count", RangePolicy(0, n),
      KOKKOS_LAMBDA(const int i) { Kokkos::atomic_add(&size(static_cast<int>(keys(i) / stride)), 1); });
  Kokkos::parallel_scan(
      "crush::contact_bucket_scan", RangePolicy(0, nbuckets + 1), KOKKOS_LAMBDA(const int c, int& acc, const bool final) {
        const int here = c < nbuckets ? size(c) : 0;
        if (final) start(c) = acc, size(c) = acc;  // size(c) becomes the bucket's next free place
        acc += here;
      });
  View1<I64> out = scratch_of(spare, static_cast<size_t>(n), "contact_sorted_keys");
  Kokkos::parallel_for(
      "crush::contact_bucket_fill", RangePolicy(0, n), KOKKOS_LAMBDA(const int i) {
        const int c = static_cast<int>(keys(i) / stride);
        out(Kokkos::atomic_fetch_add(&size(c), 1)) = keys(i);
      });
  Kokkos::parallel_for(
      "crush::contact_bucket_order", RangePolicy(0, nbuckets), KOKKOS_LAMBDA(const int c) {
        const int lo = start(c), m = start(c + 1) - lo;
        if (m < 2) return;
        if (m <= 32) {  // insertion
          for (int a = lo + 1; a < lo + m; ++a) {
            const I64 k = out(a);
            int b = a;
            for (; b > lo && out(b - 1) > k; --b) out(b) = out(b - 1);
            out(b) = k;
          }
          return;
        }
        // heap sort (a crowded bucket: no quadratic cost)
        const auto sift = [&](int root, int end) {
          while (true) {
            int child = 2 * root + 1;
            if (child >= end) return;
            if (child + 1 < end && out(lo + child) < out(lo + child + 1)) ++child;
            if (!(out(lo + root) < out(lo + child))) return;
            const I64 t = out(lo + root);
            out(lo + root) = out(lo + child), out(lo + child) = t;
            root = child;
          }
        };
        for (int r = m / 2 - 1; r >= 0; --r) sift(r, m);
        for (int e = m - 1; e > 0; --e) {
          const I64 t = out(lo);
          out(lo) = out(lo + e), out(lo + e) = t;
          sift(0, e);
        }
      });
  keys = out;
}
}  // namespace

void Contact::search(const Mesh& mesh, Real dt, Real min_skin) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto nx = mesh.node_x, ny = mesh.node_y, nu = mesh.node_u, nv = mesh.node_v;
  const auto n0 = s_.seg_node0, n1 = s_.seg_node1, sbody = s_.seg_body;
  const auto bnodes = s_.boundary_nodes;
  const int nseg = nseg_, nb = nb_, K = K_;

  // extent of the surfaces, the longest segment and the nodes' velocity box
  Real xmin, xmax, ymin, ymax, lmax, umin, umax, vmin, vmax;
  Kokkos::parallel_reduce(
      "crush::contact_extent", RangePolicy(0, nb),
      KOKKOS_LAMBDA(const int i, Real& a, Real& b, Real& c, Real& d, Real& e, Real& f, Real& g, Real& h) {
        const int n = bnodes(i);
        a = nx(n) < a ? nx(n) : a;
        b = nx(n) > b ? nx(n) : b;
        c = ny(n) < c ? ny(n) : c;
        d = ny(n) > d ? ny(n) : d;
        e = nu(n) < e ? nu(n) : e;
        f = nu(n) > f ? nu(n) : f;
        g = nv(n) < g ? nv(n) : g;
        h = nv(n) > h ? nv(n) : h;
      },
      Kokkos::Min<Real>(xmin), Kokkos::Max<Real>(xmax), Kokkos::Min<Real>(ymin), Kokkos::Max<Real>(ymax),
      Kokkos::Min<Real>(umin), Kokkos::Max<Real>(umax), Kokkos::Min<Real>(vmin), Kokkos::Max<Real>(vmax));
  if (!(xmax >= xmin) || !(ymax >= ymin)) xmin = xmax = ymin = ymax = 0.0;  // no boundary node here (over ranks)
  if (ranks_) {  // over processes: the whole problem's velocity box (the margin is every process's)
    std::vector<double> box{-umin, umax, -vmin, vmax};
    ranks_->max(box);
    umin = -box[0], umax = box[1], vmin = -box[2], vmax = box[3];
  }
  Kokkos::parallel_reduce(
      "crush::contact_longest_segment", RangePolicy(0, nseg),
      KOKKOS_LAMBDA(const int g, Real& m) {
        const Real dx = nx(n1(g)) - nx(n0(g)), dy = ny(n1(g)) - ny(n0(g));
        const Real l = kmath::sqrt(dx * dx + dy * dy);
        m = l > m ? l : m;
      },
      Kokkos::Max<Real>(lmax));
  if (!(lmax > 0.0)) lmax = 0.0;
  // The margin covers the relative motion of two nodes until the next search (search_motion), so a
  // pair that closes in between is already a candidate.
  const Real motion = search_motion(umin, umax, vmin, vmax, dt, p_.search_every);
  const Real reach = capture_ + (motion > min_skin ? motion : min_skin);
  skin_ = reach - capture_;
  {  // where each node is now: enforce() searches again once one has moved half the skin from here
    const auto xs = cand_.xs, ys = cand_.ys;
    Kokkos::parallel_for(
        "crush::contact_search_positions", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
          xs(i) = nx(bnodes(i)), ys(i) = ny(bnodes(i));
        });
  }
  // a cell holds a segment's midpoint; a node within `reach` of a segment is within L/2 + reach of
  // its midpoint, so the cells within R = ceil((L/2 + reach) / h) of the node's see it. Cells of a
  // third of that radius: the (2R+1)^2 stencil then covers 49/9 r^2, 1.7x the disc of radius r it
  // must (cells of half the longest segment, R = 2, covered 3.8x on the mesoscale case, where the
  // plates' segments are twice the grains'; the candidates are the same: the test is the distance),
  // and never more cells than O(segments)
  Real h = (0.5 * lmax + reach) / 3.0;
  I64 gx = static_cast<I64>((xmax - xmin) / h) + 1, gy = static_cast<I64>((ymax - ymin) / h) + 1;
  const I64 cap = 16 * static_cast<I64>(nseg) + 1024;  // memory O(segments) whatever the extent
  while (gx * gy > cap) {
    h *= 1.5;
    gx = static_cast<I64>((xmax - xmin) / h) + 1, gy = static_cast<I64>((ymax - ymin) / h) + 1;
  }
  const I64 R = static_cast<I64>(std::ceil((0.5 * lmax + reach) / h));
  const int ncells = static_cast<int>(gx * gy);
  const Real inv_h = 1.0 / h;
  const I64 GX = gx, GY = gy;

  // segments sorted by (cell, id)
  View1<I64> keys = scratch_of(scratch_.a, static_cast<size_t>(nseg), "contact_seg_keys");
  Kokkos::parallel_for(
      "crush::contact_seg_keys", RangePolicy(0, nseg), KOKKOS_LAMBDA(const int g) {
        const Real mx = 0.5 * (nx(n0(g)) + nx(n1(g))), my = 0.5 * (ny(n0(g)) + ny(n1(g)));
        I64 cx = static_cast<I64>((mx - xmin) * inv_h), cy = static_cast<I64>((my - ymin) * inv_h);
        cx = cx < 0 ? 0 : (cx >= GX ? GX - 1 : cx);
        cy = cy < 0 ? 0 : (cy >= GY ? GY - 1 : cy);
        keys(g) = (cy * GX + cx) * nseg + g;
      });
  const View1<int> cell_start = scratch_of(scratch_.cells, static_cast<size_t>(ncells) + 1, "contact_cell_start");
  bucket_sort(keys, scratch_.b, scratch_.size, nseg, ncells, cell_start);
  // the segments in that order, with what the candidate test reads (id, body, start, tangent):
  // each cell's segments are then contiguous in memory instead of scattered over the node arrays
  const auto sg = cand_.seg_id, sb = cand_.seg_body;
  const auto sax = cand_.seg_ax, say = cand_.seg_ay, stx = cand_.seg_tx, sty = cand_.seg_ty;
  Kokkos::parallel_for(
      "crush::contact_sorted_segments", RangePolicy(0, nseg), KOKKOS_LAMBDA(const int q) {
        const int g = static_cast<int>(keys(q) % nseg);
        sg(q) = g, sb(q) = sbody(g);
        const int a0 = n0(g), a1 = n1(g);
        sax(q) = nx(a0), say(q) = ny(a0), stx(q) = nx(a1) - nx(a0), sty(q) = ny(a1) - ny(a0);
      });

  // candidates per boundary node: segments of other (allowed) bodies within reach, in cell order
  const auto cand = cand_.slot_seg, count = cand_.slot_count;
  const auto nbody = mesh.node_body;
  const auto bgroup = topo_.body_group;
  const auto rigid = topo_.rigid;
  const auto gmask = topo_.group_mask;
  const int ng = p_.num_groups;
  const Real reach2 = reach * reach;
  const auto own = own_;
  int overflow = 0;
  Kokkos::parallel_reduce(
      "crush::contact_candidates", zone_policy(nb),
      KOKKOS_LAMBDA(const int i, int& over) {
        const int s = bnodes(i);
        const Real px = nx(s), py = ny(s);
        const int body = nbody(s);
        if (rigid(body)) {  // a rigid body's nodes are not slaves
          count(i) = 0;
          return;
        }
        I64 cx = static_cast<I64>((px - xmin) * inv_h), cy = static_cast<I64>((py - ymin) * inv_h);
        cx = cx < 0 ? 0 : (cx >= GX ? GX - 1 : cx);
        cy = cy < 0 ? 0 : (cy >= GY ? GY - 1 : cy);
        int c = 0;
        const I64 jx0 = cx - R < 0 ? 0 : cx - R, jx1 = cx + R >= GX ? GX - 1 : cx + R;
        for (I64 jy = cy - R; jy <= cy + R; ++jy) {
          if (jy < 0 || jy >= GY) continue;
          {  // the row's cells jx0..jx1 hold one contiguous run of the sorted segments
            const int q0 = cell_start(static_cast<int>(jy * GX + jx0));
            const int q1 = cell_start(static_cast<int>(jy * GX + jx1) + 1);
            for (int q = q0; q < q1; ++q) {
              const int b = sb(q);
              if (b == body) continue;  // no self-contact
              if (ng > 0 && !gmask(bgroup(body) * ng + bgroup(b))) continue;
              const int g = sg(q);
              const Real tx = stx(q), ty = sty(q);
              // the distance to the segment, compared without a division: before its start, the
              // start's; past its end, the end's; else the perpendicular one (cross^2 / L^2)
              const Real rx = px - sax(q), ry = py - say(q);
              const Real t = rx * tx + ry * ty, l2 = tx * tx + ty * ty;
              bool near;
              if (t <= 0.0) near = rx * rx + ry * ry <= reach2;
              else if (t >= l2) near = (rx - tx) * (rx - tx) + (ry - ty) * (ry - ty) <= reach2;
              else near = (rx * ty - ry * tx) * (rx * ty - ry * tx) <= reach2 * l2;
              if (!near) continue;
              if (c < K) cand(i * K + c) = g;
              ++c;
            }
          }
        }
        const int m = c < K ? c : K;
        count(i) = m;
        if (c > K && own(i)) over = over > c ? over : c;  // (a held node's owner reports it)
        // in segment order: the node sums then add the same pairs in the same order whatever the
        // search found besides (a restart's fresh search, a wider margin)
        for (int a = 1; a < m; ++a)
          for (int b = a; b > 0 && cand(i * K + b) < cand(i * K + b - 1); --b) {
            const int t = cand(i * K + b);
            cand(i * K + b) = cand(i * K + b - 1);
            cand(i * K + b - 1) = t;
          }
      },
      Kokkos::Max<int>(overflow));
  if (ranks_) {
    std::vector<double> o{static_cast<double>(overflow)};
    ranks_->max(o);
    overflow = static_cast<int>(o[0]);
  }
  if (overflow > K) {
    // what makes the margin wide: the fastest boundary node (a node flung by a collapsing zone
    // widens every node's margin; a crowded but slow contact is what max_candidates is for)
    const auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), bnodes);
    const auto hu = Kokkos::create_mirror_view_and_copy(HostSpace(), nu);
    const auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), nv);
    const auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), nx);
    const auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), ny);
    const auto hbody = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_body);
    const auto hown = Kokkos::create_mirror_view_and_copy(HostSpace(), own_);
    int fast = 0;
    Real vmax2 = -1.0;
    for (int i = 0; i < nb; ++i) {
      const int n = hb(i);
      const Real v2 = hu(n) * hu(n) + hv(n) * hv(n);
      if (hown(i) && v2 > vmax2) vmax2 = v2, fast = n;
    }
    // over processes the fastest of all (ties: the lower node), its place and body from its owner
    std::vector<double> f{vmax2, static_cast<double>(-fast), hx(fast), hy(fast), static_cast<double>(hbody(fast))};
    if (ranks_) {
      std::vector<double> m{vmax2};
      ranks_->max(m);
      std::vector<double> id{vmax2 == m[0] ? -static_cast<double>(fast) : -1.0e300};
      ranks_->max(id);
      const bool mine = vmax2 == m[0] && -static_cast<double>(fast) == id[0];
      std::vector<double> g{mine ? f[0] : -1.0e300, id[0], mine ? f[2] : -1.0e300, mine ? f[3] : -1.0e300,
                            mine ? f[4] : -1.0e300};
      ranks_->max(g);
      f = g;
    }
    char where[256];
    std::snprintf(where, sizeof where,
                  "; the search margin is %.3g cm (the capture distance %.3g cm); the fastest boundary node is node %d "
                  "of body %d at (%.6g, %.6g) cm, moving at %.3g cm/us",
                  reach - capture_, capture_, static_cast<int>(-f[1]), static_cast<int>(f[4]), f[2], f[3],
                  std::sqrt(f[0]));
    failure_ = "contact: a boundary node has " + std::to_string(overflow) +
               " candidate segments within the capture distance plus the search margin, more than "
               "contact.max_candidates = " + std::to_string(K) + " (raise it, or search more often)" + where;
  }

  // the master incidences: for every candidate slot, its segment's two nodes (role 0: the start
  // node, weight 1 - xi; role 1: the end node, weight xi), sorted by boundary node then slot
  const auto first = cand_.first;
  Kokkos::parallel_scan(
      "crush::contact_scan", RangePolicy(0, nb + 1), KOKKOS_LAMBDA(const int i, int& acc, const bool final) {
        if (final) first(i) = acc;
        if (i < nb) acc += count(i);
      });
  int ncand = 0;
  {
    auto h_last = Kokkos::create_mirror_view_and_copy(HostSpace(), Kokkos::subview(first, std::make_pair(nb, nb + 1)));
    ncand = h_last(0);
  }
  reserve_candidates(ncand);
  cand_.count = ncand;
  const auto compact = cand_.seg;
  Kokkos::parallel_for(
      "crush::contact_compact", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
        for (int j = 0; j < count(i); ++j) compact(first(i) + j) = cand(i * K + j);
      });
  const I64 stride = 2 * static_cast<I64>(ncand) + 2;
  const auto bidx = topo_.bidx;
  // (the segment keys are done with: their buffers serve the master keys)
  View1<I64> mkeys = scratch_of(scratch_.a, 2 * static_cast<size_t>(ncand), "contact_master_keys");
  Kokkos::parallel_for(
      "crush::contact_master_keys", RangePolicy(0, nb), KOKKOS_LAMBDA(const int i) {
        for (int j = 0; j < count(i); ++j) {
          const int slot = first(i) + j, g = cand(i * K + j), e = 2 * slot;
          mkeys(e) = bidx(n0(g)) * stride + 2 * slot;
          mkeys(e + 1) = bidx(n1(g)) * stride + 2 * slot + 1;
        }
      });
  if (cand_.master_list.extent(0) < 2 * static_cast<size_t>(ncand))
    cand_.master_list = View1<int>(Kokkos::view_alloc("contact_mi_list", Kokkos::WithoutInitializing),
                                   2 * static_cast<size_t>(ncand) + static_cast<size_t>(ncand) / 2 + 64);
  bucket_sort(mkeys, scratch_.b, scratch_.size, stride, nb, cand_.master_off);
  const auto mlist = cand_.master_list;
  Kokkos::parallel_for(
      "crush::contact_master_list", RangePolicy(0, 2 * ncand),
      KOKKOS_LAMBDA(const int e) { mlist(e) = static_cast<int>(mkeys(e) % stride); });
  stats_.candidates = ncand;
  if (ranks_) {  // the candidates of the slaves this process owns, over every process
    int mine = 0;
    Kokkos::parallel_reduce(
        "crush::contact_owned_candidates", RangePolicy(0, nb),
        KOKKOS_LAMBDA(const int i, int& c) { c += own(i) ? count(i) : 0; }, mine);
    stats_.candidates = static_cast<int>(ranks_->sum(mine));
  }
  ++stats_.searches;
  stats_.search_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace crush
