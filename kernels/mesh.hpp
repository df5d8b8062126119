// crush: the 2D unstructured quadrilateral mesh, structure of arrays in the default memory space.
// A zone has 4 nodes (counter-clockwise). Corner c = 4*z + k is the corner of zone z at its k-th
// node. Nodes gather their corners through a CSR (node_corner_offset / node_corner_list), so
// every node sum is deterministic and needs no atomics. Several bodies that share no nodes are
// just disjoint node sets; zone_body/node_body record which body each belongs to.
// Degenerate quads (one node repeated, e.g. the triangles at the centre of a polar mesh) are
// allowed: the repeated node then owns two corners of that zone.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "types.hpp"

namespace crush {

// Boundary condition kinds per node (see kernels/node_update.hpp).
enum NodeBc : int {
  kBcFree = 0,
  kBcSlide = 1,       // velocity normal to a plane is zero; node_bc_a = plane normal
  kBcFixed = 2,       // both components zero (e.g. two symmetry planes meet)
  kBcVelocity = 3,    // prescribed velocity; node_bc_a = (u, v)
};

struct Mesh {
  int num_nodes = 0;
  int num_zones = 0;
  int num_bodies = 1;

  // nodes
  View1<Real> node_x, node_y;  // position
  View1<Real> node_u, node_v;  // velocity
  View1<Real> node_ubar, node_vbar;  // step-averaged velocity (0.5 (u_0 + u))
  View1<Real> node_mass;
  View1<int> node_body;
  View1<int> node_bc;                  // NodeBc
  View1<Real> node_bc_ax, node_bc_ay;  // normal (slide) or velocity (prescribed)
  View1<int> node_corner_offset;       // size num_nodes + 1
  View1<int> node_corner_list;         // corner ids, sorted ascending per node

  // zones
  ZoneNodes zone_nodes;
  View1<int> zone_region;  // material / region id
  View1<int> zone_body;

  // corners (4 per zone)
  View1<Real> corner_mass;        // fixed sub-zonal mass, for hourglass control
  View1<Real> corner_fx, corner_fy;  // total corner force on the node, this step

  // named node sets (host-side lists, used at setup for BCs and gauges)
  std::map<std::string, std::vector<int>> node_sets;
  // a plane normal for node sets that lie on a plane (used by symmetry BCs)
  std::map<std::string, std::pair<Real, Real>> node_set_normal;
  // named boundary edge sets: pairs of node ids, oriented with the body on the left
  std::map<std::string, std::vector<std::pair<int, int>>> edge_sets;
};

// Host-side description of a mesh before it goes to the device: generators fill this.
struct HostMesh {
  std::vector<Real> x, y;
  std::vector<int> zone_nodes;  // 4 per zone
  std::vector<int> zone_region;
  std::vector<int> zone_body;
  std::vector<int> node_body;
  int num_bodies = 1;
  std::map<std::string, std::vector<int>> node_sets;
  std::map<std::string, std::pair<Real, Real>> node_set_normal;
  std::map<std::string, std::vector<std::pair<int, int>>> edge_sets;
  int num_nodes() const { return static_cast<int>(x.size()); }
  int num_zones() const { return static_cast<int>(zone_region.size()); }
};

// Allocate the device mesh and copy the host description (connectivity, coordinates,
// CSR). Velocities, masses and BCs start at zero/free.
Mesh make_device_mesh(const HostMesh& hm);

}  // namespace crush
