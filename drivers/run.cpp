#include "run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "metrics.hpp"
#include "output.hpp"

namespace crush {

namespace {

const char* limiter_name(int l) {
  static const char* names[] = {"cfl", "volume", "growth", "dt_max", "stop_time", "initial"};
  return (l >= 0 && l < kNumDtLimits) ? names[l] : "?";
}
const char* failure_name(int f) {
  static const char* names[] = {"none", "zone with non-positive volume (inverted zone)",
                                "zone with a non-positive corner volume (tangled corner)",
                                "NaN or Inf in the zone state", "EOS evaluated outside its range",
                                "porous solve did not converge"};
  return (f >= 0 && f < kNumFailures) ? names[f] : "?";
}

// Records gauge velocities on the device; copies to the host in chunks.
class GaugeRecorder {
 public:
  GaugeRecorder(const Problem& P, int chunk = 512) : ng_(static_cast<int>(P.gauges.size())), chunk_(chunk) {
    nodes_ = View1<int>("gauge_nodes", ng_);
    auto h = Kokkos::create_mirror_view(nodes_);
    for (int g = 0; g < ng_; ++g) h(g) = P.gauges[g].node;
    Kokkos::deep_copy(nodes_, h);
    buf_ = Kokkos::View<Real**, Kokkos::LayoutRight, MemSpace>("gauge_buffer", chunk_, 2 * (ng_ > 0 ? ng_ : 1));
    hist_.u.resize(ng_);
    hist_.v.resize(ng_);
  }
  void record(const Mesh& m, double t) {
    if (ng_ == 0) {
      hist_.t.push_back(t);
      return;
    }
    const auto nodes = nodes_;
    const auto buf = buf_;
    const auto nu = m.node_u, nv = m.node_v;
    const int row = rows_;
    Kokkos::parallel_for("crush::gauges", RangePolicy(0, ng_), KOKKOS_LAMBDA(const int g) {
      buf(row, 2 * g) = nu(nodes(g));
      buf(row, 2 * g + 1) = nv(nodes(g));
    });
    times_.push_back(t);
    if (++rows_ == chunk_) flush();
  }
  const GaugeHistory& history() {
    flush();
    return hist_;
  }

 private:
  void flush() {
    if (ng_ == 0 || rows_ == 0) return;
    auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), buf_);
    for (int r = 0; r < rows_; ++r) {
      hist_.t.push_back(times_[r]);
      for (int g = 0; g < ng_; ++g) hist_.u[g].push_back(h(r, 2 * g)), hist_.v[g].push_back(h(r, 2 * g + 1));
    }
    rows_ = 0;
    times_.clear();
  }
  int ng_, chunk_, rows_ = 0;
  View1<int> nodes_;
  Kokkos::View<Real**, Kokkos::LayoutRight, MemSpace> buf_;
  std::vector<double> times_;
  GaugeHistory hist_;
};

// Work done on the system by prescribed-velocity nodes over one step.
class BoundaryWork {
 public:
  explicit BoundaryWork(const Mesh& m) {
    auto bc = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_bc);
    std::vector<int> ids;
    for (int n = 0; n < m.num_nodes; ++n)
      if (bc(n) == kBcVelocity) ids.push_back(n);
    n_ = static_cast<int>(ids.size());
    nodes_ = View1<int>("piston_nodes", n_);
    auto h = Kokkos::create_mirror_view(nodes_);
    for (int i = 0; i < n_; ++i) h(i) = ids[i];
    Kokkos::deep_copy(nodes_, h);
  }
  double step(const Mesh& m, double dt) const {
    if (n_ == 0) return 0.0;
    const auto nodes = nodes_;
    const auto off = m.node_corner_offset, list = m.node_corner_list;
    const auto cfx = m.corner_fx, cfy = m.corner_fy, ub = m.node_ubar, vb = m.node_vbar;
    double w = 0.0;
    Kokkos::parallel_reduce(
        "crush::boundary_work", RangePolicy(0, n_),
        KOKKOS_LAMBDA(const int i, double& s) {
          const int n = nodes(i);
          double fx = 0, fy = 0;
          for (int j = off(n); j < off(n + 1); ++j) fx += cfx(list(j)), fy += cfy(list(j));
          s -= dt * (fx * ub(n) + fy * vb(n));
        },
        w);
    return w;
  }

 private:
  int n_ = 0;
  View1<int> nodes_;
};

