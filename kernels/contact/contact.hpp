// crush: frictionless node-to-segment contact between bodies, a node-force contributor.
//
// Search (contact_search.cpp): every `search_every` cycles -- and at once whenever a boundary node's
// predicted position has moved more than half the search margin since the last search (a Verlet
// skin: no pair can then have closed more than the margin, so no contact is ever missed, whatever
// the accelerations) -- the surface segments are binned on a
// uniform grid whose cell is one longest segment plus the search margin (never a fraction of the
// domain), by a sort of (cell, segment) keys and a scan; each boundary node (every one a slave)
// collects the segments of other bodies within the capture distance plus the margin in its 3 x 3
// cells, into `max_candidates` fixed slots (more is a failure that stops the run, never a dropped
// contact), then compacted (a scan) so that the enforcement streams only real candidates. No
// atomics: the order of everything is the sort's.
//
// Enforcement (contact.cpp), every cycle after the node forces are gathered: each node's end-of-step
// position is predicted from its force (node_advance.hpp); per slave and master body the nearest
// candidate segment is projected (closest point on the segment, or its vertex, inside or outside by
// the vertex's angle, project_on_segment); a normal impulse P >= 0 per pair closes the predicted gap down to
// min(gap at the step start + recovery_speed dt, 0) -- a pair never pushes apart what was already
// apart, and never pulls (tension releases). With recovery_speed > 0 an overlap the Jacobi sweeps
// left behind is taken out at that speed (a speed, not a fraction: a fraction per step would fling
// nodes out of a deep overlap at its depth over dt), so it cannot ratchet up over thousands of
// cycles in a dense pack; the work that does (positive, small) is in the contact work. Pairs are coupled by a fixed number of sweeps (every
// pair from the same iterate, sums per node through a sorted CSR), so the result is the same on any
// number of threads: accelerated (FISTA on each pair's Gershgorin row sum, the default) or relaxed
// Jacobi (contact.solver). The impulse enters as node forces 2P/dt n (u changes by 2P/m, the positions'
// ubar by P/m), equal and opposite with the segment's shape weights (1 - xi, xi): linear momentum
// exactly, and the compatible energy identity still holds, so the work the contact does,
// dt sum F.ubar, is exact; it is -P g0 per pair, never positive.
//
// After the advance, a pair that pushed has its separating normal end velocity taken out by a
// velocity-only impulse (at most 2P, so still net compressive): without it u = 2 ubar - u_0 reverses
// the approach every step (a node-level ping-pong). The kinetic energy it removes is dissipation and
// counted in the contact work (summary.json), which is never positive.
//
// Every boundary node is a slave and every segment a master (symmetric two-pass), which a patch test
// needs -- but the nodes of a rigid body (every node fixed, e.g. a side wall) are never slaves, so a
// frictionless wall pushes only along its own normal; the Jacobi relaxation (default 0.5) splits a contact found from both sides between them.
#pragma once
#include "core/ordered_sum.hpp"
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "hydro/integrator.hpp"
#include "mesh/surface.hpp"

