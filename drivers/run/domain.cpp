#include "run/domain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <chrono>
#include <map>
#include <type_traits>
#include <unordered_map>

#include "core/ordered_sum.hpp"
#include "mpi/comm.hpp"

namespace crush {

std::string distributed_unsupported(const Problem& G) {
  if (G.contact_on && G.contact.method == kContactPenalty)
    return "the penalty contact (contact.method: penalty reads the master zones' interior nodes)";
  return "";
}

int ghost_layers(const Problem& G) { return G.hp.viscosity == kViscosityEdge ? 2 : 1; }

std::vector<double> partition_segments(const Problem& G) {
  if (!G.contact_on) return {};
  std::vector<double> c(G.mesh.num_zones, 0.0);
  auto hz = Kokkos::create_mirror_view_and_copy(HostSpace(), G.surface.seg_zone);
  for (int k = 0; k < G.surface.num_segments; ++k) c[hz(k)] += 1.0;
  return c;
}

Partition partition_of(const Problem& G, int ranks) {
  const Mesh& m = G.mesh;
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_x);
  auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_y);
  auto hz = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_body);
  std::vector<double> x(hx.data(), hx.data() + m.num_nodes), y(hy.data(), hy.data() + m.num_nodes);
  std::vector<int> zn(4 * static_cast<size_t>(m.num_zones)), zb(hb.data(), hb.data() + m.num_zones);
  for (int z = 0; z < m.num_zones; ++z)
    for (int k = 0; k < 4; ++k) zn[4 * z + k] = hz(z, k);
  return partition_mesh(x, y, zn, zb, m.num_bodies, ranks, ghost_layers(G), partition_segments(G));
}

Domain make_domain(const Problem& G) {
  const Mesh& m = G.mesh;
  auto hz = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  std::vector<int> zn(4 * static_cast<size_t>(m.num_zones));
  for (int z = 0; z < m.num_zones; ++z)
    for (int k = 0; k < 4; ++k) zn[4 * z + k] = hz(z, k);
  // the edge viscosity's limiter reads the nodes beyond each edge: a second layer holds them
  const int layers = ghost_layers(G);
  const Partition p = partition_of(G, comm::size());
  Domain d;
  d.part = std::move(rank_meshes(p, zn, layers)[comm::rank()]);
  d.rz = G.hp.geometry == kRz;
  d.node_rank = p.node_rank;
  for (size_t i = 0; i < d.part.nodes.size(); ++i)
    if (d.part.node_owned[i]) d.owned_nodes.push_back(static_cast<int>(i));
  for (size_t i = 0; i < d.part.zones.size(); ++i)
    if (d.part.zone_owned[i]) d.owned_zones.push_back(static_cast<int>(i));
  std::map<int, int> local;  // global node -> local, for the gauge nodes this rank owns
  for (int i : d.owned_nodes) local[d.part.nodes[i]] = i;
  std::vector<char> seen(m.num_nodes, 0);
  for (const Gauge& g : G.gauges)
    for (int n : g.nodes) {
      if (seen[n]) continue;
      seen[n] = 1;
      if (auto it = local.find(n); it != local.end()) d.gauge_nodes.push_back(it->second), d.gauge_gids.push_back(n);
    }
  d.gauge_gids_all = comm::gather0(d.gauge_gids);
  return d;
}

namespace {

// dst's fields = src's at the given source indices (per entity), allocated anew; an empty field
// stays empty and two fields that share a View (node_mass_a is node_mass in planar) still do.
template <class S>
void subset_fields(S src, S& dst, const std::vector<int>& nodes, const std::vector<int>& zones) {
  std::map<std::string, View1<Real>> reals;
  std::map<std::string, View1<int>> ints;
  for_each_field(src, [&](const FieldInfo& fi, auto& v) {
    using V = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<V, View1<Real>>) reals[fi.member] = v;
    else ints[fi.member] = v;
  });
  std::map<const void*, View1<Real>> made_r;
  std::map<const void*, View1<int>> made_i;
  for_each_field(dst, [&](const FieldInfo& fi, auto& v) {
    using V = std::decay_t<decltype(v)>;
    V s;
    if constexpr (std::is_same_v<V, View1<Real>>) s = reals[fi.member];
    else s = ints[fi.member];
    if (s.extent(0) == 0) {
      v = V();
      return;
    }
    const void* key = s.data();
    if constexpr (std::is_same_v<V, View1<Real>>) {
      if (auto it = made_r.find(key); it != made_r.end()) {
        v = it->second;
        return;
      }
    } else {
      if (auto it = made_i.find(key); it != made_i.end()) {
        v = it->second;
        return;
      }
    }
    const std::vector<int>& idx = fi.entity == Entity::Node ? nodes : zones;
    const size_t n = fi.entity == Entity::Corner ? 4 * idx.size() : idx.size();
    V out(std::string(fi.member), n);
    auto hs = Kokkos::create_mirror_view_and_copy(HostSpace(), s);
    auto ho = Kokkos::create_mirror_view(out);
    for (size_t i = 0; i < idx.size(); ++i) {
      if (fi.entity == Entity::Corner)
        for (int k = 0; k < 4; ++k) ho(4 * i + k) = hs(4 * static_cast<size_t>(idx[i]) + k);
      else
        ho(i) = hs(idx[i]);
    }
    Kokkos::deep_copy(out, ho);
    v = out;
    if constexpr (std::is_same_v<V, View1<Real>>) made_r[key] = out;
    else made_i[key] = out;
  });
}

