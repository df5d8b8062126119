// crush: the mesh assembler. Generators return pieces (host meshes of one or more bodies, in their
// own coordinates); the assembler places copies of each piece (translated, rotated), merges them
// and renumbers: nodes, zones and bodies piece after piece and copy after copy, each copy's zones
// and nodes contiguous and in the generator's own order (rows of a strip, rings of a pie), so the
// zone loops stay local and the SIMD consecutive-node path still applies. Bodies share no nodes.
#pragma once
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace crush {

struct Placement {
  double x = 0.0, y = 0.0;  // where the piece's origin goes
  double angle_deg = 0.0;   // rotation about the piece's origin, counter-clockwise
};

struct Piece {
  std::string name;
  HostMesh mesh;                   // the piece in its own coordinates (its regions already set)
  std::vector<Placement> at;       // one copy per placement
  // node set names: true keeps the generator's names (a deck's only piece: mesh.blocks,
  // mesh.polar); false prefixes "<name>." (one copy) or "<name>[i]." (copy i of several)
  bool keep_names = false;
};

HostMesh assemble(const std::vector<Piece>& pieces);

}  // namespace crush