namespace crush {

// The shortest segment of the surfaces in the mesh's present configuration.
Real shortest_surface_segment(const Mesh& mesh, const Surface& s);

// How contact is enforced (contact.method): kinematic impulses on the predicted positions, iterated
// by relaxed Jacobi sweeps with a rebound pass; or a one-pass penalty (a damped spring per pair no
// stiffer than the master zone, computed from the start-of-step state).
enum ContactMethod : int { kContactKinematic = 0, kContactPenalty = 1 };
// How the kinematic method's sweeps iterate (contact.solver): relaxed Jacobi (each pair's own
// inverse mass, the relaxation factor), or accelerated (FISTA: projected Jacobi steps scaled by each
// pair's Gershgorin row sum, with Nesterov's momentum between sweeps; docs/contact.md).
enum ContactSolver : int { kSweepJacobi = 0, kSweepAccelerated = 1 };

struct ContactParams {
  // cm: pairs within this distance are candidates; 0 = 0.5 x the shortest segment of the mesh the
  // Contact is built on. A run resolves it from the mesh at t = 0 (drivers/setup/problem.cpp), so a restart,
  // built on a deformed mesh, captures at the same distance (it did not: a restart late in a dense
  // packing selected other pairs)
  Real capture = 0.0;
  int search_every = 4;     // cycles between searches (the margin covers the motion in between)
  int iterations = 8;       // sweeps per cycle (the impulses', and the rebound's), at most
  Real sweep_tolerance = 0.0;  // sweeps stop once every pair is within this x capture of its target (0: never early)
  Real rebound_tolerance = 1.0e-3;  // the rebound's sweeps likewise (its residual normal velocity x dt; 0: never early)
  Real relaxation = 0.5;    // Jacobi relaxation factor
  Real recovery_speed = 0.0;  // cm/us: how fast an overlap left at a step's start is taken out
  int max_candidates = 8;   // candidate segments per node
  Real dt_fraction = 0.25;  // dt vote: closing speed * dt <= dt_fraction * segment length
  int method = kContactKinematic;
  int solver = kSweepAccelerated;  // kinematic: how the sweeps iterate (ContactSolver)
  Real penalty_scale = 1.0;    // penalty: K = scale * rho c^2 * L^2 / A of the master zone (x r in rz)
  Real penalty_damping = 0.5;  // penalty: the normal damping as a fraction of critical, 2 zeta sqrt(K m)
  Real penalty_dt_bound = 1.5;  // penalty: K <= (bound / (courant tau))^2 / W: sqrt(K W) dt <= bound (stable below 2)
  Real courant = 0.6;           // the hydro's cfl (penalty: the step is at most courant x a zone's crossing time)
  bool rz = false;             // rz: a spring's force is per radian, so K carries the contact point's radius
  // which bodies touch: empty = every body against every other; else body -> group and an ng x ng mask
  std::vector<int> body_group;
  std::vector<char> group_mask;
  int num_groups = 0;
};

struct ContactStats {
  long long searches = 0;
  long long searches_triggered = 0;  // of those, run because a node had moved half the margin (Verlet skin)
  int candidates = 0;        // candidate pairs of the last search
  int active = 0;            // pairs that pushed in the last step
  int max_active = 0;        // most pairs that pushed in one step
  Real max_penetration = 0;  // deepest remaining overlap after enforcement, over the run (cm)
  long long sweeps = 0, sweep_steps = 0;            // Jacobi sweeps run, over the steps that swept
  long long rebound_sweeps = 0, rebound_steps = 0;  // the rebound's likewise
  int max_sweeps = 0;
  double search_seconds = 0, enforce_seconds = 0;
  double stored_energy = 0;  // penalty: the springs' energy at the end of the last step (1/2 K overlap^2)
};

// The search margin's motion: how far two boundary nodes can close before the next search, from the
// nodes' velocity box (two nodes' relative velocity is at most twice the largest |v - c| for any
// fixed c; with c the box's centre that is half its diagonal, so a flyer and the plate it pushes,
// moving together, need no margin for their common speed), the step growing at most 1.2 a step
// over `every` steps.
inline Real search_motion(Real umin, Real umax, Real vmin, Real vmax, Real dt, int every) {
  const Real du = 0.5 * (umax - umin), dv = 0.5 * (vmax - vmin);
  return 2.0 * std::sqrt(du * du + dv * dv) * dt * every * std::pow(1.2, every);
}

// The contact over several processes (drivers/run/domain.cpp, under mpirun): each process holds the
// surfaces near its own nodes and computes every pair among them, but a pair counts in the step's
// decisions (whether to sweep, when to stop, whether to search), its statistics and its dt vote
// only on the process that owns its slave node, and each held boundary node that another process
// owns takes its owner's sums after every sweep. Those nodes' sums are then the one-process run's
// bits on every process. A one-process run has none of this (set_ranks is never called).
class ContactRanks {
 public:
  virtual ~ContactRanks() = default;
  virtual void max(std::vector<double>& v) = 0;  // each entry its largest over the processes
  virtual long long sum(long long v) = 0;        // over the processes
  // each held boundary node that another process owns takes its owner's values of these fields
  // (per boundary node of the surface the contact is bound to)
  virtual void from_owners(const std::vector<View1<Real>>& fields) = 0;
};

class Contact : public NodeForceContributor {
 public:
  Contact(const Mesh& mesh, const Surface& surface, const ContactParams& p);
  // Bind to another surface of the same mesh (over processes: the surfaces held here, chosen
  // again as the bodies move; domain.cpp). What the run has counted (its cycle, the statistics,
  // the capture distance) is kept; the next step searches.
  void bind(const Mesh& mesh, const Surface& surface);
  // Over processes: the exchange, and which of the bound surface's boundary nodes this process owns.
  void set_ranks(ContactRanks* ranks, const std::vector<char>& owned);
  bool search_due() const { return !searched_ || cycle_ % p_.search_every == 0; }
  Real reach() const { return capture_ + skin_; }  // the last search's: capture plus margin
  // per boundary node, the last step's parts of the contact work (over processes only: the
  // owners' terms, summed in the one-process order by domain.cpp): the forces' work, the
  // rebound's kinetic energy change, and whether the node was in a pushing pair (in the rebound's sum)
  const View1<Real>& work_by_node() const { return node_.wterm; }
  const View1<Real>& rebound_by_node() const { return node_.dke; }
  const View1<int>& paired_nodes() const { return node_.paired; }
  const char* name() const override { return "contact_work"; }
  bool adds_forces() const override { return true; }
  void apply(const Mesh& mesh, const ZoneState& zs, Real dt) override;
  void after_advance(const Mesh& mesh, Real dt) override;
  DtVote dt_vote() const override { return vote_; }
  Real energy_in() const override { return work_; }
  std::string failure() const override { return failure_; }
  const ContactStats& stats() const { return stats_; }
  const ContactParams& params() const { return p_; }
  Real capture() const { return capture_; }
  // the run's cycle number (a restart continues it): searches fall on multiples of search_every,
  // and the first step after construction always searches
  void set_cycle(long long c) { cycle_ = c; }

