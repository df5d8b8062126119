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
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "contact/contact.hpp"
#include "hydro/integrator.hpp"
#include "setup/partition.hpp"
#include "setup/problem.hpp"

namespace crush {

struct Domain {
  RankMesh part;          // this rank's zones and nodes (global ids) and its exchange lists
  std::vector<int> node_rank;  // every node of the whole problem: the rank that owns it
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

// The partition's second balance (partition_mesh): with contact, each zone's surface segments (the
// contact's work goes with them, the hydro's with the zones); without contact, none.
std::vector<double> partition_segments(const Problem& G);
// The partition of G over `ranks` ranks, as a run would make it (crush check --ranks prints it).
Partition partition_of(const Problem& G, int ranks);

// The pieces a rank holds the contact's surfaces by (DividedContact): per segment of G's surface,
// its piece: a body of at most 64 segments (a grain) whole; a larger one (a plate, a continuum
// strip) cut by a grid of 8 of its mean segments, from where it starts, so a rank holds the part
// of a plate near its own nodes, not the whole plate.
std::vector<int> surface_pieces(const Problem& G, int& npieces);
// A piece's box as maxima (-xmin, xmax, -ymin, ymax), with its piece id.
using PieceBox = std::pair<int, std::array<double, 4>>;
// The pieces within h of the parts (the pieces with a node on a rank, each with that part's box),
// the parts' own included: box holds every piece's (4 a piece, as maxima; -1e300: no node).
std::vector<char> pieces_within(const std::vector<double>& box, const std::vector<PieceBox>& part, double h,
                                double lmax);
// The distances the held surfaces are chosen by, from the reach of the last search (or the one
// about to run), the capture distance and the longest segment: the reach the choice covers (1.5x
// that, at least 1.5 capture distances; checked after every search), what must be held (two such
// reaches and two segments: a slave whose pair touches an owned node, that slave's candidates, and
// the segments beside them that the projection reads), and what is held (two segments more, so the
// choice is made anew only when a piece needed comes from beyond them).
struct HeldReach {
  Real reach = 0.0, need = 0.0, hold = 0.0;
};
HeldReach held_reach(Real reach, Real capture, Real lmax);
// What the divided contact would hold on each rank of partition p at t = 0 (crush check --ranks):
// the boundary nodes of the pieces it chooses at its first search, and of those the ones other
// ranks own. Empty without contact.
struct ContactHold {
  std::vector<long long> held, others;
};
ContactHold estimate_contact_hold(const Problem& G, const Partition& p);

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
  double seconds_ = 0.0, choose_seconds_ = 0.0, outside_seconds_ = 0.0;
};

// Contact over ranks, divided: each rank computes the pairs near its own bodies. At each search
// that falls due it holds the pieces of surface (a grain whole, a plate in pieces) within two
// reaches and two segments of the pieces on its own rank (their boxes from every rank, so the choice
// follows the motion): the slaves whose pairs touch a node it owns then have all their candidates,
// and so its owned nodes' pairs are the one-process run's. The held nodes that other ranks own get
// their state from their owners each cycle (position, velocity, the whole node force, the
// accelerating mass; rz its work weight) and their impulse sums after every sweep
// (ContactRanks::from_owners): one exchange a sweep with each rank it shares surfaces with, the
// impulses' and the rebound's. The step's decisions (search, sweep, stop), its statistics and its
// dt vote count each pair on the rank that owns its slave; the contact work is summed on rank 0
// from the owners' per-node terms in the one-process order. So gauges, zones and dt are the
// one-process bits on any rank count. A reach wider than the held surfaces cover stops the run
// with exit 3 and a message (it never silently differs).
class DividedContact : public NodeForceContributor, public ContactRanks {
 public:
  DividedContact(const Domain& d, Problem& G, std::unique_ptr<Contact> contact);
  const char* name() const override { return c_->name(); }
  bool adds_forces() const override { return true; }
  void apply(const Mesh& mesh, const ZoneState& zs, Real dt) override;
  void after_advance(const Mesh& mesh, Real dt) override;
  DtVote dt_vote() const override { return c_->dt_vote(); }  // this rank's pairs (the run takes the global one)
  std::string failure() const override { return failure_.empty() ? c_->failure() : failure_; }
  Real energy_in() const override { return work_; }  // the whole run's on rank 0 (which writes it), else 0
  Contact* inner() const { return c_.get(); }
  // ContactRanks
  void max(std::vector<double>& v) override;
  long long sum(long long v) override;
  void from_owners(const std::vector<View1<Real>>& fields) override;
  // what it cost this rank: the boundary nodes it holds and of those the ones others own, the
  // bodies held, the surface choices made, doubles received, messages, exchanges, wall seconds
  int held_nodes() const { return static_cast<int>(bnodes_.size()); }
  int held_ghosts() const { return ghosts_; }
  int held_bodies() const { return held_count_; }
  long long choices() const { return choices_; }
  long long values_received() const { return values_; }
  long long messages() const { return messages_; }
  long long exchanges() const { return exchanges_; }
  double seconds() const { return seconds_; }
  // wall seconds choosing the surfaces, and moving state between the rank's mesh and G around the
  // contact (its exchanges included)
  double choose_seconds() const { return choose_seconds_; }
  double outside_seconds() const { return outside_seconds_; }

 private:
  void choose_surfaces(const Mesh& mesh, Real dt);
  void bind_held();
  void to_whole(const std::vector<View1<Real>>& local, const std::vector<View1<Real>>& whole) const;
  void to_local(const std::vector<View1<Real>>& whole, const std::vector<View1<Real>>& local) const;
  // per held boundary node b, fields indexed by at(b): the owners' values into the ghosts
  template <class At>
  void exchange(const std::vector<View1<Real>>& fields, const At& at);
  const Domain& d_;
  Problem& G_;
  std::unique_ptr<Contact> c_;
  int me_ = 0;
  std::vector<int> seg0_, seg1_, seg_body_, seg_zone_;  // the whole surface, host
  std::vector<int> local_of_;        // node of G -> its local id on this rank (-1: none)
  std::vector<int> owned_bnodes_;    // this rank's owned boundary nodes (ids of G)
  std::vector<int> place_;           // rank 0: every rank's, rank after rank: its place in the whole boundary
  std::vector<int> piece_of_;        // per segment of the whole surface: its piece (a grain, or part of a plate)
  std::vector<char> held_;           // per piece: its surface held here
  int held_count_ = 0, ghosts_ = 0;
  Real held_reach_ = 0.0;            // the reach the held surfaces are known to cover
  std::vector<int> bnodes_;          // the bound surface's boundary nodes (ids of G, ascending)
  std::vector<int> owned_b_;         // owned_bnodes_' indices in it
  std::vector<int> peers_;
  std::vector<std::vector<int>> send_, recv_;  // per peer: boundary indices, in ascending node id
  std::vector<std::vector<double>> send_buf_, recv_buf_;
  std::array<std::vector<double>, 4> work_buf_;  // rank 0: the work's terms in the whole boundary's order
  Real work_ = 0.0;
  std::string failure_;
  long long choices_ = 0, values_ = 0, messages_ = 0, exchanges_ = 0;
  double seconds_ = 0.0, choose_seconds_ = 0.0, outside_seconds_ = 0.0;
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