template <class T>
View1<T> subset_view(const View1<T>& s, const std::vector<int>& idx, const char* name) {
  View1<T> out(std::string(name), idx.size());
  auto hs = Kokkos::create_mirror_view_and_copy(HostSpace(), s);
  auto ho = Kokkos::create_mirror_view(out);
  for (size_t i = 0; i < idx.size(); ++i) ho(i) = hs(idx[i]);
  Kokkos::deep_copy(out, ho);
  return out;
}

}  // namespace

Problem local_problem(const Problem& G, const Domain& d) {
  Problem L = G;  // the parameters; the mesh and zone state are replaced by this rank's part
  const RankMesh& r = d.part;
  Mesh& m = L.mesh;
  const int nn = static_cast<int>(r.nodes.size()), nz = static_cast<int>(r.zones.size());
  m.num_nodes = nn;
  m.num_zones = nz;
  m.num_owned_nodes = static_cast<int>(d.owned_nodes.size());
  m.num_owned_zones = static_cast<int>(d.owned_zones.size());
  m.node_gid_offset = m.zone_gid_offset = 0;  // local ids; votes and reports map them (global_vote)
  m.zone_nodes = ZoneNodes("zone_nodes", nz);
  auto hzn = Kokkos::create_mirror_view(m.zone_nodes);
  std::vector<int> count(nn + 1, 0);
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) hzn(z, k) = r.zone_nodes[4 * z + k], ++count[r.zone_nodes[4 * z + k] + 1];
  Kokkos::deep_copy(m.zone_nodes, hzn);
  m.zone_region = subset_view(G.mesh.zone_region, r.zones, "zone_region");
  m.zone_body = subset_view(G.mesh.zone_body, r.zones, "zone_body");
  m.node_body = subset_view(G.mesh.node_body, r.nodes, "node_body");
  // the corner CSR: each node's corners in ascending corner id, which is ascending global id
  // (local zones ascend with their global ids): the one-process order of every node gather
  m.node_corner_offset = View1<int>("node_corner_offset", nn + 1);
  m.node_corner_list = View1<int>("node_corner_list", 4 * static_cast<size_t>(nz));
  auto ho = Kokkos::create_mirror_view(m.node_corner_offset);
  auto hl = Kokkos::create_mirror_view(m.node_corner_list);
  for (int n = 0; n < nn; ++n) count[n + 1] += count[n];
  for (int n = 0; n <= nn; ++n) ho(n) = count[n];
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) hl(fill[r.zone_nodes[4 * z + k]]++) = 4 * z + k;
  Kokkos::deep_copy(m.node_corner_offset, ho);
  Kokkos::deep_copy(m.node_corner_list, hl);
  // the edge limiter's nodes beyond each edge, as local ids (-1 where a zone of the outer ghost
  // layer has one this rank lacks: only those zones' limiter differs, and they act on ghosts only)
  for (ZoneNodes* e : {&m.zone_edge_beyond, &m.zone_edge_before}) {
    const ZoneNodes& ge = e == &m.zone_edge_beyond ? G.mesh.zone_edge_beyond : G.mesh.zone_edge_before;
    if (ge.extent(0) == 0) continue;
    auto hg = Kokkos::create_mirror_view_and_copy(HostSpace(), ge);
    ZoneNodes le("zone_edge", nz);
    auto hl2 = Kokkos::create_mirror_view(le);
    for (int z = 0; z < nz; ++z)
      for (int k = 0; k < 4; ++k) {
        const int g = hg(r.zones[z], k);
        const auto it = g < 0 ? r.nodes.end() : std::lower_bound(r.nodes.begin(), r.nodes.end(), g);
        hl2(z, k) = (it != r.nodes.end() && *it == g) ? static_cast<int>(it - r.nodes.begin()) : -1;
      }
    Kokkos::deep_copy(le, hl2);
    *e = le;
  }
  NodeState& ln = m;
  CornerState& lc = m;
  subset_fields<NodeState>(G.mesh, ln, r.nodes, r.zones);
  subset_fields<CornerState>(G.mesh, lc, r.nodes, r.zones);
  subset_fields<ZoneState>(G.zs, L.zs, r.nodes, r.zones);
  L.zs.materials = G.zs.materials;
  return L;
}

void HaloExchange::apply(const Mesh& mesh, const ZoneState&, Real) {
  const auto t0 = std::chrono::steady_clock::now();
  const RankMesh& r = d_.part;
  const int nv = d_.rz ? 4 : 2;
  auto fx = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_fx);
  auto fy = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_fy);
  decltype(fx) ma, w;
  if (d_.rz) {
    ma = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_mass_a);
    w = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_w);
  }
  std::vector<std::vector<double>> send(r.peers.size()), recv(r.peers.size());
  for (size_t p = 0; p < r.peers.size(); ++p) {
    send[p].reserve(nv * r.send[p].size());
    for (int n : r.send[p]) {
      send[p].push_back(fx(n)), send[p].push_back(fy(n));
      if (d_.rz) send[p].push_back(ma(n)), send[p].push_back(w(n));
    }
    recv[p].assign(nv * r.recv[p].size(), 0.0);
    values_ += static_cast<long long>(nv * r.recv[p].size());
  }
  messages_ += 2 * static_cast<long long>(r.peers.size());
  ++steps_;
  comm::exchange(r.peers, send, recv);
  for (size_t p = 0; p < r.peers.size(); ++p)
    for (size_t i = 0; i < r.recv[p].size(); ++i) {
      const int n = r.recv[p][i];
      fx(n) = recv[p][nv * i], fy(n) = recv[p][nv * i + 1];
      if (d_.rz) ma(n) = recv[p][nv * i + 2], w(n) = recv[p][nv * i + 3];
    }
  Kokkos::deep_copy(mesh.node_fx, fx);
  Kokkos::deep_copy(mesh.node_fy, fy);
  if (d_.rz) Kokkos::deep_copy(mesh.node_mass_a, ma), Kokkos::deep_copy(mesh.node_w, w);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

