// crush: mesh generators (host side). Regions are given by name; the caller maps them to ids.
#pragma once
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace crush {

struct BlockSpec {
  std::string name;
  int region = 0;
  double length = 1.0;
  int nx = 1;
  int body = 0;
  // bands: zones whose centre lies above y_min take that region instead (the last band that
  // applies wins): e.g. an rz cell's wall around the specimen
  std::vector<std::pair<double, int>> bands;
};

// Blocks stacked along x from x0, all of height `height` with ny zones across it. Neighbouring
// blocks of the same body share their interface column of nodes; a change of body duplicates it.
// Node sets: xmin, xmax, ymin, ymax, <block>.xmin, <block>.xmax. Zones are numbered row by row
// (x fastest) so zone loops are contiguous along the strip.
// `skew` > 0 applies the Saltzman perturbation to interior nodes.
HostMesh generate_blocks(const std::vector<BlockSpec>& blocks, double height, int ny, double x0,
                         double y0, double skew);

// Polar mesh about the origin: nr zones along the radius, ntheta along the angle (degrees, from +x).
// The innermost ring is made of degenerate quads whose first and last node is the origin.
// Node sets: theta_min, theta_max (with their plane normals), outer, origin.
// r_inner > 0: an annular sector (node set "inner" too) instead of a pie to the origin
HostMesh generate_polar(double radius, int nr, int ntheta, double angle_deg, int region, double r_inner = 0.0);

}  // namespace crush
