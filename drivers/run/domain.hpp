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
#include <cstdint>
#include <memory>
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
  std::vector<std::int64_t> gauge_gids_all;   // rank 0: every rank's, rank after rank (the gather's order)
};

// Why a deck cannot run over ranks yet ("" if it can): the parts that are not distributed.
std::string distributed_unsupported(const Problem& G);

// The ghost layers a run of G needs: 2 with the edge viscosity (its limiter reads the nodes beyond
// each edge), else 1.
int ghost_layers(const Problem& G);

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

// Contact over ranks, replicated: every rank holds the whole problem's boundary nodes in G and runs
// the one contact (the same deterministic code on the same data: the same bits on every rank, and
// the one-process run's). Before the contact each rank's owned boundary nodes' state (position,
// velocity, the node force whole, the accelerating mass; rz its work weight) is gathered into
// every rank's G; after it each rank takes the forces of its local boundary nodes back. After the
// advance the same for the velocities the rebound reads and changes. Two exchanges a cycle,
// whatever the sweeps; the contact's own work is not divided over ranks (that is next: each rank
// the pairs of its slave nodes).
class ReplicatedContact : public NodeForceContributor {
 public:
  ReplicatedContact(const Domain& d, Problem& G, std::unique_ptr<NodeForceContributor> contact);
  const char* name() const override { return c_->name(); }
  bool adds_forces() const override { return true; }
  void apply(const Mesh& mesh, const ZoneState& zs, Real dt) override;
  void after_advance(const Mesh& mesh, Real dt) override;
  DtVote dt_vote() const override { return c_->dt_vote(); }
  std::string failure() const override { return c_->failure(); }
  Real energy_in() const override { return c_->energy_in(); }  // the same on every rank: not summed
  NodeForceContributor* inner() const { return c_.get(); }

 private:
  const Domain& d_;
  Problem& G_;
  std::unique_ptr<NodeForceContributor> c_;
  std::vector<int> owned_local_;        // this rank's owned boundary nodes (local ids) ...
  std::vector<std::int64_t> owned_gid_;  // ... and their global ids
  std::vector<int> local_, global_;     // every boundary node it holds: local id, global id
  std::vector<std::int64_t> all_gid_;   // every rank's owned boundary nodes, rank after rank
};

// A work over ranks in the one-process order: `terms` per node of a contributor's list (`nodes`,
// local ids; only those this rank owns count), `global` the one-process run's list (global ids,
// ascending): every rank's owned terms placed at their one-process index and summed as OrderedSum
// sums them (blocks of 256 in order, then the blocks in order), the same bits on any rank count.
double one_process_sum(const View1<Real>& terms, const View1<int>& nodes, const Domain& d,
                       const std::vector<Gid>& global);

// The step's vote over ranks: each rank's (dt, cause, id; the zone id local) made global, then the
// smallest dt, ties to the lower global id (the one-process rule), on every rank.
DtVote global_vote(const DtVote& local, const Domain& d);

// Gathers into rank 0's whole problem G (every rank calls them): all node, corner and zone state
// of the owned entities; or only the gauge nodes' velocities.
void gather_state(const Problem& L, const Domain& d, Problem& G);
// only the named fields (member names, fields.hpp): what one output reads, e.g. the specimen
// porosity's zone areas and node positions
void gather_fields(const Problem& L, const Domain& d, Problem& G, const std::vector<std::string>& members);
void gather_gauge_nodes(const Problem& L, const Domain& d, Problem& G);

}  // namespace crush
