// crush: a run over several processes (MPI ranks): this rank's part of the problem, the exchange
// of its ghost nodes every cycle, and the gathers that give rank 0 the one-process state for every
// output. Every rank builds the whole problem from the deck (the same bits on every rank), cuts
// out its part (partition.hpp: its zones, the nodes it owns and one layer of ghosts, all in
// ascending global id, so every gather through the corner CSR adds in the one-process order),
// and steps only that. The ghosts' zones step as their owner's do, from the same node state; the
// ghost nodes' forces (in rz also their accelerating mass and work weight), which a rank cannot
// gather whole, come from their owners each cycle (HaloExchange, the last node-force
// contributor). Rank 0 keeps the whole problem for the outputs: before each output the ranks'
// owned state is gathered into it, so gauges.csv, final_zones.csv, dt_history.csv, the snapshots,
// the checkpoints and summary.json are written from the same state as a one-process run's.
#pragma once
#include <string>
#include <vector>

#include "hydro/integrator.hpp"
#include "setup/partition.hpp"
#include "setup/problem.hpp"

namespace crush {

struct Domain {
  RankMesh part;          // this rank's zones and nodes (global ids) and its exchange lists
  bool rz = false;
  std::vector<int> owned_nodes, owned_zones;  // local ids of what this rank owns
  std::vector<int> gauge_nodes;               // local ids of the gauge nodes it owns (their global ids below)
  std::vector<std::int64_t> gauge_gids;
};

// Why a deck cannot run over ranks yet ("" if it can): the parts that are not distributed.
std::string distributed_unsupported(const Problem& G);

// This rank's domain (the partition of G over comm::size() ranks) and its part of the problem.
Domain make_domain(const Problem& G);
Problem local_problem(const Problem& G, const Domain& d);

// The last node-force contributor over ranks: each ghost node's force (rz: and its accelerating
// mass and work weight) replaced by its owner's, so it advances as its owner advances it.
class HaloExchange : public NodeForceContributor {
 public:
  explicit HaloExchange(const Domain& d) : d_(d) {}
  const char* name() const override { return "halo"; }
  bool adds_forces() const override { return true; }
  void apply(const Mesh& mesh, const ZoneState& zs, Real dt) override;
  // what it cost this rank: doubles received, messages (sent and received), steps, wall seconds
  long long values_received() const { return values_; }
  long long messages() const { return messages_; }
  long long steps() const { return steps_; }
  double seconds() const { return seconds_; }

 private:
  const Domain& d_;
  long long values_ = 0, messages_ = 0, steps_ = 0;
  double seconds_ = 0.0;
};

// The step's vote over ranks: each rank's (dt, cause, id; the zone id local) made global, then the
// smallest dt, ties to the lower global id (the one-process rule), on every rank.
DtVote global_vote(const DtVote& local, const Domain& d);

// Gathers into rank 0's whole problem G (every rank calls them): all node, corner and zone state
// of the owned entities; or only the gauge nodes' velocities.
void gather_state(const Problem& L, const Domain& d, Problem& G);
void gather_gauge_nodes(const Problem& L, const Domain& d, Problem& G);

}  // namespace crush
