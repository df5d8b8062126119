// crush: the mesh a deck describes -- its generators (mesh.blocks, mesh.polar, mesh.assembly,
// mesh.layers), the files they read (placements, packings) and the packing cache, all through the
// assembler (assembler.hpp). Host code, setup only.
#pragma once
#include <string>

#include "deck/deck.hpp"
#include "mesh/mesh.hpp"
#include "setup/problem.hpp"

namespace crush {

// The index of the region a deck key names (a DeckError naming the key if it is unknown).
int region_index(const Problem& P, const DeckNode& n, const std::string& key);

// A file a deck names: relative paths are relative to the deck's folder (decks read from text: the
// working directory).
std::string deck_relative(const std::string& path, const std::string& deck_file);

// The host mesh of the deck's `mesh` section. Needs P's regions and materials (read before).
HostMesh build_host_mesh(const DeckNode& root, const Problem& P, const std::string& deck_file);

}  // namespace crush
