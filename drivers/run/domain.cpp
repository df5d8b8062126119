#include "run/domain.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <type_traits>

#include "core/ordered_sum.hpp"
#include "mpi/comm.hpp"

namespace crush {

std::string distributed_unsupported(const Problem& G) {
  if (G.contact_on && G.contact.method == kContactPenalty)
    return "the penalty contact (contact.method: penalty reads the master zones' interior nodes)";
  return "";
}

int ghost_layers(const Problem& G) { return G.hp.viscosity == kViscosityEdge ? 2 : 1; }

Domain make_domain(const Problem& G) {
  const Mesh& m = G.mesh;
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_x);
  auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_y);
  auto hz = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_body);
  std::vector<double> x(hx.data(), hx.data() + m.num_nodes), y(hy.data(), hy.data() + m.num_nodes);
  std::vector<int> zn(4 * static_cast<size_t>(m.num_zones)), zb(hb.data(), hb.data() + m.num_zones);
  for (int z = 0; z < m.num_zones; ++z)
    for (int k = 0; k < 4; ++k) zn[4 * z + k] = hz(z, k);
  // the edge viscosity's limiter reads the nodes beyond each edge: a second layer holds them
  const int layers = ghost_layers(G);
  const Partition p = partition_mesh(x, y, zn, zb, m.num_bodies, comm::size(), layers);
  Domain d;
  d.part = std::move(rank_meshes(p, zn, layers)[comm::rank()]);
  d.rz = G.hp.geometry == kRz;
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

ReplicatedContact::ReplicatedContact(const Domain& d, Problem& G, std::unique_ptr<NodeForceContributor> contact)
    : d_(d), G_(G), c_(std::move(contact)) {
  auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), G.surface.boundary_nodes);
  std::vector<char> boundary(G.mesh.num_nodes, 0);
  for (size_t i = 0; i < hb.extent(0); ++i) boundary[hb(i)] = 1;
  for (size_t i = 0; i < d.part.nodes.size(); ++i) {
    const int g = d.part.nodes[i];
    if (!boundary[g]) continue;
    local_.push_back(static_cast<int>(i)), global_.push_back(g);
    if (d.part.node_owned[i]) owned_local_.push_back(static_cast<int>(i)), owned_gid_.push_back(g);
  }
  all_gid_ = comm::allgather(owned_gid_);
}

namespace {
// every rank's owned boundary nodes' values of `fields` (local views) into the same fields of G
void share(const std::vector<View1<Real>>& local, const std::vector<View1<Real>>& whole, const std::vector<int>& own,
           const std::vector<std::int64_t>& all_gid) {
  const size_t nf = local.size();
  std::vector<typename View1<Real>::HostMirror> hl, hw;
  for (size_t f = 0; f < nf; ++f)
    hl.push_back(Kokkos::create_mirror_view_and_copy(HostSpace(), local[f])),
        hw.push_back(Kokkos::create_mirror_view_and_copy(HostSpace(), whole[f]));
  std::vector<double> mine;
  mine.reserve(nf * own.size());
  for (int n : own)
    for (size_t f = 0; f < nf; ++f) mine.push_back(hl[f](n));
  const std::vector<double> all = comm::allgather(mine);
  for (size_t i = 0; i < all_gid.size(); ++i)
    for (size_t f = 0; f < nf; ++f) hw[f](all_gid[i]) = all[nf * i + f];
  for (size_t f = 0; f < nf; ++f) Kokkos::deep_copy(whole[f], hw[f]);
}
// G's values of `fields` at this rank's boundary nodes back into its local views
void take(const std::vector<View1<Real>>& whole, const std::vector<View1<Real>>& local, const std::vector<int>& lid,
          const std::vector<int>& gid) {
  for (size_t f = 0; f < whole.size(); ++f) {
    auto hw = Kokkos::create_mirror_view_and_copy(HostSpace(), whole[f]);
    auto hl = Kokkos::create_mirror_view_and_copy(HostSpace(), local[f]);
    for (size_t i = 0; i < lid.size(); ++i) hl(lid[i]) = hw(gid[i]);
    Kokkos::deep_copy(local[f], hl);
  }
}
}  // namespace

void ReplicatedContact::apply(const Mesh& mesh, const ZoneState&, Real dt) {
  Mesh& g = G_.mesh;
  std::vector<View1<Real>> l = {mesh.node_x, mesh.node_y, mesh.node_u, mesh.node_v, mesh.node_fx, mesh.node_fy};
  std::vector<View1<Real>> w = {g.node_x, g.node_y, g.node_u, g.node_v, g.node_fx, g.node_fy};
  if (d_.rz) l.push_back(mesh.node_mass_a), l.push_back(mesh.node_w), w.push_back(g.node_mass_a), w.push_back(g.node_w);
  share(l, w, owned_local_, all_gid_);
  c_->apply(g, G_.zs, dt);
  take({g.node_fx, g.node_fy}, {mesh.node_fx, mesh.node_fy}, local_, global_);
}

void ReplicatedContact::after_advance(const Mesh& mesh, Real dt) {
  Mesh& g = G_.mesh;
  share({mesh.node_u, mesh.node_v, mesh.node_ubar, mesh.node_vbar}, {g.node_u, g.node_v, g.node_ubar, g.node_vbar},
        owned_local_, all_gid_);
  c_->after_advance(g, dt);
  take({g.node_u, g.node_v, g.node_ubar, g.node_vbar}, {mesh.node_u, mesh.node_v, mesh.node_ubar, mesh.node_vbar},
       local_, global_);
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
