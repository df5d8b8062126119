// crush: building the device mesh from a host description (setup only, not in the cycle).
#include "mesh.hpp"

#include <stdexcept>

#include "hydro_state.hpp"

namespace crush {

namespace {
template <class T>
View1<T> to_device(const std::string& name, const std::vector<T>& h) {
  View1<T> d(Kokkos::view_alloc(name, Kokkos::WithoutInitializing), h.size());
  auto m = Kokkos::create_mirror_view(d);
  for (size_t i = 0; i < h.size(); ++i) m(i) = h[i];
  Kokkos::deep_copy(d, m);
  return d;
}
}  // namespace

Mesh make_device_mesh(const HostMesh& hm) {
  Mesh m;
  m.num_nodes = hm.num_nodes();
  m.num_zones = hm.num_zones();
  m.num_bodies = hm.num_bodies;
  if (static_cast<int>(hm.zone_nodes.size()) != 4 * m.num_zones)
    throw std::runtime_error("mesh: zone connectivity must have 4 nodes per zone");
  const int nn = m.num_nodes, nz = m.num_zones;
  m.node_x = to_device("node_x", hm.x);
  m.node_y = to_device("node_y", hm.y);
  m.node_u = View1<Real>("node_u", nn);
  m.node_v = View1<Real>("node_v", nn);
  m.node_ubar = View1<Real>("node_ubar", nn);
  m.node_vbar = View1<Real>("node_vbar", nn);
  m.node_mass = View1<Real>("node_mass", nn);
  m.node_body = to_device("node_body", hm.node_body.empty() ? std::vector<int>(nn, 0) : hm.node_body);
  m.node_bc = View1<int>("node_bc", nn);
  m.node_bc_ax = View1<Real>("node_bc_ax", nn);
  m.node_bc_ay = View1<Real>("node_bc_ay", nn);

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

  m.corner_mass = View1<Real>("corner_mass", 4 * nz);
  m.corner_fx = View1<Real>("corner_fx", 4 * nz);
  m.corner_fy = View1<Real>("corner_fy", 4 * nz);
  m.node_sets = hm.node_sets;
  m.node_set_normal = hm.node_set_normal;
  m.edge_sets = hm.edge_sets;
  return m;
}

ZoneState make_zone_state(int nz) {
  ZoneState s;
  s.zone_mat = View1<int>("zone_mat", nz);
  s.zone_mass = View1<Real>("zone_mass", nz);
  s.zone_area = View1<Real>("zone_area", nz);
  s.zone_rho = View1<Real>("zone_rho", nz);
  s.zone_e = View1<Real>("zone_e", nz);
  s.zone_p = View1<Real>("zone_p", nz);
  s.zone_cs = View1<Real>("zone_cs", nz);
  s.zone_dpdrho = View1<Real>("zone_dpdrho", nz);
  s.zone_q = View1<Real>("zone_q", nz);
  s.zone_du = View1<Real>("zone_du", nz);
  s.zone_chi = View1<Real>("zone_chi", nz);
  Kokkos::deep_copy(s.zone_chi, 1.0);
  s.zone_iters = View1<int>("zone_iters", nz);
  s.zone_iters_max = View1<int>("zone_iters_max", nz);
  s.zone_sxx = View1<Real>("zone_sxx", nz);
  s.zone_syy = View1<Real>("zone_syy", nz);
  s.zone_sxy = View1<Real>("zone_sxy", nz);
  s.zone_eps_p = View1<Real>("zone_eps_p", nz);
  s.zone_wp = View1<Real>("zone_wp", nz);
  return s;
}

}  // namespace crush
