// crush: the surface of every body, derived from connectivity alone. A segment is a zone edge
// that no other zone shares; it is oriented as its zone runs (counter-clockwise), so the body lies
// on its left and its outward normal is the tangent turned by -90 degrees: n = (t_y, -t_x) / |t|.
// Segments are numbered in zone order (so a body's segments are contiguous when its zones are);
// nodes reach their segments through a CSR, as they reach their corners. Contact searches these
// segments; boundary conditions name parts of them (drivers/setup/problem.hpp).
#pragma once
#include <string>

#include "mesh/mesh.hpp"

namespace crush {

struct Surface {
  int num_segments = 0;
  int num_boundary_nodes = 0;
  View1<int> seg_node0, seg_node1;          // start and end node (the body on the left)
  View1<int> seg_zone, seg_body;            // the zone the segment bounds, and its body
  View1<int> node_seg_offset;               // size num_nodes + 1: segments touching each node
  View1<int> node_seg_list;                 // segment ids, ascending per node
  View1<int> boundary_nodes;                // nodes on some segment, ascending
};

// The surface of every body of the topology (zero-length edges of degenerate quads are skipped).
Surface build_surface(const Topology& topo);

// Host check of a surface: every boundary node starts as many segments as end at it (each body's
// boundary is a set of closed loops). Returns "" or a description of the first defect.
std::string surface_defects(const Surface& s);

}  // namespace crush
