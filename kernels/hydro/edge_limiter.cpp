#include "hydro/edge_limiter.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace crush {

EdgeContinuation edge_continuations(int nz, const std::vector<int>& zn) {
  std::map<std::pair<int, int>, std::vector<int>> by_edge;  // undirected edge -> its zones
  auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) {
      const int a = zn[4 * z + k], b = zn[4 * z + ((k + 1) & 3)];
      if (a != b) by_edge[key(a, b)].push_back(z);
    }
  // in zone w (not z) across the edge (s, t): the neighbour of s in w other than t
  auto across = [&](int z, int s, int t) {
    const auto it = by_edge.find(key(s, t));
    if (s == t || it == by_edge.end()) return -1;
    for (int w : it->second) {
      if (w == z) continue;
      for (int j = 0; j < 4; ++j) {
        if (zn[4 * w + j] != s) continue;
        const int nb = zn[4 * w + ((j + 1) & 3)], pb = zn[4 * w + ((j + 3) & 3)];
        const int other = nb == t ? pb : (pb == t ? nb : -1);
        return other == s ? -1 : other;
      }
    }
    return -1;
  };
  EdgeContinuation c;
  c.beyond.assign(4 * static_cast<size_t>(nz), -1);
  c.before.assign(4 * static_cast<size_t>(nz), -1);
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) {
      const int a = zn[4 * z + k], b = zn[4 * z + ((k + 1) & 3)];
      const int nxt = zn[4 * z + ((k + 2) & 3)], prv = zn[4 * z + ((k + 3) & 3)];
      if (a == b) continue;
      c.beyond[4 * z + k] = across(z, b, nxt);  // continues a -> b beyond b
      c.before[4 * z + k] = across(z, a, prv);  // continues a -> b before a
    }
  return c;
}

void edge_limiter(const Mesh& mesh) {
  const auto zn = mesh.zone_nodes, zb = mesh.zone_edge_beyond, zf = mesh.zone_edge_before;
  const auto nu = mesh.node_u, nv = mesh.node_v;
  const auto psi = mesh.corner_psi;
  Kokkos::parallel_for(
      "crush::edge_limiter", RangePolicy(0, mesh.num_zones), KOKKOS_LAMBDA(const int z) {
        for (int k = 0; k < 4; ++k) {
          const int a = zn(z, k), b = zn(z, (k + 1) & 3);
          const int d = zb(z, k), e = zf(z, k);
          const Real dux = nu(b) - nu(a), duy = nv(b) - nv(a);
          const Real fx = d >= 0 ? nu(d) - nu(b) : 0.0, fy = d >= 0 ? nv(d) - nv(b) : 0.0;
          const Real bx = e >= 0 ? nu(a) - nu(e) : 0.0, by = e >= 0 ? nv(a) - nv(e) : 0.0;
          psi(4 * z + k) = edge_psi(dux, duy, fx, fy, d >= 0, bx, by, e >= 0);
        }
      });
}

}  // namespace crush