  // The phases, public for tests and benchmarks.
  // rebuild the candidate pairs; the margin covers search_every steps at the current relative
  // speeds, and at least min_skin
  void search(const Mesh& mesh, Real dt, Real min_skin = 0.0);
  void enforce(const Mesh& mesh, Real dt);  // the impulses of this step, added to node_fx/fy
  // the penalty forces of this step (contact.method: penalty), added to node_fx/fy: one pass
  void enforce_penalty(const Mesh& mesh, const ZoneState& zs, Real dt);
  // the selected pairs compacted (enforce calls it; public only because CUDA's extended lambdas
  // cannot live in a private member function)
  void build_pairs();
  // accelerated sweeps: each pair's Gershgorin row sum of the constraint matrix (public for CUDA)
  void pair_row_sums();

 private:
  ContactParams p_;
  Surface s_;
  ContactRanks* ranks_ = nullptr;
  View1<char> own_;  // per boundary node: owned by this process (all, on one process)
  int nb_ = 0, K_ = 0, nseg_ = 0;
  Real capture_ = 0, min_seg_ = 0;
  Real skin_ = 0;                  // the last search's margin (its reach less the capture distance)
  long long cycle_ = 0;
  bool searched_ = false;
  // What does not change during a run: node -> boundary index, each segment's neighbours, which
  // bodies touch, which are rigid.
  struct Topology {
    View1<int> bidx;            // node -> boundary index (-1: not on a surface)
    View1<int> seg_q, seg_c;    // per segment a -> b: boundary index of q (q -> a before it) and c (b -> c after)
    View1<int> body_group;      // body -> group (empty: all against all)
    View1<char> rigid;          // body -> every node fixed (a rigid obstacle: master only)
    View1<char> group_mask;
  } topo_;
  // The candidates of the last search: they live from one search to the next. Per boundary node
  // K slots (slot = K i + k) of the segments within reach, compact: boundary node i's at
  // [first(i), first(i + 1)); the search's segments in cell order; each boundary node's master
  // incidences (the slots whose segment it is a node of).
  struct Candidates {
    View1<int> slot_seg, slot_count;     // the search's nb x K slots and counts
    View1<int> seg_id, seg_body;         // the segments in cell order: id, body, start and tangent
    View1<Real> seg_ax, seg_ay, seg_tx, seg_ty;
    View1<int> first, seg;               // the candidates, compact
    int count = 0, capacity = 0;
    View1<int> master_off, master_list;  // boundary node -> its master incidences (2 slot + role)
    View1<Real> xs, ys;                  // each boundary node where the search saw it (the Verlet skin)
  } cand_;
  void reserve_candidates(int n);
  // The search's scratch, grown and never shrunk: two key buffers for the counting sort, its bucket
  // sizes, the cells' first segments (allocating and first-touching ~70 MB a search at 10^4 grains
  // was 20% of the search)
  struct SearchScratch {
    View1<std::int64_t> a, b;
    View1<int> size, cells;
  } scratch_;
  // Per candidate slot, this step: the projection of the predicted position (xi, normal), the
  // predicted and target gaps, the inverse mass, the impulse, and whether it is selected.
  struct Slots {
    View1<Real> xi, nx, ny, gstar, gt, w, imp;
    View1<int> sel;
  } slots_;
  // The selected pairs of this step, compact (build_pairs): per pair its slot and slave, and what the
  // sweeps read, copied in pair order (contiguous: the slot arrays are gathered once, not every
  // sweep): the segment's boundary nodes, xi, normal, predicted and target gaps, inverse mass, the
  // impulse and the rebound impulse; slot -> pair; the boundary nodes that have any incidence.
  struct Pairs {
    View1<int> first, slot, slave, active_nodes, count_scratch;
    View1<int> of_slot, ia, ib;
    View1<Real> xi, nx, ny, gs, gt, w, imp, kimp;
    View1<Real> wg, pold;  // accelerated sweeps: the Gershgorin row sum, the last projected iterate
    int count = 0, num_active = 0;
  } pairs_;
  // Per boundary node its incidences (the pair; its weight: 1 as the slave, -(1 - xi) the segment's
  // start, -xi its end; the pair's normal), in the order the sums add them: a CSR.
  struct Incidences {
    View1<int> off, pair, count_scratch;
    View1<Real> w, nx, ny;
  } inc_;
  // The rebound (after_advance): the pairs that pushed and were closing at the step start, which of
  // them bounce, and the boundary nodes of those.
  struct ReboundSet {
    View1<int> pairs, bounce, nodes;
  } rebound_;
  // Per boundary node: the impulse sums, the start-of-step velocity and the predicted position.
  // What the phases read of each boundary node, gathered once a step into arrays in boundary order
  // (the mesh's are indexed through boundary_nodes: scattered): where it starts (position,
  // velocity), its response to an impulse (NodeResponse), and after the advance its end and mean
  // velocities (the rebound's).
  struct NodeWork {
    View1<Real> dux, duy, px, py, predx, predy;
    View1<Real> x0, y0, u0, v0, minv, ax, ay, u1, v1, ub, vb;
    View1<int> kind;
    View1<Real> load;           // accelerated sweeps: each node's incidence weights over its mass
    View1<Real> spring_dt;      // penalty: each node's load (its selected pairs' weights over its mass)
    View1<Real> spring_dt_out;  // penalty: each node's smallest spring bound / sqrt(K W) this step
    View1<Real> wterm, dke;     // over processes: each node's work and rebound terms (work_by_node)
    View1<int> paired;
  } node_;
  DtVote vote_;
  Real work_ = 0;
  OrderedSum sum_;  // the work tallies, the same on any number of threads
  std::string failure_;
  ContactStats stats_;
  int cause_ = 0;
};

// The closest point of a segment (a -> b, its body on the left) to a point p: xi in [0, 1], the
// direction n that pushes p out and the signed gap along it. Inside the span: the segment's outward
// normal and the signed distance to it. Beyond an end (xi clamped) the nearest point is that vertex,
// and whether p is inside the body there depends on the vertex's angle, so the neighbouring segment
// is needed: q is the start of the segment before a (q -> a), c the end of the one after b (b -> c).
// At a convex vertex (a left turn) p is inside only behind both segments' lines, at a reflex one
// (a right turn: a crushed grain's pore corner) behind either. Outside: the normal from the vertex
// to p and gap = +distance; inside: the normal from p to the vertex (the way out) and gap =
// -distance. (Before the neighbours were used, every vertex counted as convex: a node that slid into
// a grain past a reflex vertex, where it projects onto neither segment's span, read as outside at
// +distance and was never pushed back: the mesoscale case's deepest overlap, 25 um.)
struct SegmentProjection {
  Real xi, nx, ny, gap;
};
KOKKOS_INLINE_FUNCTION SegmentProjection project_on_segment(Real px, Real py, Real qx, Real qy, Real ax, Real ay,
                                                            Real bx, Real by, Real cx, Real cy) {
  SegmentProjection r;
  const Real tx = bx - ax, ty = by - ay, l2 = tx * tx + ty * ty;
  const Real l = kmath::sqrt(l2);
  const Real snx = ty / l, sny = -tx / l;  // outward: the tangent turned by -90 degrees
  const Real xr = ((px - ax) * tx + (py - ay) * ty) / l2;
  // within the span, ends included (a node level with a vertex, as on matching meshes, belongs to
  // both adjacent segments: each then sees its true signed gap)
  const bool span = xr >= -1.0e-9 && xr <= 1.0 + 1.0e-9;
  const Real xi = xr < 0.0 ? 0.0 : (xr > 1.0 ? 1.0 : xr);
  r.xi = xi;
  const Real vx = ax + xi * tx, vy = ay + xi * ty;  // the closest point (a vertex when clamped)
  const Real dx = px - vx, dy = py - vy;
  const Real side = dx * snx + dy * sny;
  const Real d = kmath::sqrt(dx * dx + dy * dy);
  if (span || !(d > 1.0e-12 * l)) {
    r.nx = snx, r.ny = sny, r.gap = side;  // inside the span: the signed distance to the segment
    return r;
  }
  // beyond an end: the other segment at that vertex (o: its far node), and which side of its line
  // p is on (its outward normal, unnormalised: only the sign matters)
  const bool at_end = xr > 1.0;
  Real side2, turn;
  if (at_end) {  // b -> c
    const Real ux = cx - bx, uy = cy - by;
    side2 = dx * uy - dy * ux;
    turn = tx * uy - ty * ux;
  } else {  // q -> a
    const Real ux = ax - qx, uy = ay - qy;
    side2 = dx * uy - dy * ux;
    turn = ux * ty - uy * tx;
  }
  const bool convex = turn >= 0.0;  // a left turn (or straight): the body's angle there is <= 180
  const bool inside = convex ? (side < 0.0 && side2 < 0.0) : (side < 0.0 || side2 < 0.0);
  if (inside) {
    r.nx = -dx / d, r.ny = -dy / d, r.gap = -d;
  } else {
    r.nx = dx / d, r.ny = dy / d, r.gap = d;
  }
  return r;
}
// A segment on its own, as the side of a square: both vertices convex right angles.
KOKKOS_INLINE_FUNCTION SegmentProjection project_on_segment(Real px, Real py, Real ax, Real ay, Real bx, Real by) {
  const Real tx = bx - ax, ty = by - ay;
  return project_on_segment(px, py, ax - ty, ay + tx, ax, ay, bx, by, bx - ty, by + tx);
}

}  // namespace crush
