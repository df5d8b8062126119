#include "mesh/surface.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace crush {

namespace {
template <class T>
View1<T> upload(const std::string& name, const std::vector<T>& h) {
  View1<T> d(Kokkos::view_alloc(name, Kokkos::WithoutInitializing), h.size());
  auto m = Kokkos::create_mirror_view(d);
  for (size_t i = 0; i < h.size(); ++i) m(i) = h[i];
  Kokkos::deep_copy(d, m);
  return d;
}
}  // namespace

Surface build_surface(const Topology& topo) {
  const int nz = topo.num_zones, nn = topo.num_nodes;
  auto zn = Kokkos::create_mirror_view_and_copy(HostSpace(), topo.zone_nodes);
  auto zb = Kokkos::create_mirror_view_and_copy(HostSpace(), topo.zone_body);
  // every edge of every zone as (lower node, higher node, edge id = 4 z + k), sorted: an edge that
  // appears once is on the surface
  std::vector<std::array<int, 3>> e;
  e.reserve(4 * static_cast<size_t>(nz));
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) {
      const int a = zn(z, k), b = zn(z, (k + 1) & 3);
      if (a != b) e.push_back({std::min(a, b), std::max(a, b), 4 * z + k});
    }
  std::sort(e.begin(), e.end());
  std::vector<char> boundary(4 * static_cast<size_t>(nz), 0);
  for (size_t i = 0; i < e.size();) {
    size_t j = i + 1;
    while (j < e.size() && e[j][0] == e[i][0] && e[j][1] == e[i][1]) ++j;
    if (j == i + 1) boundary[e[i][2]] = 1;
    i = j;
  }
  std::vector<int> n0, n1, sz, sb;
  for (int c = 0; c < 4 * nz; ++c)
    if (boundary[c]) {
      const int z = c / 4, k = c % 4;
      n0.push_back(zn(z, k));
      n1.push_back(zn(z, (k + 1) & 3));
      sz.push_back(z);
      sb.push_back(zb(z));
    }
  const int ns = static_cast<int>(n0.size());
  std::vector<int> off(nn + 1, 0);
  for (int s = 0; s < ns; ++s) {
    ++off[n0[s] + 1];
    ++off[n1[s] + 1];
  }
  for (int n = 0; n < nn; ++n) off[n + 1] += off[n];
  std::vector<int> list(2 * static_cast<size_t>(ns)), fill(off.begin(), off.end() - 1);
  for (int s = 0; s < ns; ++s) {  // ascending per node: segments are visited in order
    list[fill[n0[s]]++] = s;
    list[fill[n1[s]]++] = s;
  }
  std::vector<int> bn;
  for (int n = 0; n < nn; ++n)
    if (off[n + 1] > off[n]) bn.push_back(n);
  Surface s;
  s.num_segments = ns;
  s.num_boundary_nodes = static_cast<int>(bn.size());
  s.seg_node0 = upload("seg_node0", n0);
  s.seg_node1 = upload("seg_node1", n1);
  s.seg_zone = upload("seg_zone", sz);
  s.seg_body = upload("seg_body", sb);
  s.node_seg_offset = upload("node_seg_offset", off);
  s.node_seg_list = upload("node_seg_list", list);
  s.boundary_nodes = upload("boundary_nodes", bn);
  return s;
}

std::string surface_defects(const Surface& s) {
  auto n0 = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_node0);
  auto n1 = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_node1);
  auto sb = Kokkos::create_mirror_view_and_copy(HostSpace(), s.seg_body);
  auto off = Kokkos::create_mirror_view_and_copy(HostSpace(), s.node_seg_offset);
  auto list = Kokkos::create_mirror_view_and_copy(HostSpace(), s.node_seg_list);
  const int nn = static_cast<int>(off.extent(0)) - 1;
  for (int n = 0; n < nn; ++n) {
    int out = 0, in = 0;
    for (int j = off(n); j < off(n + 1); ++j) {
      const int g = list(j);
      out += n0(g) == n;
      in += n1(g) == n;
      if (sb(g) != sb(list(off(n))))
        return "node " + std::to_string(n) + " is on the surface of two bodies (bodies share no nodes)";
    }
    if (in != out)
      return "node " + std::to_string(n) + " starts " + std::to_string(out) + " surface segments and ends " +
             std::to_string(in) + ": the body's boundary is not closed";
  }
  return "";
}

}  // namespace crush