DtVote global_vote(const DtVote& v, const Domain& d) {
  DtVote mine = v;
  // a zone's vote (its CFL, its volume change, a failure) names a local zone; a contributor's
  // (the contact's, on the whole problem) already names a global node
  const bool zone = v.dt < 0.0 || v.cause == kDtCfl || v.cause == kDtVolume;
  if (zone && mine.id >= 0 && mine.id < static_cast<Gid>(d.part.zones.size())) mine.id = d.part.zones[mine.id];
  // one message a cycle: the cause and the id travel as doubles (exact below 2^53)
  const std::vector<double> all =
      comm::allgather(std::vector<double>{mine.dt, static_cast<double>(mine.cause), static_cast<double>(mine.id)});
  DtVote best;
  for (size_t r = 0; 3 * r < all.size(); ++r) {
    DtVote o{all[3 * r], static_cast<int>(all[3 * r + 1]), static_cast<Gid>(all[3 * r + 2])};
    if (r == 0 || dt_vote_better(o, best)) best = o;
  }
  return best;
}

namespace {
// rank 0: the owned values of every rank, placed at their global ids in G's field
template <class V>
void place(V& g, const std::vector<double>& vals, const std::vector<std::int64_t>& gids, int per) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), g);
  for (size_t i = 0; i < gids.size(); ++i)
    for (int k = 0; k < per; ++k) h(per * gids[i] + k) = static_cast<typename V::value_type>(vals[per * i + k]);
  Kokkos::deep_copy(g, h);
}
template <class S>
void gather_fields(S local, S& global, const std::vector<int>& owned_nodes, const std::vector<int>& owned_zones,
                   const std::vector<std::int64_t>& node_gids, const std::vector<std::int64_t>& zone_gids,
                   const std::vector<std::string>* only = nullptr) {
  std::map<std::string, std::pair<View1<Real>, View1<int>>> g;
  for_each_field(global, [&](const FieldInfo& fi, auto& v) {
    using V = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<V, View1<Real>>) g[fi.member].first = v;
    else g[fi.member].second = v;
  });
  for_each_field(local, [&](const FieldInfo& fi, auto& v) {
    using V = std::decay_t<decltype(v)>;
    if (only && std::find(only->begin(), only->end(), std::string(fi.member)) == only->end()) return;
    const bool empty = v.extent(0) == 0;
    const std::vector<int>& idx = fi.entity == Entity::Node ? owned_nodes : owned_zones;
    const int per = fi.entity == Entity::Corner ? 4 : 1;
    std::vector<double> mine;
    if (!empty) {
      auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), v);
      mine.reserve(per * idx.size());
      for (int i : idx)
        for (int k = 0; k < per; ++k) mine.push_back(static_cast<double>(h(per * static_cast<size_t>(i) + k)));
    }
    const std::vector<double> all = comm::gather0(mine);
    if (comm::rank() != 0 || empty) return;
    const auto& gids = fi.entity == Entity::Node ? node_gids : zone_gids;
    if constexpr (std::is_same_v<V, View1<Real>>) place(g[fi.member].first, all, gids, per);
    else place(g[fi.member].second, all, gids, per);
  });
}
}  // namespace

namespace {
void gather_some(const Problem& L, const Domain& d, Problem& G, const std::vector<std::string>* only) {
  std::vector<std::int64_t> mn, mz;
  for (int i : d.owned_nodes) mn.push_back(d.part.nodes[i]);
  for (int i : d.owned_zones) mz.push_back(d.part.zones[i]);
  const std::vector<std::int64_t> ng = comm::gather0(mn), zg = comm::gather0(mz);
  NodeState& gn = G.mesh;
  CornerState& gc = G.mesh;
  gather_fields<NodeState>(L.mesh, gn, d.owned_nodes, d.owned_zones, ng, zg, only);
  gather_fields<CornerState>(L.mesh, gc, d.owned_nodes, d.owned_zones, ng, zg, only);
  gather_fields<ZoneState>(L.zs, G.zs, d.owned_nodes, d.owned_zones, ng, zg, only);
}
}  // namespace

void gather_state(const Problem& L, const Domain& d, Problem& G) { gather_some(L, d, G, nullptr); }
void gather_fields(const Problem& L, const Domain& d, Problem& G, const std::vector<std::string>& members) {
  gather_some(L, d, G, &members);
}

void gather_gauge_nodes(const Problem& L, const Domain& d, Problem& G) {
  auto u = Kokkos::create_mirror_view_and_copy(HostSpace(), L.mesh.node_u);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), L.mesh.node_v);
  std::vector<double> mine;
  for (int n : d.gauge_nodes) mine.push_back(u(n)), mine.push_back(v(n));
  const std::vector<double> all = comm::gather0(mine);
  const std::vector<std::int64_t>& gids = d.gauge_gids_all;  // gathered once, at the domain's making
  if (comm::rank() != 0) return;
  auto gu = Kokkos::create_mirror_view_and_copy(HostSpace(), G.mesh.node_u);
  auto gv = Kokkos::create_mirror_view_and_copy(HostSpace(), G.mesh.node_v);
  for (size_t i = 0; i < gids.size(); ++i) gu(gids[i]) = all[2 * i], gv(gids[i]) = all[2 * i + 1];
  Kokkos::deep_copy(G.mesh.node_u, gu);
  Kokkos::deep_copy(G.mesh.node_v, gv);
}

}  // namespace crush

