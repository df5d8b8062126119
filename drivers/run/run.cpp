#include "run/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "boundary/boundary_work.hpp"
#include "boundary/pressure_boundary.hpp"
#include "cli/exit_codes.hpp"
#include "contact/contact.hpp"
#include "io/metrics.hpp"
#include "io/output.hpp"
#include "run/failure.hpp"
#include "run/gauge_recorder.hpp"
#include "run/signals.hpp"
#include "run/core_load.hpp"
#include "run/domain.hpp"
#include "mpi/comm.hpp"
#include "run/summary.hpp"
#include "run/tracer_recorder.hpp"

namespace crush {

namespace {

const char* limiter_name(int l) { return dt_cause_name(l); }
std::string backend_name() { return ExecSpace::name(); }

// One run: built from a problem (and a checkpoint's state), then stepped to its end; each job of a
// run is one member: the cycle, the start, the stop tests and dt, checkpoints, the step, the
// energy balance, the failure report and the files.
class Run {
 public:
  // Over ranks: P is this rank's part (domain.hpp), G the whole problem (rank 0 writes every output
  // from it, after gathering the ranks' state into it), D the domain.
  Run(Problem& P, const Deck& deck, const RunOptions& opt, RunState* restart, Problem* G = nullptr,
      const Domain* D = nullptr)
      : P_(P), G_(G), D_(D), deck_(deck), opt_(opt), restart_(restart), snaps_(opt.dir), gauges_(G ? *G : P),
        tracers_(G ? *G : P), specimens_(G ? *G : P), signals_(P.ckpt.on_signal) {}
  RunResult execute();

 private:
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  void build_cycle();
  void start();
  void checkpoint(const std::string& reason, bool is_periodic);
  bool before_step();  // stop tests, checkpoints, the next dt, progress; false: stop
  bool step();         // one cycle, its gauges and snapshots; false: stop
  void write_files();
  void write_summary(const Json& failure_record, double e_end);

