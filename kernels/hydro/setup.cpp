#include "hydro/setup.hpp"

#include "mesh/geometry.hpp"

namespace crush {

// (namespace scope, not internal linkage: it holds the CUDA build's device lambdas)
template <int G>
void zone_masses(const Mesh& mesh, const ZoneState& zs) {
  using Gm = Geometry<G>;
  const auto zn = mesh.zone_nodes;
  const auto nx = mesh.node_x, ny = mesh.node_y;
  const auto cm = mesh.corner_mass;
  const auto zm = zs.zone_mass, za = zs.zone_area, zr = zs.zone_rho;
  Kokkos::parallel_for(
      "crush::setup_zone_masses", RangePolicy(0, mesh.num_zones), KOKKOS_LAMBDA(const int z) {
        Quad q;
        for (int k = 0; k < 4; ++k) {
          q.x[k] = nx(zn(z, k));
          q.y[k] = ny(zn(z, k));
        }
        Real ac[4];
        Gm::corner_volumes(q, ac);
        const Real a = Gm::zone_volume(q);
        za(z) = a;
        zm(z) = zr(z) * a;
        for (int k = 0; k < 4; ++k) cm(4 * z + k) = zr(z) * ac[k];
      });
}

void initialize_masses(const Mesh& mesh, const ZoneState& zs, int geometry) {
  if (geometry == kRz) zone_masses<kRz>(mesh, zs);
  else zone_masses<kPlanar>(mesh, zs);
  const auto cm = mesh.corner_mass;
  const auto off = mesh.node_corner_offset, list = mesh.node_corner_list;
  const auto nm = mesh.node_mass;
  Kokkos::parallel_for(
      "crush::setup_node_masses", RangePolicy(0, mesh.num_nodes), KOKKOS_LAMBDA(const int n) {
        Real s = 0.0;
        for (int j = off(n); j < off(n + 1); ++j) s += cm(list(j));
        nm(n) = s;
      });
}

}  // namespace crush