namespace crush {

std::vector<int> surface_pieces(const Problem& G, int& npieces) {
  const Surface& s = G.surface;
  auto h0 = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_node0);
  auto h1 = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_node1);
  auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_body);
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), G.mesh.node_x);
  auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), G.mesh.node_y);
  const int nbody = G.mesh.num_bodies > 0 ? G.mesh.num_bodies : 1;
  std::vector<int> nseg(nbody, 0);
  std::vector<double> len(nbody, 0.0);
  for (int k = 0; k < s.num_segments; ++k) ++nseg[hb(k)], len[hb(k)] += std::hypot(hx(h1(k)) - hx(h0(k)), hy(h1(k)) - hy(h0(k)));
  std::map<std::array<long long, 3>, int> ids;
  std::vector<int> piece(s.num_segments);
  for (int k = 0; k < s.num_segments; ++k) {
    const int b = hb(k);
    std::array<long long, 3> key{b, 0, 0};
    if (nseg[b] > 64) {
      const double cell = 8.0 * len[b] / nseg[b];
      key[1] = static_cast<long long>(std::floor(0.5 * (hx(h0(k)) + hx(h1(k))) / cell));
      key[2] = static_cast<long long>(std::floor(0.5 * (hy(h0(k)) + hy(h1(k))) / cell));
    }
    piece[k] = ids.emplace(key, static_cast<int>(ids.size())).first->second;
  }
  npieces = static_cast<int>(ids.size());
  return piece;
}

std::vector<char> pieces_within(const std::vector<double>& box, const std::vector<PieceBox>& part, double h, double lmax) {
  const double lo = -1.0e300;
  const int npieces = static_cast<int>(box.size() / 4);
  std::vector<char> in(npieces, 0);
  for (const auto& pr : part) in[pr.first] = 1;
  if (part.empty()) return in;
  // a grid of the parts' boxes, grown by h
  double ext = 0.0;
  for (const auto& pr : part) ext = std::max(ext, std::max(pr.second[1] + pr.second[0], pr.second[3] + pr.second[2]));
  const double cell = h + std::min(ext, 8.0 * h + lmax);
  std::unordered_map<long long, std::vector<std::array<double, 4>>> grid;
  const auto key = [](long long i, long long j) { return i * 2654435761LL + j; };
  for (const auto& pr : part) {
    const auto& r = pr.second;
    const std::array<double, 4> g{-r[0] - h, r[1] + h, -r[2] - h, r[3] + h};  // xmin, xmax, ymin, ymax
    for (long long i = static_cast<long long>(std::floor(g[0] / cell)); i <= static_cast<long long>(std::floor(g[1] / cell)); ++i)
      for (long long j = static_cast<long long>(std::floor(g[2] / cell)); j <= static_cast<long long>(std::floor(g[3] / cell)); ++j)
        grid[key(i, j)].push_back(g);
  }
  for (int b = 0; b < npieces; ++b) {
    const double* q = &box[4 * static_cast<size_t>(b)];
    if (in[b] || q[1] == lo) continue;  // (a piece with no boundary node: none)
    const double x0 = -q[0], x1 = q[1], y0 = -q[2], y1 = q[3];
    for (long long i = static_cast<long long>(std::floor(x0 / cell)); i <= static_cast<long long>(std::floor(x1 / cell)) && !in[b]; ++i)
      for (long long j = static_cast<long long>(std::floor(y0 / cell)); j <= static_cast<long long>(std::floor(y1 / cell)) && !in[b]; ++j) {
        const auto it = grid.find(key(i, j));
        if (it == grid.end()) continue;
        for (const auto& g : it->second)
          if (x0 <= g[1] && x1 >= g[0] && y0 <= g[3] && y1 >= g[2]) {
            in[b] = 1;
            break;
          }
      }
  }
  return in;
}

HeldReach held_reach(Real reach, Real capture, Real lmax) {
  HeldReach h;
  h.reach = 1.5 * std::max(reach, 1.5 * capture);
  h.need = 2.0 * h.reach + 2.0 * lmax;
  h.hold = h.need + 2.0 * lmax;
  return h;
}

