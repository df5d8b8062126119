// crush: building the device mesh from a host description (setup only, not in the cycle).
#include "mesh/mesh.hpp"

#include <cstdint>
#include <stdexcept>
#include <type_traits>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "hydro/hydro_state.hpp"

namespace crush {

namespace {
// Large fields live on 2 MB pages (Linux transparent huge pages, "madvise" mode as on Debian):
// a cycle streams through ~40 arrays, and with 4 kB pages the TLB misses cost ~15% of the gas
// cycle on a 3e5-zone mesh (measured: best of 5, 11.5 vs 13.5 M zone-cycles/s on 2 threads).
// The field is a 2 MB-aligned subview of a padded allocation, advised before its first touch.
constexpr size_t kHugePage = size_t(2) << 20;
constexpr size_t kHugeMin = size_t(1) << 20;  // smaller fields: plain allocation

template <class T>
View1<T> field_uninit(const std::string& name, size_t n) {
  if constexpr (Kokkos::SpaceAccessibility<HostSpace, MemSpace>::accessible) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= kHugeMin && kHugePage % sizeof(T) == 0) {
      const size_t pad = 2 * kHugePage / sizeof(T);
      View1<T> raw(Kokkos::view_alloc(name, Kokkos::WithoutInitializing), n + pad);
      const auto addr = reinterpret_cast<std::uintptr_t>(raw.data());
      const std::uintptr_t start = (addr + kHugePage - 1) / kHugePage * kHugePage;
      const size_t off = (start - addr) / sizeof(T);
      const std::uintptr_t end = (start + n * sizeof(T) + kHugePage - 1) / kHugePage * kHugePage;
      madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);  // advice only: failure is harmless
      return Kokkos::subview(raw, std::make_pair(off, off + n));
    }
#endif
  }
  return View1<T>(Kokkos::view_alloc(name, Kokkos::WithoutInitializing), n);
}

template <class T>
View1<T> to_device(const std::string& name, const std::vector<T>& h) {
  View1<T> d = field_uninit<T>(name, h.size());
  auto m = Kokkos::create_mirror_view(d);
  for (size_t i = 0; i < h.size(); ++i) m(i) = h[i];
  Kokkos::deep_copy(d, m);
  return d;
}
}  // namespace

template <class T>
View1<T> make_field(const std::string& name, size_t n, T init) {
  View1<T> v = field_uninit<T>(name, n);
  Kokkos::deep_copy(v, init);  // the first touch, in parallel
  return v;
}
template View1<Real> make_field<Real>(const std::string&, size_t, Real);
template View1<int> make_field<int>(const std::string&, size_t, int);

namespace {
// Every registry field of a state struct, at its initial value.
template <class S>
void allocate_fields(S& s, int num_nodes, int num_zones) {
  for_each_field(s, [&](const FieldInfo& fi, auto& v) {
    using T = typename std::decay_t<decltype(v)>::non_const_value_type;
    v = make_field<T>(fi.member, entity_extent(fi.entity, num_nodes, num_zones), static_cast<T>(fi.init));
  });
}
}  // namespace

std::vector<FieldInfo> field_table() {
  std::vector<FieldInfo> t;
  auto add = [&](const FieldInfo& fi, auto&) { t.push_back(fi); };
  NodeState n;
  CornerState c;
  ZoneState z;
  for_each_field(n, add);
  for_each_field(c, add);
  for_each_field(z, add);
  return t;
}

Mesh make_device_mesh(const HostMesh& hm) {
  Mesh m;
  m.num_nodes = m.num_owned_nodes = hm.num_nodes();
  m.num_zones = m.num_owned_zones = hm.num_zones();
  m.num_bodies = hm.num_bodies;
  if (static_cast<int>(hm.zone_nodes.size()) != 4 * m.num_zones)
    throw std::runtime_error("mesh: zone connectivity must have 4 nodes per zone");
  const int nn = m.num_nodes, nz = m.num_zones;
  if (static_cast<int>(hm.y.size()) != nn) throw std::runtime_error("mesh: x and y differ in length");
  allocate_fields(static_cast<NodeState&>(m), nn, nz);
  allocate_fields(static_cast<CornerState&>(m), nn, nz);
  // planar: a node accelerates with its own mass, and the rz-only fields hold nothing
  m.node_mass_a = m.node_mass;
  m.node_w = View1<Real>();
  m.node_rz_area = View1<int>();
  m.corner_psi = View1<Real>();
  m.corner_mass_a = View1<Real>();
  {
    auto hx = Kokkos::create_mirror_view(m.node_x);
    auto hy = Kokkos::create_mirror_view(m.node_y);
    for (int n = 0; n < nn; ++n) hx(n) = hm.x[n], hy(n) = hm.y[n];
    Kokkos::deep_copy(m.node_x, hx);
    Kokkos::deep_copy(m.node_y, hy);
  }
  m.node_body = to_device("node_body", hm.node_body.empty() ? std::vector<int>(nn, 0) : hm.node_body);

  m.zone_nodes = ZoneNodes(Kokkos::view_alloc("zone_nodes", Kokkos::WithoutInitializing), nz);
  auto hzn = Kokkos::create_mirror_view(m.zone_nodes);
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) {
      const int n = hm.zone_nodes[4 * z + k];
      if (n < 0 || n >= nn) throw std::runtime_error("mesh: zone refers to a node that does not exist");
      hzn(z, k) = n;
    }
  Kokkos::deep_copy(m.zone_nodes, hzn);
  m.zone_region = to_device("zone_region", hm.zone_region);
  m.zone_body = to_device("zone_body", hm.zone_body.empty() ? std::vector<int>(nz, 0) : hm.zone_body);

  // node -> corner CSR, corners in ascending order per node (deterministic sums)
  std::vector<int> count(nn + 1, 0);
  for (int c = 0; c < 4 * nz; ++c) ++count[hm.zone_nodes[c] + 1];
  for (int n = 0; n < nn; ++n) count[n + 1] += count[n];
  std::vector<int> list(4 * nz), fill(count.begin(), count.end() - 1);
  for (int c = 0; c < 4 * nz; ++c) list[fill[hm.zone_nodes[c]]++] = c;
  m.node_corner_offset = to_device("node_corner_offset", count);
  m.node_corner_list = to_device("node_corner_list", list);
  return m;
}

void make_rz_fields(Mesh& m) {
  m.node_mass_a = make_field<Real>("node_mass_a", m.num_nodes, 0.0);
  m.node_w = make_field<Real>("node_w", m.num_nodes, 0.0);
  m.node_rz_area = make_field<int>("node_rz_area", m.num_nodes, 0);
  m.corner_mass_a = make_field<Real>("corner_mass_a", 4 * static_cast<size_t>(m.num_zones), 0.0);
}

ZoneState make_zone_state(int nz) {
  ZoneState s;
  allocate_fields(s, 0, nz);
  return s;
}

}  // namespace crush
