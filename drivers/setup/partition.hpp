// crush: the domain decomposition of a mesh over ranks -- a setup step, deterministic (the same mesh
// and rank count always give the same partition). Whole bodies are balanced by zone count where
// there are many of them (grains are never split); a body larger than an eighth of a rank's share
// (a plate, a continuum strip, a polar mesh) is cut through its zones. Both at once, by recursive
// coordinate bisection of weighted points: a small body's centre weighted by its zones, and each
// zone of a large body on its own, so a cut falls between grains or anywhere inside a plate. Why RCB rather than Scotch or METIS: the bodies of a contact problem are
// not connected (a graph partitioner sees 620 separate graphs), what couples them is geometric
// (contact within the capture distance), a whole-body item is natural to RCB, and RCB's cuts are
// reproducible to the bit from coordinates alone, with no library's seed or version in the way.
// Each rank then holds its zones, the nodes it owns (a node belongs to the lowest rank among its
// zones) and one layer of ghosts: the zones of other ranks that touch a node it owns, so every
// owned node gathers all its corners on its own rank, and those zones' nodes.
#pragma once
#include <string>
#include <vector>

namespace crush {

struct RankShare {
  long long zones = 0, nodes = 0;              // owned
  long long ghost_zones = 0, ghost_nodes = 0;  // the one layer it receives
  int bodies = 0;                              // bodies with a zone on this rank
  double segments = 0.0;                       // surface segments of its zones (with contact)
  int neighbours = 0;  // ranks it exchanges with: those owning a node it holds, or holding one it owns
};

struct Partition {
  int ranks = 1;
  std::vector<int> zone_rank;  // per zone: its rank
  std::vector<int> node_rank;  // per node: its owner (the lowest rank among its zones)
  std::vector<RankShare> share;
  double imbalance = 1.0;      // the most zones on a rank over the mean
  double contact_imbalance = 1.0;  // the most surface segments on a rank over the mean (with contact)
  bool contact = false;
  int split_bodies = 0;        // bodies whose zones are on more than one rank
};

// x, y: node coordinates; zone_nodes: 4 per zone; zone_body: per zone, in [0, num_bodies); layers:
// the ghost layers the statistics count (rank_meshes); zone_segments: with contact, each zone's
// surface segments, the contact's work, balanced beside the zones (empty: the zones alone).
Partition partition_mesh(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<int>& zone_nodes, const std::vector<int>& zone_body, int num_bodies,
                         int ranks, int layers = 1, const std::vector<double>& zone_segments = {});

// One rank's part of the mesh and its exchange. Its zones and nodes are kept in ascending global id,
// so any per-node list built in zone order (the corner CSR the node forces gather through) is in
// the one-process run's order; flags say which it owns. The exchange, per peer rank: the owned
// nodes it sends and the ghost nodes it receives, both as local ids in ascending global id, so a
// sender's list and its receiver's are the same nodes in the same order.
struct RankMesh {
  int rank = 0;
  std::vector<int> zones, nodes;            // global ids, ascending
  std::vector<char> zone_owned, node_owned;
  std::vector<int> zone_nodes;              // 4 per local zone: local node ids
  std::vector<int> peers;                   // ranks it exchanges with, ascending
  std::vector<std::vector<int>> send, recv;  // per peer: local node ids
};
// `layers` of ghost zones (2 for the edge viscosity, whose limiter reads the nodes beyond a zone's
// edges: every zone that acts on an owned node then has those nodes too).
std::vector<RankMesh> rank_meshes(const Partition& p, const std::vector<int>& zone_nodes, int layers = 1);

// What one exchange a cycle of the ghost nodes costs a rank: bytes received, and messages (one
// from each neighbour). A ghost node receives its owner's force, 2 doubles (drivers/run/domain.hpp;
// in rz 4: also its accelerating mass and work weight).
constexpr int kHaloBytesPerNode = 16;

// The partition as `crush check --ranks N` prints it: a line per rank, then the totals.
std::string partition_table(const Partition& p);

}  // namespace crush