ContactHold estimate_contact_hold(const Problem& G, const Partition& p) {
  ContactHold e;
  if (!G.contact_on) return e;
  const Surface& s = G.surface;
  auto h0 = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_node0);
  auto h1 = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_node1);
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), G.mesh.node_x);
  auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), G.mesh.node_y);
  int npieces = 0;
  const std::vector<int> piece = surface_pieces(G, npieces);
  const double lo = -1.0e300;
  std::vector<double> box(4 * static_cast<size_t>(npieces), lo);
  std::vector<std::map<int, std::array<double, 4>>> parts(p.ranks);
  double lmax = 0.0;
  for (int k = 0; k < s.num_segments; ++k) {
    lmax = std::max(lmax, std::hypot(hx(h1(k)) - hx(h0(k)), hy(h1(k)) - hy(h0(k))));
    for (const int n : {static_cast<int>(h0(k)), static_cast<int>(h1(k))}) {
      const double x = hx(n), y = hy(n);
      double* q = &box[4 * static_cast<size_t>(piece[k])];
      q[0] = std::max(q[0], -x), q[1] = std::max(q[1], x), q[2] = std::max(q[2], -y), q[3] = std::max(q[3], y);
      auto& r = parts[p.node_rank[n]].emplace(piece[k], std::array<double, 4>{lo, lo, lo, lo}).first->second;
      r[0] = std::max(r[0], -x), r[1] = std::max(r[1], x), r[2] = std::max(r[2], -y), r[3] = std::max(r[3], y);
    }
  }
  // the choice at the first search, before any margin (as the run's first choice makes it)
  const double capture = G.contact.capture > 0.0 ? G.contact.capture : 0.5 * shortest_surface_segment(G.mesh, s);
  const double hold = held_reach(capture, capture, lmax).hold;
  std::vector<std::vector<int>> nodes_of(npieces);
  for (int k = 0; k < s.num_segments; ++k) nodes_of[piece[k]].push_back(h0(k)), nodes_of[piece[k]].push_back(h1(k));
  e.held.assign(p.ranks, 0), e.others.assign(p.ranks, 0);
  for (int r = 0; r < p.ranks; ++r) {
    std::vector<PieceBox> mine(parts[r].begin(), parts[r].end());
    const std::vector<char> in = pieces_within(box, mine, hold, lmax);
    std::vector<int> held;
    for (int b = 0; b < npieces; ++b)
      if (in[b]) held.insert(held.end(), nodes_of[b].begin(), nodes_of[b].end());
    std::sort(held.begin(), held.end());
    held.erase(std::unique(held.begin(), held.end()), held.end());
    e.held[r] = static_cast<long long>(held.size());
    for (int n : held) e.others[r] += p.node_rank[n] != r ? 1 : 0;
  }
  return e;
}

DividedContact::DividedContact(const Domain& d, Problem& G, std::unique_ptr<Contact> contact)
    : d_(d), G_(G), c_(std::move(contact)), me_(comm::rank()) {
  const Surface& s = G.surface;
  auto h0 = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_node0);
  auto h1 = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_node1);
  auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_body);
  auto hz = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_zone);
  seg0_.assign(h0.data(), h0.data() + s.num_segments);
  seg1_.assign(h1.data(), h1.data() + s.num_segments);
  seg_body_.assign(hb.data(), hb.data() + s.num_segments);
  seg_zone_.assign(hz.data(), hz.data() + s.num_segments);
  local_of_.assign(G.mesh.num_nodes, -1);
  for (size_t i = 0; i < d.part.nodes.size(); ++i) local_of_[d.part.nodes[i]] = static_cast<int>(i);
  auto hbn = Kokkos::create_mirror_view_and_copy(HostSpace(), s.boundary_nodes);
  for (int i = 0; i < s.num_boundary_nodes; ++i)
    if (d.node_rank[hbn(i)] == me_) owned_bnodes_.push_back(hbn(i));
  {  // every rank's owned boundary nodes, rank after rank: their places in the whole boundary
    std::vector<std::int64_t> mine(owned_bnodes_.begin(), owned_bnodes_.end());
    const std::vector<std::int64_t> all = comm::gather0(mine);
    std::vector<int> whole(hbn.data(), hbn.data() + s.num_boundary_nodes);
    for (std::int64_t n : all)
      place_.push_back(static_cast<int>(std::lower_bound(whole.begin(), whole.end(), static_cast<int>(n)) - whole.begin()));
  }
  int npieces = 0;
  piece_of_ = surface_pieces(G, npieces);
  held_.assign(npieces, 0);
}