std::string backend_name() { return ExecSpace::name(); }

}  // namespace

RunResult run_problem(Problem& P, const Deck& deck, const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto wall = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  RunResult R;
  Mesh& mesh = P.mesh;
  ZoneState& zs = P.zs;

  write_file_atomic(opt.dir + "/deck.yaml", deck.text());
  write_file_atomic(opt.dir + "/deck_effective.yaml", deck.dump());

  SnapshotWriter snaps(opt.dir);
  GaugeRecorder gauges(P);
  BoundaryWork bwork(mesh);

  DtCandidate cand = zone_init(mesh, zs, P.hp);
  const double e_start = total_kinetic_energy(mesh) + total_internal_energy(zs);
  double w_boundary = 0.0;
  double t = 0.0;
  long long cycle = 0;
  std::vector<long long> limit_count(kNumDtLimits, 0);
  std::map<int, long long> limit_zone;  // zone -> how often it set dt (cfl/volume)
  int fail_code = 0, fail_zone = -1;
  std::string fail_msg;

  DtChoice choice;
  if (cand.dt < 0.0) {
    fail_code = cand.code, fail_zone = cand.zone;
  } else {
    choice.dt = P.dt_init > 0.0 ? std::min(P.dt_init, cand.dt) : 0.1 * cand.dt;
    choice.limiter = kDtInit;
  }
  size_t next_snap = 0;
  while (next_snap < P.snapshot_times.size() && P.snapshot_times[next_snap] <= 0.0) {
    snaps.write(P, 0.0, 0);
    ++next_snap;
  }
  gauges.record(mesh, 0.0);
  double last_progress = 0.0;
  bool done = fail_code != 0;
  R.status = "completed";
  std::string dt_log = "cycle,time,dt,limiter,zone\n";  // which limit and which zone set each dt
  char dt_line[160];
  while (!done) {
    const double dt = choice.dt;
    std::snprintf(dt_line, sizeof dt_line, "%lld,%.17g,%.17g,%s,%d\n", cycle + 1, t, dt, limiter_name(choice.limiter),
                  choice.zone);
    dt_log += dt_line;
    ++limit_count[choice.limiter];
    if (choice.zone >= 0) ++limit_zone[choice.zone];
    cand = hydro_cycle(mesh, zs, P.hp, dt);
    w_boundary += bwork.step(mesh, dt);
    t += dt;
    ++cycle;
    if (cand.dt < 0.0) {
      fail_code = cand.code, fail_zone = cand.zone;
      break;
    }
    if (cycle % P.gauge_every == 0) gauges.record(mesh, t);
    while (next_snap < P.snapshot_times.size() && t >= P.snapshot_times[next_snap] * (1.0 - 1e-12)) {
      snaps.write(P, t, static_cast<int>(cycle));
      ++next_snap;
    }
    if (t >= P.t_end * (1.0 - 1e-14)) break;
    if (cycle >= P.max_cycles) {
      R.status = "max_cycles";
      break;
    }
    const double stop = next_snap < P.snapshot_times.size() ? std::min(P.snapshot_times[next_snap], P.t_end) : P.t_end;
    choice = choose_dt(cand, dt, t, stop, P.sc);
    if (choice.dt < P.dt_min && choice.limiter != kDtEnd) {
      fail_msg = std::string("time step collapsed: dt ") + std::to_string(choice.dt) + " < time.dt_min " +
                 std::to_string(P.dt_min) + " (limited by " + limiter_name(choice.limiter) + ")";
      fail_zone = choice.zone;
      break;
    }
    if (!opt.quiet && P.progress_interval > 0.0 && wall() - last_progress >= P.progress_interval) {
      last_progress = wall();
      const double eta = t > 0.0 ? last_progress * (P.t_end - t) / t : 0.0;
      std::fprintf(stderr, "[crush] cycle %lld  t %.6g / %.6g (%.1f%%)  dt %.3g (%s%s)  elapsed %.1f s  left ~%.1f s\n",
                   cycle, t, P.t_end, 100.0 * t / P.t_end, choice.dt, limiter_name(choice.limiter),
                   choice.zone >= 0 ? (" zone " + std::to_string(choice.zone)).c_str() : "", last_progress, eta);
    }
  }
  if (cycle % P.gauge_every != 0 && fail_code == 0) gauges.record(mesh, t);
  Kokkos::fence();
  R.wall = wall();
  R.cycles = cycle;
  R.t = t;
  R.zone_cycles_per_s = R.wall > 0 ? static_cast<double>(cycle) * mesh.num_zones / R.wall : 0.0;
  const double e_end = total_kinetic_energy(mesh) + total_internal_energy(zs);
  const double e_scale = std::max({std::fabs(e_start), std::fabs(e_end), 1e-300});
  R.energy_rel_change = (e_end - e_start - w_boundary) / e_scale;

  // failure report
  Json fj;
  if (fail_code != 0 || !fail_msg.empty()) {
    R.exit_code = 3;
    R.status = "failed";
    if (fail_msg.empty()) fail_msg = failure_name(fail_code);
    const ZoneFields f = gather_zone_fields(P);
    std::ostringstream m;
    m << fail_msg << " at cycle " << cycle << ", t = " << t;
    if (fail_zone >= 0 && fail_zone < mesh.num_zones) {
      const int r = f.region[fail_zone];
      m << ", zone " << fail_zone << " at (" << f.cx[fail_zone] << ", " << f.cy[fail_zone] << "), region '"
        << P.region_names[r] << "', material '" << P.material_names[P.region_material[r]] << "' (rho "
        << f.rho[fail_zone] << ", e " << f.e[fail_zone] << ", p " << f.p[fail_zone] << ", chi " << f.chi[fail_zone]
        << ")";
      fj.integer("zone", fail_zone).num("x", f.cx[fail_zone]).num("y", f.cy[fail_zone]);
      fj.str("region", P.region_names[r]).str("material", P.material_names[P.region_material[r]]);
    }
    R.message = m.str();
    fj.str("cause", fail_msg).integer("cycle", cycle).num("time", t);
  }
  // files
  snaps.write(P, t, static_cast<int>(cycle));  // the final (or failure) state, for ParaView
  write_final_zones_csv(opt.dir + "/final_zones.csv", P);
  write_gauges_csv(opt.dir + "/gauges.csv", P, gauges.history());
  write_file_atomic(opt.dir + "/dt_history.csv", dt_log);

  std::string limits = "{";
  for (int l = 0; l < kNumDtLimits; ++l)
    limits += std::string(l ? ", " : "") + "\"" + limiter_name(l) + "\": " + std::to_string(limit_count[l]);
  limits += "}";
  int top_zone = -1;
  long long top_count = 0;
  for (const auto& [z, c] : limit_zone)
    if (c > top_count) top_zone = z, top_count = c;
  Json s;
  s.str("status", R.status).str("title", P.title).str("deck", opt.deck_file);
  if (!R.message.empty()) s.str("message", R.message).raw("failure", fj.render(2));
  s.integer("cycles", cycle).num("final_time", t).num("wall_seconds", R.wall);
  s.integer("zones", mesh.num_zones).integer("nodes", mesh.num_nodes);
  s.num("zone_cycles_per_second", R.zone_cycles_per_s);
  s.num("energy_initial", e_start).num("energy_final", e_end).num("boundary_work", w_boundary);
  s.num("relative_energy_change", R.energy_rel_change);
  s.raw("dt_limiter_counts", limits).integer("dt_most_limiting_zone", top_zone);
  s.str("git_hash", CRUSH_GIT_HASH).str("crush_version", CRUSH_VERSION);
  s.str("kokkos_backend", backend_name()).integer("threads", ExecSpace().concurrency());
  s.integer("snapshots", snaps.count());
  s.raw("gauge_metrics", gauge_metrics_json(P, gauges.history(), P.analysis));
  s.raw("porosity_profile", porosity_profile_json(P, gather_zone_fields(P)));
  {
    auto im = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_iters_max);
    int mx = 0;
    for (size_t z = 0; z < im.extent(0); ++z) mx = std::max(mx, im(z));
    s.integer("porous_max_iterations", mx);
  }
  write_file_atomic(opt.dir + "/summary.json", s.render() + "\n");
  return R;
}

}  // namespace crush
