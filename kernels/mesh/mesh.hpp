// crush: the 2D unstructured quadrilateral mesh, structure of arrays in the default memory space,
// split in two: the Topology (what connects to what, fixed after setup) and the node and corner
// state (what the cycle advances; fields.hpp declares each field once).
// A zone has 4 nodes (counter-clockwise). Corner c = 4*z + k is the corner of zone z at its k-th
// node. Nodes gather their corners through a CSR (node_corner_offset / node_corner_list), so
// every node sum is deterministic and needs no atomics. Several bodies that share no nodes are
// just disjoint node sets; zone_body/node_body record which body each belongs to.
// Degenerate quads (one node repeated, e.g. the triangles at the centre of a polar mesh) are
// allowed: the repeated node then owns two corners of that zone.
// Device-copyable (Views and sizes only): a kernel functor may hold a Mesh by value. The host-side
// named node sets and surface parts live with the problem (drivers/setup/problem.hpp).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mesh/fields.hpp"

namespace crush {

// Boundary condition kinds per node (see kernels/hydro/node_update.cpp).
enum NodeBc : int {
  kBcFree = 0,
  kBcSlide = 1,       // velocity normal to a plane is zero; node_bc_a = plane normal
  kBcFixed = 2,       // both components zero (e.g. two symmetry planes meet)
  kBcVelocity = 3,    // prescribed velocity; node_bc_a = (u, v)
};

// A 64-bit global id: zone and node locations in dt votes and reports never overflow (10^9 zones
// and more). Global id = gid offset + local index; a partition (MPI, later) gives each rank the
// offset of its owned entities, which come first (ghosts after num_owned_*).
using Gid = std::int64_t;

struct Topology {
  int num_nodes = 0;
  int num_zones = 0;
  int num_bodies = 1;
  int num_owned_nodes = 0;  // = num_nodes until there are ghosts
  int num_owned_zones = 0;  // = num_zones until there are ghosts
  Gid node_gid_offset = 0, zone_gid_offset = 0;

  ZoneNodes zone_nodes;                // zone -> 4 node ids, counter-clockwise
  View1<int> zone_region;              // region id
  View1<int> zone_body;                // body id; a body's zones are contiguous for assembled pieces
  View1<int> node_body;
  View1<int> node_corner_offset;       // size num_nodes + 1
  View1<int> node_corner_list;         // corner ids, sorted ascending per node
  // the edge viscosity's limiter (edge_limiter.hpp; empty without it): per zone edge k, the node
  // continuing it beyond node k+1 and the node before node k (-1: none)
  ZoneNodes zone_edge_beyond, zone_edge_before;

  KOKKOS_INLINE_FUNCTION Gid zone_gid(int z) const { return zone_gid_offset + z; }
  KOKKOS_INLINE_FUNCTION Gid node_gid(int n) const { return node_gid_offset + n; }
};

struct NodeState {
  CRUSH_NODE_FIELDS(CRUSH_FIELD_MEMBER)
};
struct CornerState {
  CRUSH_CORNER_FIELDS(CRUSH_FIELD_MEMBER)
};

template <class F>
void for_each_field(NodeState& s, F&& f) {
  CRUSH_NODE_FIELDS(CRUSH_FIELD_VISIT_ONE)
}
template <class F>
void for_each_field(CornerState& s, F&& f) {
  CRUSH_CORNER_FIELDS(CRUSH_FIELD_VISIT_ONE)
}

// The mesh the cycle works on: its topology and its node and corner state, reached by field name
// (mesh.node_x, mesh.zone_nodes); functions that need only one part take that part.
struct Mesh : Topology, NodeState, CornerState {};

// Host-side description of a mesh before it goes to the device: generators and the assembler
// (drivers/setup/assembler.hpp) fill this.
struct HostMesh {
  std::vector<Real> x, y;
  std::vector<int> zone_nodes;  // 4 per zone
  std::vector<int> zone_region;
  std::vector<int> zone_body;
  std::vector<int> node_body;
  int num_bodies = 1;
  std::map<std::string, std::vector<int>> node_sets;
  // a plane normal for node sets that lie on a plane (used by symmetry BCs), exact from the generator
  std::map<std::string, std::pair<Real, Real>> node_set_normal;
  // bodies by name (a block's name, an assembly piece's name for all its copies, <piece>[i])
  std::map<std::string, std::vector<int>> body_names;
  int num_nodes() const { return static_cast<int>(x.size()); }
  int num_zones() const { return static_cast<int>(zone_region.size()); }
};

// Allocate the device mesh and copy the host description (connectivity, coordinates,
// CSR). The node and corner state is allocated from the field registry at its initial values.
// The mesh is set up for planar geometry (node_mass_a is node_mass itself); make_rz_fields gives
// it the fields of the area-weighted RZ momentum (node_mass_a, node_w, corner_mass_a).
Mesh make_device_mesh(const HostMesh& hm);
void make_rz_fields(Mesh& m);

// A registry field allocated (first touch in parallel) and set to `init`: zone and node state,
// and the per-field setup of any later state struct.
template <class T>
View1<T> make_field(const std::string& name, size_t n, T init);

}  // namespace crush