void DividedContact::max(std::vector<double>& v) {
  const auto t0 = std::chrono::steady_clock::now();
  comm::max_all(v);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
long long DividedContact::sum(long long v) {
  const auto t0 = std::chrono::steady_clock::now();
  const long long r = comm::sum_all(v);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

template <class At>
void DividedContact::exchange(const std::vector<View1<Real>>& fields, const At& at) {
  const auto t0 = std::chrono::steady_clock::now();
  const size_t nf = fields.size();
  std::vector<typename View1<Real>::HostMirror> h;
  for (const auto& f : fields) h.push_back(Kokkos::create_mirror_view_and_copy(HostSpace(), f));
  auto& send = send_buf_;
  auto& recv = recv_buf_;  // (kept from one exchange to the next: no allocation a sweep)
  send.resize(peers_.size()), recv.resize(peers_.size());
  for (size_t p = 0; p < peers_.size(); ++p) {
    send[p].clear();
    for (int b : send_[p])
      for (size_t f = 0; f < nf; ++f) send[p].push_back(h[f](at(b)));
    recv[p].resize(nf * recv_[p].size());
  }
  comm::exchange(peers_, send, recv);
  for (size_t p = 0; p < peers_.size(); ++p) {
    for (size_t i = 0; i < recv_[p].size(); ++i)
      for (size_t f = 0; f < nf; ++f) h[f](at(recv_[p][i])) = recv[p][nf * i + f];
    values_ += static_cast<long long>(recv[p].size());
    messages_ += 2;
  }
  for (size_t f = 0; f < nf; ++f) Kokkos::deep_copy(fields[f], h[f]);
  ++exchanges_;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void DividedContact::from_owners(const std::vector<View1<Real>>& fields) {
  exchange(fields, [](int b) { return b; });
}

// Which pieces of surface this rank holds (a grain whole, a plate in pieces), chosen again at each
// search that falls due: every piece with a boundary node in its mesh, and every piece whose box
// comes within H of the part of one of those on this rank. H covers two reaches and two segments
// (a slave whose pair touches an owned node, and that slave's own candidates, with the segments
// beside theirs that the projection reads); the surfaces are held for twice that, and chosen anew
// only when a piece needed comes from beyond them (on any rank: the exchange lists are every rank's).
void DividedContact::choose_surfaces(const Mesh& mesh, Real dt) {
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_x);
  auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_y);
  auto hu = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_u);
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_v);
  const int nbody = static_cast<int>(held_.size());  // (pieces)
  const double lo = -1.0e300;
  // every piece's box, from the boundary nodes on each rank (as maxima: -xmin, xmax, -ymin, ymax;
  // a ghost's position is its owner's, to the bit)
  std::vector<double> box(4 * static_cast<size_t>(nbody), lo);
  // the pieces with a boundary node on this rank (owned, or a ghost of a body cut by the partition,
  // whose forces and velocities must follow its owner's): that part's box
  for (size_t k = 0; k < seg0_.size(); ++k)
    for (const int g : {seg0_[k], seg1_[k]}) {
      const int l = local_of_[g];
      if (l < 0) continue;
      const double x = hx(l), y = hy(l);
      double* q = &box[4 * static_cast<size_t>(piece_of_[k])];
      q[0] = std::max(q[0], -x), q[1] = std::max(q[1], x), q[2] = std::max(q[2], -y), q[3] = std::max(q[3], y);
    }
  std::vector<PieceBox> part;  // (before the reduction: this rank's parts)
  for (int b = 0; b < nbody; ++b)
    if (box[4 * static_cast<size_t>(b) + 1] != lo)
      part.push_back({b, {box[4 * static_cast<size_t>(b)], box[4 * static_cast<size_t>(b) + 1],
                          box[4 * static_cast<size_t>(b) + 2], box[4 * static_cast<size_t>(b) + 3]}});
  // the longest segment that has a node owned here (its other end local: a plate's cut) and the reach
  double lmax = 0.0;
  for (size_t k = 0; k < seg0_.size(); ++k) {
    const int a = seg0_[k], b = seg1_[k];
    if (d_.node_rank[a] != me_ || local_of_[b] < 0) continue;
    const int la = local_of_[a], lb = local_of_[b];
    lmax = std::max(lmax, std::hypot(hx(lb) - hx(la), hy(lb) - hy(la)));
  }
  // the boundary nodes' velocity box: the margin of the search that follows this choice
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (int g : owned_bnodes_) {
    const int l = local_of_[g];
    umin = std::min(umin, hu(l)), umax = std::max(umax, hu(l)), vmin = std::min(vmin, hv(l)), vmax = std::max(vmax, hv(l));
  }
  box.push_back(lmax);
  box.push_back(c_->reach());
  box.insert(box.end(), {-umin, umax, -vmin, vmax});
  comm::max_all(box);
  const size_t at = 4 * static_cast<size_t>(nbody);
  lmax = box[at];
  const Real capture = c_->capture();
  const Real next = capture + search_motion(-box[at + 2], box[at + 3], -box[at + 4], box[at + 5], dt,
                                            c_->params().search_every);
  const Real reach = std::max<Real>(box[at + 1], next);
  box.resize(at);
  const HeldReach hr = held_reach(reach, capture, lmax);
  const double need = hr.need, hold = hr.hold;
  const auto within = [&](double h) { return pieces_within(box, part, h, lmax); };
  const std::vector<char> needed = within(need);
  bool short_of = bnodes_.empty() && choices_ == 0;
  for (int b = 0; b < nbody && !short_of; ++b) short_of = needed[b] && !held_[b];
  held_reach_ = hr.reach;
  if (comm::max_all(static_cast<long long>(short_of)) == 0) return;
  held_ = within(hold);
  ++choices_;
  bind_held();
}