  Problem& P_;
  Problem* G_;
  const Domain* D_;
  // the problem the outputs are written from: the whole one over ranks (gathered first), else P_
  Problem& out() { return G_ ? *G_ : P_; }
  bool writes() const { return comm::rank() == 0; }
  void sync() {
    if (D_) gather_state(P_, *D_, *G_);
  }
  void record_gauges(double t) {
    if (D_) gather_gauge_nodes(P_, *D_, *G_);
    if (writes()) gauges_.record(out().mesh, t);
  }
  DtVote agreed(const DtVote& v) const { return D_ ? global_vote(v, *D_) : v; }
  bool tracers_due(long long cycle) const {
    for (const auto& tr : P_.tracers)
      if (tr.every > 0 && cycle % tr.every == 0) return true;
    return false;
  }
  const Deck& deck_;
  const RunOptions& opt_;
  RunState* restart_;
  const std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  RunResult R_;
  RunState rs_;
  SnapshotWriter snaps_;
  GaugeRecorder gauges_;
  TracerRecorder tracers_;
  SpecimenMeter specimens_;
  HydroCycle hydro_;           // the cycle and its node-force contributors, in order (integrator.hpp)
  Contact* contact_ = nullptr;
  HaloExchange* halo_ = nullptr;
  std::map<const NodeForceContributor*, std::vector<Gid>> exact_;  // over ranks: works summed in the one-process order
  Json ranks_;  // over ranks: the partition and what the exchange cost (summary.json "ranks")
  SignalGuard signals_;
  long long cycle_start_ = 0;
  size_t next_snap_ = 0;       // the next snapshot time to write
  DtChoice choice_;
  RunFailure fail_;
  std::vector<std::string> periodic_;  // periodic checkpoints, oldest first (for checkpoint.keep)
  double last_ckpt_wall_ = 0.0, last_progress_ = 0.0;
  CoreLoad load_;  // other processes' use of the cores between progress lines
};

// The contributors, in order: piston work, pressure loads (from a restart's start time), contact.
void Run::build_cycle() {
  Mesh& mesh = P_.mesh;
  hydro_.add(std::make_unique<BoundaryWork>(mesh, D_ ? &D_->part.node_owned : nullptr));
  if (D_) {  // the one-process list of piston nodes, for the work in its order (domain.hpp)
    auto bc = Kokkos::create_mirror_view_and_copy(HostSpace(), G_->mesh.node_bc);
    std::vector<Gid> g;
    for (int n = 0; n < G_->mesh.num_nodes; ++n)
      if (bc(n) == kBcVelocity) g.push_back(n);
    exact_[hydro_.contributors().back().get()] = g;
  }
  for (const auto& L : P_.pressure_loads) {
    if (!D_) {
      hydro_.add(std::make_unique<PressureBoundary>(L.edges, L.p, L.ramp, restart_ ? restart_->t : 0.0));
      continue;
    }
    // over ranks: the edges this rank holds whole, as local ids (an owned node has all of its own)
    std::vector<std::pair<int, int>> mine;
    const auto& ids = D_->part.nodes;
    auto local = [&](int g) {
      const auto it = std::lower_bound(ids.begin(), ids.end(), g);
      return it != ids.end() && *it == g ? static_cast<int>(it - ids.begin()) : -1;
    };
    for (const auto& [a, b] : L.edges)
      if (local(a) >= 0 && local(b) >= 0) mine.emplace_back(local(a), local(b));
    hydro_.add(std::make_unique<PressureBoundary>(mine, L.p, L.ramp, restart_ ? restart_->t : 0.0, &D_->part.node_owned));
    std::vector<Gid> g;  // the one-process list of loaded nodes
    for (const auto& [a, b] : L.edges) g.push_back(a), g.push_back(b);
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
    exact_[hydro_.contributors().back().get()] = g;
  }
  if (D_) {  // over ranks: the owners' sums replace the ghosts' (before the contact, which reads them)
    auto h = std::make_unique<HaloExchange>(*D_);
    halo_ = h.get();
    hydro_.add(std::move(h));
  }
  if (P_.contact_on) {
    if (!D_) {
      auto c = std::make_unique<Contact>(mesh, P_.surface, P_.contact);
      contact_ = c.get();
      hydro_.add(std::move(c));
    } else {  // divided: each rank the pairs near its own bodies, on the whole problem's storage (domain.hpp)
      auto c = std::make_unique<Contact>(G_->mesh, G_->surface, G_->contact);
      contact_ = c.get();
      hydro_.add(std::make_unique<DividedContact>(*D_, *G_, std::move(c)));
    }
  }
}

// The state to step from: a checkpoint's, or the initial one (its dt vote, energy, gauges and the
// snapshots due at t = 0); the checkpoints a restarted run already has.
void Run::start() {
  if (restart_) {
    rs_ = *restart_;
    ++rs_.segment;
    gauges_.restore(rs_.gauges);
    tracers_.restore(rs_.tracers);
    specimens_.restore(rs_.specimens);
    snaps_.restore(rs_.snaps, out());
  }
  cycle_start_ = rs_.cycle;
  if (contact_) contact_->set_cycle(rs_.cycle);
  if (!opt_.quiet && !P_.contact_note.empty())  // a contact section that does nothing is said so
    std::fprintf(stderr, "[crush] note: the contact section is %s\n", P_.contact_note.c_str());
  // a count per dt cause, the contributors' registered ones included
  if (rs_.limit_count.size() < static_cast<size_t>(num_dt_causes())) rs_.limit_count.resize(num_dt_causes(), 0);
  R_.status = "completed";
  // snapshot times already written (all of them up to rs.t on a restart)
  while (next_snap_ < P_.snapshot_times.size() && rs_.t >= P_.snapshot_times[next_snap_] * (1.0 - 1e-12)) ++next_snap_;
  if (!restart_) {
    rs_.cand = agreed(zone_init(P_.mesh, P_.zs, P_.hp));
    sync();
    rs_.e_start = total_kinetic_energy(out().mesh) + total_internal_energy(out().zs);
    rs_.dt_log = "cycle,time,dt,limiter,zone\n";  // which limit and which zone set each dt
    if (rs_.cand.dt < 0.0) {
      fail_.code = rs_.cand.cause, fail_.zone = rs_.cand.id;
    } else {
      choice_.dt = P_.dt_init > 0.0 ? std::min(P_.dt_init, rs_.cand.dt) : 0.1 * rs_.cand.dt;
      choice_.limiter = kDtInit;
    }
    if (writes())
      for (size_t i = 0; i < next_snap_; ++i) snaps_.write(out(), 0.0, 0);
    record_gauges(0.0);
    if (writes()) tracers_.record(out().mesh, out().zs, 0, 0.0, true);
    if (writes()) specimens_.record(out().mesh, out().zs, -1.0, 0.0);
  }
  const std::string ckdir = opt_.dir + "/checkpoints";
  if (restart_ && writes() && std::filesystem::is_directory(ckdir)) {  // those carried over from the earlier segments
    for (const auto& e : std::filesystem::directory_iterator(ckdir))
      if (checkpoint_cycle_from_name(e.path().filename().string()) >= 0 && e.is_regular_file() && !e.is_symlink())
        periodic_.push_back(e.path().string());
    std::sort(periodic_.begin(), periodic_.end());
  }
}

void Run::checkpoint(const std::string& reason, bool is_periodic) {
  sync();  // over ranks: rank 0 writes the whole state, so a checkpoint restarts on any number of ranks
  if (!writes()) return;
  const std::string ckdir = opt_.dir + "/checkpoints";
  std::filesystem::create_directories(ckdir);
  rs_.gauges = gauges_.history();
  rs_.tracers = tracers_.history();
  rs_.specimens = specimens_.history();
  rs_.snaps = snaps_.snaps();
  CheckpointMeta meta;
  // the deck's absolute path: a restart from another folder resolves the deck's relative files
  // (packing_file, placements_file, the packing cache) where the deck is, not where the user stands
  meta.deck_file = opt_.deck_file.empty() ? opt_.deck_file : std::filesystem::absolute(opt_.deck_file).lexically_normal().string();
  meta.deck_text = deck_.text();
  meta.overrides = opt_.overrides;
  meta.reason = reason;
  meta.run_id = opt_.run_id;
  const std::string path = ckdir + "/" + checkpoint_name(rs_.cycle);
  write_checkpoint(path, out(), rs_, meta, rs_.wall_before + wall());
  R_.last_checkpoint = path;
  last_ckpt_wall_ = wall();
  if (is_periodic) {
    periodic_.push_back(path);
    while (static_cast<int>(periodic_.size()) > P_.ckpt.keep) {
      std::filesystem::remove(periodic_.front());
      periodic_.erase(periodic_.begin());
    }
  }
  if (!opt_.quiet)
    std::fprintf(stderr, "[crush] checkpoint %s (cycle %lld, t %.6g, %s)\n", path.c_str(), rs_.cycle, rs_.t,
                 reason.c_str());
}

bool Run::before_step() {
  if (rs_.cycle == 0) return true;  // the first step's dt was chosen at the start
  if (rs_.t >= P_.t_end * (1.0 - 1e-14)) return false;
  if (rs_.cycle >= P_.max_cycles) {
    R_.status = "max_cycles";
    return false;
  }
  if (D_) g_signal = static_cast<int>(comm::max_all(g_signal));  // every rank stops at the same cycle
  if (g_signal != 0) {
    R_.status = "interrupted";
    R_.exit_code = 128 + g_signal;
    R_.message = std::string("interrupted by ") + (g_signal == SIGINT ? "SIGINT" : "SIGTERM");
    checkpoint(g_signal == SIGINT ? "SIGINT" : "SIGTERM", false);
    return false;
  }
  if (rs_.cycle > cycle_start_) {
    const bool by_cycle = P_.ckpt.every_cycles > 0 && rs_.cycle % P_.ckpt.every_cycles == 0;
    bool by_wall = P_.ckpt.every_seconds > 0.0 && wall() - last_ckpt_wall_ >= P_.ckpt.every_seconds;
    if (D_ && P_.ckpt.every_seconds > 0.0) by_wall = comm::max_all(by_wall ? 1 : 0) != 0;  // the ranks' clocks differ
    if (by_cycle || by_wall) checkpoint(by_cycle ? "every_cycles" : "every_seconds", true);
  }
  const double stop = next_snap_ < P_.snapshot_times.size() ? std::min(P_.snapshot_times[next_snap_], P_.t_end) : P_.t_end;
  choice_ = choose_dt(rs_.cand, rs_.dt_last, rs_.t, stop, P_.sc);
  if (choice_.dt < P_.dt_min && choice_.limiter != kDtEnd) {
    char b[160];  // %g: 1e-13 is not "0.000000"
    std::snprintf(b, sizeof b, "time step collapsed: dt %.6g us < time.dt_min %.6g us", choice_.dt, P_.dt_min);
    fail_.msg = std::string(b) + " (limited by " + limiter_name(choice_.limiter) + ")";
    fail_.zone = choice_.id;
    return false;
  }
  if (!opt_.quiet && writes() && P_.progress_interval > 0.0 && wall() - last_progress_ >= P_.progress_interval) {
    last_progress_ = wall();
    const double t_seg0 = restart_ ? restart_->t : 0.0;
    const double eta = rs_.t > t_seg0 ? last_progress_ * (P_.t_end - rs_.t) / (rs_.t - t_seg0) : 0.0;
    const int threads = ExecSpace().concurrency();
    std::string busy;  // the machine turned busy since the last line: say so, with the fix
    if (threads > 1) {
      const double others = load_.others_since_last();
      if (!busy_core_advice(threads, load_.cores(), others).empty()) {
        char b[160];
        std::snprintf(b, sizeof b, "  [busy: other processes use %.1f of %d cores; --threads %d would not wait on them]",
                      others, load_.cores(), std::max(1, static_cast<int>(std::floor(load_.cores() - others + 0.5))));
        busy = b;
      }
    }
    std::fprintf(stderr, "[crush] cycle %lld  t %.6g / %.6g (%.1f%%)  dt %.3g (%s%s)  elapsed %.1f s  left ~%.1f s%s\n",
                 rs_.cycle, rs_.t, P_.t_end, 100.0 * rs_.t / P_.t_end, choice_.dt, limiter_name(choice_.limiter),
                 choice_.id >= 0 ? (" zone " + std::to_string(choice_.id)).c_str() : "", rs_.wall_before + last_progress_,
                 eta, busy.c_str());
  }
  return true;
}

bool Run::step() {
  Mesh& mesh = P_.mesh;
  const double dt = choice_.dt;
  char dt_line[160];
  std::snprintf(dt_line, sizeof dt_line, "%lld,%.17g,%.17g,%s,%lld\n", rs_.cycle + 1, rs_.t, dt,
                limiter_name(choice_.limiter), static_cast<long long>(choice_.id));
  rs_.dt_log += dt_line;
  ++rs_.limit_count[choice_.limiter];
  if (choice_.id >= 0) ++rs_.limit_zone[choice_.id];
  rs_.cand = agreed(hydro_.step(mesh, P_.zs, P_.hp, dt));
  for (const auto& c : hydro_.contributors()) {
    if (c.get() == halo_) continue;  // it moves forces, not energy
    const bool whole = dynamic_cast<const DividedContact*>(c.get()) != nullptr;  // rank 0's is the whole already
    double w = c->energy_in();
    if (D_ && !whole) {
      const auto it = exact_.find(c.get());
      if (c->work_terms() && it != exact_.end())
        w = one_process_sum(*c->work_terms(), *c->work_nodes(), *D_, it->second);
      else
        w = comm::sum_all(w);
    }
    rs_.work[c->name()] += w;
    if (fail_.msg.empty()) fail_.msg = c->failure();
  }
  rs_.t += dt;
  rs_.dt_last = dt;
  ++rs_.cycle;
  if (!fail_.msg.empty()) return false;
  if (rs_.cand.dt < 0.0) {
    fail_.code = rs_.cand.cause, fail_.zone = rs_.cand.id;
    return false;
  }
  if (P_.fault.nan_cycle > 0 && rs_.cycle == P_.fault.nan_cycle) {
    if (!D_) {
      inject_nan(P_);
    } else {  // on the rank that owns the entity, at its local id
      const bool node = P_.fault.nan_field.rfind("node_", 0) == 0;
      const std::vector<int>& ids = node ? D_->part.nodes : D_->part.zones;
      const std::vector<char>& own = node ? D_->part.node_owned : D_->part.zone_owned;
      const auto it = std::lower_bound(ids.begin(), ids.end(), P_.fault.nan_index);
      if (it != ids.end() && *it == P_.fault.nan_index && own[it - ids.begin()]) {
        Problem local = P_;
        local.fault.nan_index = static_cast<int>(it - ids.begin());
        inject_nan(local);
      }
    }
  }
  if (rs_.cycle % P_.gauge_every == 0) record_gauges(rs_.t);
  if (D_ && tracers_due(rs_.cycle))  // over ranks: the fields the tracers read, into rank 0's whole state
    gather_fields(P_, *D_, *G_, TracerRecorder::fields_read());
  if (writes()) tracers_.record(out().mesh, out().zs, rs_.cycle, rs_.t);
  if (D_ && specimens_.due(rs_.t - dt, rs_.t)) gather_fields(P_, *D_, *G_, {"zone_area", "node_x", "node_y"});
  if (writes()) specimens_.record(out().mesh, out().zs, rs_.t - dt, rs_.t);
  while (next_snap_ < P_.snapshot_times.size() && rs_.t >= P_.snapshot_times[next_snap_] * (1.0 - 1e-12)) {
    sync();
    if (writes()) snaps_.write(out(), rs_.t, static_cast<int>(rs_.cycle));
    ++next_snap_;
  }
  return true;
}

// gauges.csv, final_zones.csv, dt_history.csv and the final (or failure) snapshot, for ParaView.
void Run::write_files() {
  Problem& P = out();
  snaps_.write(P, rs_.t, static_cast<int>(rs_.cycle));
  write_final_zones_csv(opt_.dir + "/final_zones.csv", P);
  write_gauges_csv(opt_.dir + "/gauges.csv", P, gauges_.history());
  write_histories_h5(opt_.dir + "/histories.h5", P, tracers_.history());
  write_file_atomic(opt_.dir + "/dt_history.csv", rs_.dt_log);
}

void Run::write_summary(const Json& fj, double e_end) {
  Problem& P = out();
  const Mesh& mesh = P.mesh;
  Json s;
  s["status"] = R_.status;
  s["title"] = P.title;
  s["deck"] = opt_.deck_file;
  if (!R_.message.empty()) s["message"] = R_.message;
  if (R_.status == "failed") s["failure"] = fj;
  s["cycles"] = rs_.cycle;
  s["final_time"] = json_num(rs_.t);
  s["wall_seconds"] = R_.wall;
  s["wall_seconds_total"] = rs_.wall_before + R_.wall;
  s["restarts"] = rs_.segment;
  if (restart_) s["restarted_at_cycle"] = cycle_start_;
  if (!R_.last_checkpoint.empty()) s["last_checkpoint"] = R_.last_checkpoint.substr(opt_.dir.size() + 1);
  s["geometry"] = P.hp.geometry == kRz ? "rz" : "planar";  // rz: energies and masses per radian
  s["zones"] = mesh.num_zones;
  {  // the ids of the snapshots' region and material fields, with their names
    Json regions = Json::array(), materials = Json::array();
    for (size_t r = 0; r < P.region_names.size(); ++r)
      regions.push_back({{"id", r}, {"name", P.region_names[r]}, {"material", P.material_names[P.region_material[r]]}});
    for (size_t m = 0; m < P.material_names.size(); ++m) materials.push_back({{"id", m}, {"name", P.material_names[m]}});
    s["regions"] = regions;
    s["materials"] = materials;
  }
  s["nodes"] = mesh.num_nodes;
  s["zone_cycles_per_second"] = R_.zone_cycles_per_s;
  s["energy_initial"] = json_num(rs_.e_start);
  s["energy_final"] = json_num(e_end);
  for (const auto& c : hydro_.contributors())  // boundary_work, ... (the halo does no work: not a term)
    if (c.get() != halo_) s[c->name()] = json_num(rs_.work[c->name()]);
  s["relative_energy_change"] = json_num(R_.energy_rel_change);
  const Json momentum = momentum_json(P);
  for (const auto& [k, v] : momentum.items()) s[k] = v;
  s["energy_change"] = json_num(R_.energy_change);
  Gid top_zone = -1;
  s["dt_limiter_counts"] = dt_limits_json(rs_, &top_zone);
  s["dt_most_limiting_zone"] = top_zone;
  s["git_hash"] = CRUSH_GIT_HASH;
  s["crush_version"] = CRUSH_VERSION;
  s["kokkos_backend"] = backend_name();
  s["threads"] = ExecSpace().concurrency();
  if (D_) s["ranks"] = ranks_;
  s["snapshots"] = snaps_.count();
  s["analysis_time_zero"] = P.analysis.time_zero;
  s["gauge_metrics"] = gauge_metrics_json(P, gauges_.history(), P.analysis);
  s["porosity_profile"] = porosity_profile_json(P, gather_zone_fields(P));
  if (!P.specimens.empty()) s["specimen_porosity"] = specimen_porosity_json(P, specimens_.history(), P.analysis);
  if (!P.tracers.empty()) s["histories"] = tracers_json(P, tracers_.history());
  if (!P.contact_note.empty()) s["contact"] = P.contact_note;
  if (P.mesh.num_bodies > 1) s["bodies"] = body_groups_json(P);
  if (contact_) {
    s["overlap"] = snapshot_overlap_json(P, opt_.dir, snaps_.snaps());
    const Json& o = s["overlap"];
    if (o.contains("within_tolerance") && !o["within_tolerance"].get<bool>() && R_.exit_code == 0) {
      char b[256];
      std::snprintf(b, sizeof b, "a node is %.3g cm inside another body at t = %.6g, more than the overlap tolerance %.3g cm "
                    "(summary.json \"overlap\")", o["max_depth_cm"].get<double>(), o["at_t"].get<double>(),
                    o["tolerance_cm"].get<double>());
      R_.overlap_message = b;
    }
  }
  if (contact_) s["contact"] = to_json(*contact_, rs_.work["contact_work"]);
  s["porous_max_iterations"] = porous_max_iterations(P.zs);
  write_file_atomic(opt_.dir + "/summary.json", s.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

RunResult Run::execute() {
  if (writes()) {
    write_file_atomic(opt_.dir + "/deck.yaml", deck_.text());
    write_file_atomic(opt_.dir + "/deck_effective.yaml", deck_.dump());
  }
  build_cycle();
  start();
  if (!fail_.failed())
    while (before_step() && step()) {
    }
  if (rs_.cycle % P_.gauge_every != 0 && fail_.code == 0) record_gauges(rs_.t);
  Kokkos::fence();
  if (!fail_.failed() && R_.exit_code == 0 && P_.ckpt.at_end) checkpoint("end of run", false);
  sync();
  if (writes()) tracers_.finish(out().mesh, out().zs, rs_.t);  // after the checkpoint: a restart goes on as the one run
  if (writes()) specimens_.finish(out().mesh, out().zs, rs_.t);
  R_.wall = wall();
  R_.cycles = rs_.cycle;
  R_.t = rs_.t;
  R_.zone_cycles_per_s = R_.wall > 0 ? static_cast<double>(rs_.cycle - cycle_start_) * out().mesh.num_zones / R_.wall : 0.0;
  // the energy balance: what the contributors put in (boundary work, ...) accounted
  const double e_end = total_kinetic_energy(out().mesh) + total_internal_energy(out().zs);
  double w_in = 0.0;
  for (const auto& [name, w] : rs_.work) w_in += w;
  R_.energy_change = e_end - rs_.e_start - w_in;
  R_.energy_scale = std::max(std::fabs(rs_.e_start), std::fabs(e_end));
  R_.energy_rel_change = R_.energy_change / std::max(R_.energy_scale, 1e-300);
  Json fj;
  if (fail_.failed()) {
    R_.exit_code = kExitRunFailed;
    R_.status = "failed";
    R_.message = failure_report(out(), fail_, rs_.cycle, rs_.t, fj);
  }
  if (halo_) {  // every rank's exchange, for summary.json (a collective: every rank takes part)
    const std::vector<double> mine = {static_cast<double>(halo_->values_received()), static_cast<double>(halo_->messages()),
                                      halo_->seconds(), static_cast<double>(D_->owned_zones.size()),
                                      static_cast<double>(D_->part.zones.size() - D_->owned_zones.size())};
    const std::vector<double> all = comm::allgather(mine);
    const double steps = std::max<long long>(1, halo_->steps());
    // the divided contact's: the boundary nodes it held (and of those the ones others own), the
    // bodies, the surface choices, and per cycle its doubles received, messages and exchanges
    const DividedContact* dc = nullptr;
    for (const auto& c : hydro_.contributors())
      if (!dc) dc = dynamic_cast<const DividedContact*>(c.get());
    std::vector<double> cm(10, 0.0);
    if (dc)
      cm = {static_cast<double>(dc->held_nodes()), static_cast<double>(dc->held_ghosts()),
            static_cast<double>(dc->held_bodies()), static_cast<double>(dc->choices()),
            static_cast<double>(dc->values_received()), static_cast<double>(dc->messages()),
            static_cast<double>(dc->exchanges()), dc->seconds(), dc->choose_seconds(), dc->outside_seconds()};
    const std::vector<double> call = comm::allgather(cm);
    Json per = Json::array();
    for (int r = 0; r < comm::size(); ++r) {
      Json e = {{"rank", r}, {"zones", all[5 * r + 3]}, {"ghost_zones", all[5 * r + 4]},
                {"halo_bytes_per_cycle", 8.0 * all[5 * r] / steps}, {"messages_per_cycle", all[5 * r + 1] / steps},
                {"exchange_seconds", all[5 * r + 2]}};
      if (dc) {
        const double* c = &call[10 * static_cast<size_t>(r)];
        e["contact"] = {{"boundary_nodes_held", c[0]}, {"of_them_other_ranks", c[1]}, {"bodies_held", c[2]},
                        {"surface_choices", c[3]}, {"bytes_per_cycle", 8.0 * c[4] / steps},
                        {"messages_per_cycle", c[5] / steps}, {"exchanges_per_cycle", c[6] / steps},
                        {"exchange_seconds", c[7]}, {"choose_seconds", c[8]}, {"sync_seconds", c[9]}};
      }
      per.push_back(e);
    }
    ranks_ = {{"count", comm::size()}, {"threads_per_rank", ExecSpace().concurrency()}, {"per_rank", per}};
  }
  if (writes()) {
    write_files();
    write_summary(fj, e_end);
  }
  return R_;
}

}  // namespace

RunResult run_problem(Problem& P, const Deck& deck, const RunOptions& opt, RunState* restart) {
  if (!comm::distributed()) {
    Run run(P, deck, opt, restart);
    return run.execute();
  }
  // over ranks: P is the whole problem (every rank built it, with a restart's state); each rank
  // steps its part
  const Domain D = make_domain(P);
  Problem L = local_problem(P, D);
  Run run(L, deck, opt, restart, &P, &D);
  return run.execute();
}

}  // namespace crush
