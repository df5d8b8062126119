// crush: where a run looks besides its gauges -- the tracer histories a deck asks for (`histories`)
// and the specimens of a layered grain bed (a packed layer between two solid layers).
#pragma once
#include "setup/problem.hpp"

namespace crush {

// The deck's `histories`: each point to the zone that holds it (a node field: that zone's node
// nearest it). A line's points that fall in no zone (a pore of a grain bed) are left out and counted
// in the note; a single point outside the mesh is an error naming its key.
void place_tracers(const DeckNode& root, Problem& P, const HostMesh& hm);

// mesh.layers: every packed layer with a rectangle layer on each side is a specimen.
void find_specimens(const DeckNode& root, Problem& P, const HostMesh& hm);

// (px, py) at most tol to the right of every edge of zone z (counter-clockwise; a repeated node's
// zero edge skipped): inside or on the zone.
bool point_in_quad(const HostMesh& hm, int z, double px, double py, double tol);

// The zone of hm holding (x, y) (-1: none; the first in zone order); tol as a fraction of the
// zone's longest edge.
int zone_holding(const HostMesh& hm, double x, double y, double tol = 1e-9);

// The node of zone z nearest (x, y) (the first of equals, in the zone's order).
int nearest_corner(const HostMesh& hm, int z, double x, double y);

}  // namespace crush