// Bind the contact to the held bodies' surfaces, and make the exchange lists: each rank's held
// boundary nodes that others own, from every rank, so a sender's list and its receiver's are the
// same nodes in the same (ascending) order.
void DividedContact::bind_held() {
  const Surface& S = G_.surface;
  const int nn = G_.mesh.num_nodes;
  std::vector<int> segs;
  for (size_t k = 0; k < seg0_.size(); ++k)
    if (held_[piece_of_[k]]) segs.push_back(static_cast<int>(k));
  std::vector<char> body(G_.mesh.num_bodies > 0 ? G_.mesh.num_bodies : 1, 0);
  for (int k : segs) body[seg_body_[k]] = 1;
  held_count_ = 0;
  for (char h : body) held_count_ += h ? 1 : 0;
  Surface sub;
  sub.num_segments = static_cast<int>(segs.size());
  sub.seg_node0 = View1<int>("held_seg_node0", segs.size());
  sub.seg_node1 = View1<int>("held_seg_node1", segs.size());
  sub.seg_zone = View1<int>("held_seg_zone", segs.size());
  sub.seg_body = View1<int>("held_seg_body", segs.size());
  auto s0 = Kokkos::create_mirror_view(sub.seg_node0);
  auto s1 = Kokkos::create_mirror_view(sub.seg_node1);
  auto sz = Kokkos::create_mirror_view(sub.seg_zone);
  auto sb = Kokkos::create_mirror_view(sub.seg_body);
  std::vector<int> count(nn + 1, 0);
  for (size_t j = 0; j < segs.size(); ++j) {
    const int k = segs[j];
    s0(j) = seg0_[k], s1(j) = seg1_[k], sz(j) = seg_zone_[k], sb(j) = seg_body_[k];
    ++count[seg0_[k] + 1], ++count[seg1_[k] + 1];
  }
  sub.node_seg_offset = View1<int>("held_node_seg_offset", nn + 1);
  auto off = Kokkos::create_mirror_view(sub.node_seg_offset);
  off(0) = 0;
  bnodes_.clear();
  for (int n = 0; n < nn; ++n) {
    off(n + 1) = off(n) + count[n + 1];
    if (count[n + 1] > 0) bnodes_.push_back(n);
  }
  sub.node_seg_list = View1<int>("held_node_seg_list", off(nn));
  auto lst = Kokkos::create_mirror_view(sub.node_seg_list);
  std::vector<int> fill(off.data(), off.data() + nn);
  for (size_t j = 0; j < segs.size(); ++j) {  // ascending segment per node, as build_surface's
    lst(fill[seg0_[segs[j]]]++) = static_cast<int>(j);
    if (seg1_[segs[j]] != seg0_[segs[j]]) lst(fill[seg1_[segs[j]]]++) = static_cast<int>(j);
  }
  sub.num_boundary_nodes = static_cast<int>(bnodes_.size());
  sub.boundary_nodes = View1<int>("held_boundary_nodes", bnodes_.size());
  auto hbn = Kokkos::create_mirror_view(sub.boundary_nodes);
  for (size_t i = 0; i < bnodes_.size(); ++i) hbn(i) = bnodes_[i];
  Kokkos::deep_copy(sub.seg_node0, s0);
  Kokkos::deep_copy(sub.seg_node1, s1);
  Kokkos::deep_copy(sub.seg_zone, sz);
  Kokkos::deep_copy(sub.seg_body, sb);
  Kokkos::deep_copy(sub.node_seg_offset, off);
  Kokkos::deep_copy(sub.node_seg_list, lst);
  Kokkos::deep_copy(sub.boundary_nodes, hbn);
  (void)S;
  c_->bind(G_.mesh, sub);
  std::vector<char> owned(bnodes_.size());
  std::vector<std::int64_t> ask;  // (this rank << 40) | node, for each held node another rank owns
  ghosts_ = 0;
  for (size_t i = 0; i < bnodes_.size(); ++i) {
    owned[i] = d_.node_rank[bnodes_[i]] == me_;
    if (!owned[i]) ask.push_back((static_cast<std::int64_t>(me_) << 40) | bnodes_[i]), ++ghosts_;
  }
  const auto index = [&](int n) {
    return static_cast<int>(std::lower_bound(bnodes_.begin(), bnodes_.end(), n) - bnodes_.begin());
  };
  c_->set_ranks(this, owned);
  owned_b_.clear();
  for (int n : owned_bnodes_) owned_b_.push_back(index(n));
  const std::vector<std::int64_t> all = comm::allgather(ask);
  std::map<int, std::pair<std::vector<int>, std::vector<int>>> lists;  // peer -> (send, recv)
  for (std::int64_t e : all) {
    const int who = static_cast<int>(e >> 40), n = static_cast<int>(e & ((std::int64_t(1) << 40) - 1));
    if (who == me_) lists[d_.node_rank[n]].second.push_back(index(n));
    else if (d_.node_rank[n] == me_) lists[who].first.push_back(index(n));
  }
  peers_.clear(), send_.clear(), recv_.clear();
  for (auto& [p, sr] : lists) peers_.push_back(p), send_.push_back(sr.first), recv_.push_back(sr.second);
}

// The owned boundary nodes' values of the rank's fields (local ids) into G's (ids of G); and G's
// values of the held boundary nodes back into the rank's fields, for those in its mesh. (Through
// host mirrors, as the halo's exchange: on a GPU whole fields cross to the host and back, which is
// right but not fast; packing on the device, for a CUDA-aware MPI, is the step that would change.)
void DividedContact::to_whole(const std::vector<View1<Real>>& local, const std::vector<View1<Real>>& whole) const {
  for (size_t f = 0; f < local.size(); ++f) {
    auto hl = Kokkos::create_mirror_view_and_copy(HostSpace(), local[f]);
    auto hw = Kokkos::create_mirror_view_and_copy(HostSpace(), whole[f]);
    for (int n : owned_bnodes_) hw(n) = hl(local_of_[n]);
    Kokkos::deep_copy(whole[f], hw);
  }
}
void DividedContact::to_local(const std::vector<View1<Real>>& whole, const std::vector<View1<Real>>& local) const {
  for (size_t f = 0; f < local.size(); ++f) {
    auto hw = Kokkos::create_mirror_view_and_copy(HostSpace(), whole[f]);
    auto hl = Kokkos::create_mirror_view_and_copy(HostSpace(), local[f]);
    for (int n : bnodes_)
      if (local_of_[n] >= 0) hl(local_of_[n]) = hw(n);
    Kokkos::deep_copy(local[f], hl);
  }
}

