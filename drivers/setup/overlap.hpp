// crush: a geometric check that no body's node lies inside another body's zone -- independent of
// the contact kernel (host code, its own bucket grid over zone centres). Used at setup (a deck whose
// bodies overlap is refused) and at every snapshot of a contact run (summary.json "overlap").
#pragma once
#include <vector>

namespace crush {

struct OverlapReport {
  int nodes_inside = 0;    // nodes strictly inside a zone of another body
  double max_depth = 0.0;  // cm: the deepest such node's distance to that body's surface
  int worst_node = -1, worst_zone = -1;
  // zone centres strictly inside a zone of another body: what nodes alone miss -- a body laid over
  // another (every node on the other's nodes or edges), two bars crossing, grains wrapped around
  // each other's corners
  int centres_inside = 0;
  int worst_centre_zone = -1, centre_in_zone = -1;
  long long zone_tests = 0;  // point-in-zone tests done: the work, linear in the mesh whatever its zone sizes
};

// x, y: node coordinates; zn: 4 nodes per zone (counter-clockwise); zone_body / node_body: body ids.
// A node at most `tol` inside counts as touching, not overlapping.
OverlapReport measure_overlap(const std::vector<double>& x, const std::vector<double>& y, const std::vector<int>& zn,
                              const std::vector<int>& zone_body, const std::vector<int>& node_body, double tol);

}  // namespace crush
