// crush: domain decomposition by recursive coordinate bisection (see partition.hpp).
#include "setup/partition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <stdexcept>

namespace crush {

namespace {

struct Item {
  double x, y;   // its centre
  double w;      // its zones
  double c;      // its surface segments (the contact's work; 0 without contact)
  int id;        // ties: the lower id (so the order never depends on the sort's)
};

// Where to cut items idx, sorted along one axis, into a left part of nl / n of the weight: the cut
// after `s` items, and how far off it leaves the worse of the two balances (the zones', and the
// segments' when any item has one), as a fraction of each total.
struct Cut {
  size_t s = 1;
  double off = 1e300;
};
Cut best_cut(const std::vector<Item>& items, const std::vector<int>& idx, double frac) {
  double tw = 0.0, tc = 0.0;
  for (int i : idx) tw += items[i].w, tc += items[i].c;
  Cut cut;
  double aw = 0.0, ac = 0.0;
  for (size_t k = 0; k + 1 < idx.size(); ++k) {
    aw += items[idx[k]].w, ac += items[idx[k]].c;
    const double ew = std::fabs(aw - frac * tw) / tw;
    const double ec = tc > 0.0 ? std::fabs(ac - frac * tc) / tc : 0.0;
    const double e = std::max(ew, ec);
    if (e < cut.off) cut.off = e, cut.s = k + 1;
  }
  return cut;
}

// Assign items[idx] to parts [p0, p1): split the part range in two halves, the items along one axis
// at the weight that matches the halves' share, and recurse. The axis is the longer side of their
// box, unless the other balances the zones and the segments together better by more than 1% of
// the totals: a layered problem (plates, then grains, then a plate) cut across its layers gives one
// rank the plates' zones and the other the grains' contact, and each phase of the cycle waits on
// the rank that has more of it; cut along them, every rank has its share of both.
void bisect(std::vector<Item>& items, std::vector<int> idx, int p0, int p1, std::vector<int>& part) {
  if (idx.empty()) return;
  if (p1 - p0 == 1) {
    for (int i : idx) part[i] = p0;
    return;
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (int i : idx) {
    x0 = std::min(x0, items[i].x), x1 = std::max(x1, items[i].x);
    y0 = std::min(y0, items[i].y), y1 = std::max(y1, items[i].y);
  }
  const int nl = (p1 - p0) / 2;
  const double frac = static_cast<double>(nl) / (p1 - p0);
  const auto sorted = [&](bool along_x) {
    std::vector<int> v = idx;
    std::sort(v.begin(), v.end(), [&](int a, int b) {
      const double ka = along_x ? items[a].x : items[a].y, kb = along_x ? items[b].x : items[b].y;
      return ka < kb || (ka == kb && items[a].id < items[b].id);
    });
    return v;
  };
  const bool longer_x = (x1 - x0) >= (y1 - y0);
  std::vector<int> a = sorted(longer_x);
  Cut ca = best_cut(items, a, frac);
  bool contact = false;
  for (int i : idx) contact = contact || items[i].c > 0.0;
  if (contact) {  // (without a second balance the longer side, as always)
    std::vector<int> b = sorted(!longer_x);
    const Cut cb = best_cut(items, b, frac);
    if (cb.off + 0.01 < ca.off) a.swap(b), ca = cb;
  }
  const size_t s = idx.size() == 1 ? 1 : ca.s;
  std::vector<int> left(a.begin(), a.begin() + static_cast<long>(s)), right(a.begin() + static_cast<long>(s), a.end());
  bisect(items, left, p0, p0 + nl, part);
  bisect(items, right, p0 + nl, p1, part);
}

}  // namespace

Partition partition_mesh(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<int>& zn, const std::vector<int>& zone_body, int num_bodies, int ranks,
                         int layers, const std::vector<double>& zone_segments) {
  if (ranks < 1) throw std::invalid_argument("partition: the rank count must be at least 1");
  const int nz = static_cast<int>(zone_body.size()), nn = static_cast<int>(x.size());
  const auto cz = [&](int z) { return zone_segments.empty() ? 0.0 : zone_segments[z]; };
  Partition P;
  P.ranks = ranks;
  P.zone_rank.assign(nz, 0);
  std::vector<double> zx(nz), zy(nz);
  for (int z = 0; z < nz; ++z) {
    zx[z] = zy[z] = 0.0;
    for (int k = 0; k < 4; ++k) zx[z] += 0.25 * x[zn[4 * z + k]], zy[z] += 0.25 * y[zn[4 * z + k]];
  }
  std::vector<std::vector<int>> body_zones(num_bodies);
  for (int z = 0; z < nz; ++z) body_zones[zone_body[z]].push_back(z);
  const double share = static_cast<double>(nz) / ranks;
  // the items: a body of at most an eighth of a rank's share whole, at its centre with its zones'
  // weight; a larger one zone by zone, so the cuts fall anywhere inside it. Whole bodies quantise
  // the balance by their size: the mesoscale case's plates (a quarter to a half of a share on 2
  // ranks) kept whole left 21% imbalance; an eighth bounds a cut's error by an eighth of a share
  // and in practice by a few per cent, and grains are far below it (9 zones in a 10,000-zone share
  // of the mesoscale case on 4 ranks). (A plate cut into share-sized pieces first would be placed
  // whole, two pieces on one rank.)
  std::vector<Item> items;
  std::vector<std::vector<int>> item_zones;
  for (int b = 0; b < num_bodies; ++b) {
    const auto& zs = body_zones[b];
    if (zs.empty()) continue;
    if (static_cast<double>(zs.size()) > share / 8.0) {
      for (int z : zs) {
        items.push_back(Item{zx[z], zy[z], 1.0, cz(z), static_cast<int>(items.size())});
        item_zones.push_back({z});
      }
      continue;
    }
    double cx = 0.0, cy = 0.0, c = 0.0;
    for (int z : zs) cx += zx[z], cy += zy[z], c += cz(z);
    items.push_back(Item{cx / zs.size(), cy / zs.size(), static_cast<double>(zs.size()), c, static_cast<int>(items.size())});
    item_zones.push_back(zs);
  }
  std::vector<int> item_rank(items.size(), 0);
  std::vector<int> all(items.size());
  std::iota(all.begin(), all.end(), 0);
  bisect(items, all, 0, ranks, item_rank);
  for (size_t i = 0; i < items.size(); ++i)
    for (int z : item_zones[i]) P.zone_rank[z] = item_rank[i];
  // owners, ghosts, counts
  P.node_rank.assign(nn, ranks);
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) P.node_rank[zn[4 * z + k]] = std::min(P.node_rank[zn[4 * z + k]], P.zone_rank[z]);
  P.share.assign(ranks, RankShare{});
  for (int n = 0; n < nn; ++n)
    if (P.node_rank[n] < ranks) ++P.share[P.node_rank[n]].nodes;
  for (int z = 0; z < nz; ++z) ++P.share[P.zone_rank[z]].zones, P.share[P.zone_rank[z]].segments += cz(z);
  // the ghosts and neighbours are those of each rank's part (one rule: rank_meshes)
  for (const RankMesh& m : rank_meshes(P, zn, layers)) {
    RankShare& sh = P.share[m.rank];
    for (char o : m.zone_owned) sh.ghost_zones += o ? 0 : 1;
    for (char o : m.node_owned) sh.ghost_nodes += o ? 0 : 1;
    sh.neighbours = static_cast<int>(m.peers.size());
  }
  std::vector<std::vector<int>> ranks_of_body(num_bodies);
  for (int z = 0; z < nz; ++z) ranks_of_body[zone_body[z]].push_back(P.zone_rank[z]);
  for (int b = 0; b < num_bodies; ++b) {
    auto& v = ranks_of_body[b];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    if (v.size() > 1) ++P.split_bodies;
    for (int r : v) ++P.share[r].bodies;
  }
  long long most = 0;
  for (const auto& s : P.share) most = std::max(most, s.zones);
  P.imbalance = nz > 0 ? static_cast<double>(most) / share : 1.0;
  double cmost = 0.0, call = 0.0;
  for (const auto& s : P.share) cmost = std::max(cmost, s.segments), call += s.segments;
  P.contact_imbalance = call > 0.0 ? cmost * ranks / call : 1.0;
  P.contact = call > 0.0;
  return P;
}

std::vector<RankMesh> rank_meshes(const Partition& p, const std::vector<int>& zn, int layers) {
  const int R = p.ranks, nz = static_cast<int>(p.zone_rank.size());
  // each rank's zones: its own, and the others' that touch a node it owns (ascending, unique)
  std::vector<std::vector<int>> zones(R);
  for (int z = 0; z < nz; ++z) {
    zones[p.zone_rank[z]].push_back(z);
    for (int k = 0; k < 4; ++k) {
      const int o = p.node_rank[zn[4 * z + k]];
      if (o != p.zone_rank[z]) zones[o].push_back(z);
    }
  }
  if (layers > 1) {  // each further layer: every zone that touches a node of the zones held so far
    const int nn = static_cast<int>(p.node_rank.size());
    std::vector<int> off(nn + 1, 0), list(4 * static_cast<size_t>(nz));
    for (int c = 0; c < 4 * nz; ++c) ++off[zn[c] + 1];
    for (int n = 0; n < nn; ++n) off[n + 1] += off[n];
    std::vector<int> fill(off.begin(), off.end() - 1);
    for (int c = 0; c < 4 * nz; ++c) list[fill[zn[c]]++] = c / 4;
    for (int r = 0; r < R; ++r)
      for (int l = 1; l < layers; ++l) {
        std::vector<int> more;
        for (int z : zones[r])
          for (int k = 0; k < 4; ++k)
            for (int j = off[zn[4 * z + k]]; j < off[zn[4 * z + k] + 1]; ++j) more.push_back(list[j]);
        zones[r].insert(zones[r].end(), more.begin(), more.end());
        std::sort(zones[r].begin(), zones[r].end());
        zones[r].erase(std::unique(zones[r].begin(), zones[r].end()), zones[r].end());
      }
  }
  std::vector<RankMesh> out(R);
  // per rank, per peer: the global ids it receives from that peer / sends to it (ascending)
  std::vector<std::map<int, std::vector<int>>> recv(R), send(R);
  for (int r = 0; r < R; ++r) {
    RankMesh& m = out[r];
    m.rank = r;
    auto& zs = zones[r];
    std::sort(zs.begin(), zs.end());
    zs.erase(std::unique(zs.begin(), zs.end()), zs.end());
    m.zones = zs;
    for (int z : zs) {
      m.zone_owned.push_back(p.zone_rank[z] == r ? 1 : 0);
      for (int k = 0; k < 4; ++k) m.nodes.push_back(zn[4 * z + k]);
    }
    std::sort(m.nodes.begin(), m.nodes.end());
    m.nodes.erase(std::unique(m.nodes.begin(), m.nodes.end()), m.nodes.end());
    for (int n : m.nodes) {
      const int o = p.node_rank[n];
      m.node_owned.push_back(o == r ? 1 : 0);
      if (o != r) recv[r][o].push_back(n), send[o][r].push_back(n);  // ascending: nodes are
    }
    for (int z : zs)
      for (int k = 0; k < 4; ++k)
        m.zone_nodes.push_back(static_cast<int>(std::lower_bound(m.nodes.begin(), m.nodes.end(), zn[4 * z + k]) -
                                                m.nodes.begin()));
  }
  for (int r = 0; r < R; ++r) {
    RankMesh& m = out[r];
    std::vector<int> peers;
    for (const auto& kv : recv[r]) peers.push_back(kv.first);
    for (const auto& kv : send[r]) peers.push_back(kv.first);
    std::sort(peers.begin(), peers.end());
    peers.erase(std::unique(peers.begin(), peers.end()), peers.end());
    m.peers = peers;
    auto local = [&](const std::vector<int>& ids) {
      std::vector<int> l;
      for (int g : ids) l.push_back(static_cast<int>(std::lower_bound(m.nodes.begin(), m.nodes.end(), g) - m.nodes.begin()));
      return l;
    };
    for (int q : peers) {
      m.recv.push_back(recv[r].count(q) ? local(recv[r][q]) : std::vector<int>{});
      m.send.push_back(send[r].count(q) ? local(send[r][q]) : std::vector<int>{});
    }
  }
  return out;
}

std::string partition_table(const Partition& p) {
  std::string out = "partition over " + std::to_string(p.ranks) +
                    " ranks (recursive coordinate bisection, whole bodies; docs/architecture.md):\n"
                    "  rank      zones      nodes  ghost zones  ghost nodes  bodies  neighbours  halo kB/cycle\n";
  char b[512];
  long long tz = 0, tn = 0, gz = 0, gn = 0, most_halo = 0;
  int most_peers = 0;
  for (int r = 0; r < p.ranks; ++r) {
    const RankShare& s = p.share[r];
    std::snprintf(b, sizeof b, "  %4d %10lld %10lld %12lld %12lld %7d %11d %14.1f\n", r, s.zones, s.nodes,
                  s.ghost_zones, s.ghost_nodes, s.bodies, s.neighbours, 1e-3 * kHaloBytesPerNode * s.ghost_nodes);
    out += b;
    most_peers = std::max(most_peers, s.neighbours);
    most_halo = std::max(most_halo, s.ghost_nodes);
    tz += s.zones, tn += s.nodes, gz += s.ghost_zones, gn += s.ghost_nodes;
  }
  std::snprintf(b, sizeof b,
                "  all  %10lld %10lld %12lld %12lld\n  imbalance %.3f (most zones on a rank over the mean), "
                "%d bodies split across ranks, ghosts %.2f%% of the zones\n",
                tz, tn, gz, gn, p.imbalance, p.split_bodies, tz > 0 ? 100.0 * gz / tz : 0.0);
  out += b;
  if (p.contact) {
    std::snprintf(b, sizeof b,
                  "  contact imbalance %.3f (most surface segments on a rank over the mean: the cuts balance the "
                  "zones and the contact's segments together)\n",
                  p.contact_imbalance);
    out += b;
  }
  std::snprintf(b, sizeof b,
                "  the busiest rank's exchange: %d messages and %.1f kB a cycle (the ghost nodes' forces, %d B "
                "a node, twice that in rz; the contact's own exchange not counted)\n",
                most_peers, 1e-3 * kHaloBytesPerNode * most_halo, kHaloBytesPerNode);
  out += b;
  return out;
}

}  // namespace crush