void DividedContact::apply(const Mesh& mesh, const ZoneState&, Real dt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (c_->search_due()) choose_surfaces(mesh, dt);
  const auto t1 = std::chrono::steady_clock::now();
  choose_seconds_ += std::chrono::duration<double>(t1 - t0).count();
  Mesh& g = G_.mesh;
  std::vector<View1<Real>> l = {mesh.node_x, mesh.node_y, mesh.node_u, mesh.node_v, mesh.node_fx, mesh.node_fy};
  std::vector<View1<Real>> w = {g.node_x, g.node_y, g.node_u, g.node_v, g.node_fx, g.node_fy};
  if (d_.rz) l.push_back(mesh.node_mass_a), l.push_back(mesh.node_w), w.push_back(g.node_mass_a), w.push_back(g.node_w);
  // the owned boundary nodes' state into G, then the held ones' from their owners
  to_whole(l, w);
  const auto node = [this](int b) { return bnodes_[b]; };
  exchange(w, node);
  const auto t2 = std::chrono::steady_clock::now();
  c_->apply(g, G_.zs, dt);
  const auto t3 = std::chrono::steady_clock::now();
  if (failure_.empty() && c_->reach() > held_reach_) {
    char m[200];
    std::snprintf(m, sizeof m,
                  "contact over ranks: the search reached %.3g cm, beyond the %.3g cm the surfaces held on each rank "
                  "cover (a motion far faster than the last search's)",
                  c_->reach(), held_reach_);
    failure_ = m;
  }
  // the held nodes' forces, their owners', then this rank's boundary nodes' back into its mesh
  exchange({g.node_fx, g.node_fy}, node);
  to_local({g.node_fx, g.node_fy}, {mesh.node_fx, mesh.node_fy});
  outside_seconds_ += std::chrono::duration<double>(t2 - t1).count() +
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t3).count();
}

void DividedContact::after_advance(const Mesh& mesh, Real dt) {
  const auto t0 = std::chrono::steady_clock::now();
  Mesh& g = G_.mesh;
  const std::vector<View1<Real>> l = {mesh.node_u, mesh.node_v, mesh.node_ubar, mesh.node_vbar};
  const std::vector<View1<Real>> w = {g.node_u, g.node_v, g.node_ubar, g.node_vbar};
  to_whole(l, w);
  const auto node = [this](int b) { return bnodes_[b]; };
  exchange(w, node);
  const auto t1 = std::chrono::steady_clock::now();
  c_->after_advance(g, dt);
  const auto t2 = std::chrono::steady_clock::now();
  exchange({g.node_u, g.node_v}, node);  // the rebound's velocities, their owners'
  to_local({g.node_u, g.node_v}, {mesh.node_u, mesh.node_v});
  // the contact work in the one-process order: the owners' terms at their places in the whole
  // boundary (ascending node id), OrderedSum's blocks over it, and the rebound's over the nodes in
  // a pushing pair
  auto ht = Kokkos::create_mirror_view_and_copy(HostSpace(), c_->work_by_node());
  auto he = Kokkos::create_mirror_view_and_copy(HostSpace(), c_->rebound_by_node());
  auto hp = Kokkos::create_mirror_view_and_copy(HostSpace(), c_->paired_nodes());
  // (each rank's owned boundary nodes are a fixed list, so only the values travel: rank after rank,
  // placed by the lists every rank has)
  std::vector<double> mine;
  mine.reserve(3 * owned_bnodes_.size());
  for (const int b : owned_b_) {
    mine.push_back(ht(b)), mine.push_back(hp(b) ? he(b) : 0.0), mine.push_back(hp(b) ? 1.0 : 0.0);
  }
  const auto tg = std::chrono::steady_clock::now();
  const std::vector<double> all = comm::gather0(mine);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - tg).count();
  if (me_ != 0) {  // (rank 0 writes every output: the others need no total)
    work_ = 0.0;
    outside_seconds_ += std::chrono::duration<double>(t1 - t0).count() +
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
    return;
  }
  // (the buffers kept from one step to the next: no allocation a cycle)
  std::vector<double>&t = work_buf_[0], &v = work_buf_[1], &flag = work_buf_[2], &e = work_buf_[3];
  t.resize(place_.size()), v.resize(place_.size()), flag.resize(place_.size());
  for (size_t k = 0; k < place_.size(); ++k) {
    const int at = place_[k];
    t[at] = all[3 * k], v[at] = all[3 * k + 1], flag[at] = all[3 * k + 2];
  }
  e.clear();
  for (size_t k = 0; k < t.size(); ++k)
    if (flag[k] != 0.0) e.push_back(v[k]);
  work_ = OrderedSum::host(t.data(), static_cast<int>(t.size()));
  outside_seconds_ += std::chrono::duration<double>(t1 - t0).count() +
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
  if (c_->stats().active > 0 && c_->params().method != kContactPenalty)
    work_ += OrderedSum::host(e.data(), static_cast<int>(e.size()));
}

}  // namespace crush

namespace crush {

double one_process_sum(const View1<Real>& terms, const View1<int>& nodes, const Domain& d,
                       const std::vector<Gid>& global) {
  auto ht = Kokkos::create_mirror_view_and_copy(HostSpace(), terms);
  auto hn = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes);
  std::vector<double> mine;
  for (size_t i = 0; i < hn.extent(0); ++i) {
    const int l = hn(i);
    if (!d.part.node_owned[l]) continue;
    const Gid g = d.part.nodes[l];
    const auto it = std::lower_bound(global.begin(), global.end(), g);
    mine.push_back(static_cast<double>(it - global.begin())), mine.push_back(ht(i));
  }
  const std::vector<double> all = comm::allgather(mine);
  std::vector<double> t(global.size(), 0.0);
  for (size_t k = 0; k + 1 < all.size(); k += 2) t[static_cast<size_t>(all[k])] = all[k + 1];
  return OrderedSum::host(t.data(), static_cast<int>(t.size()));
}

}  // namespace crush
