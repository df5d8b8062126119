#include "run.hpp"
#include "exit_codes.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <limits>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

#include "boundary_work.hpp"
#include "contact.hpp"
#include "h5io.hpp"
#include "overlap.hpp"
#include "metrics.hpp"
#include "pressure_boundary.hpp"
#include "output.hpp"

namespace crush {

const char* failure_name(int f) {
  static const char* names[] = {"none", "zone with non-positive volume (inverted zone)",
                                "zone with a non-positive corner volume (tangled corner)",
                                "NaN or Inf in the zone state", "EOS evaluated outside its range",
                                "porous solve did not converge",
                                "tangled zone (a side of non-positive height: its edges cross)"};
  return (f >= 0 && f < kNumFailures) ? names[f] : "?";
}

namespace {

const char* limiter_name(int l) { return dt_cause_name(l); }

// Records gauge velocities on the device (each gauge the weighted sum over its nodes, in their
// order: a point gauge's one node is copied exactly); copies to the host in chunks.
class GaugeRecorder {
 public:
  GaugeRecorder(const Problem& P, int chunk = 512) : ng_(static_cast<int>(P.gauges.size())), chunk_(chunk) {
    int total = 0;
    for (const auto& g : P.gauges) total += static_cast<int>(g.nodes.size());
    off_ = View1<int>("gauge_offsets", ng_ + 1);
    nodes_ = View1<int>("gauge_nodes", total);
    w_ = View1<Real>("gauge_weights", total);
    auto ho = Kokkos::create_mirror_view(off_);
    auto hn = Kokkos::create_mirror_view(nodes_);
    auto hw = Kokkos::create_mirror_view(w_);
    int k = 0;
    for (int g = 0; g < ng_; ++g) {
      ho(g) = k;
      for (size_t i = 0; i < P.gauges[g].nodes.size(); ++i, ++k) hn(k) = P.gauges[g].nodes[i], hw(k) = P.gauges[g].w[i];
    }
    ho(ng_) = k;
    Kokkos::deep_copy(off_, ho);
    Kokkos::deep_copy(nodes_, hn);
    Kokkos::deep_copy(w_, hw);
    buf_ = Kokkos::View<Real**, Kokkos::LayoutRight, MemSpace>("gauge_buffer", chunk_, 2 * (ng_ > 0 ? ng_ : 1));
    hist_.u.resize(ng_);
    hist_.v.resize(ng_);
  }
  void record(const Mesh& m, double t) {
    if (ng_ == 0) {
      hist_.t.push_back(t);
      return;
    }
    const auto off = off_;
    const auto nodes = nodes_;
    const auto w = w_;
    const auto buf = buf_;
    const auto nu = m.node_u, nv = m.node_v;
    const int row = rows_;
    Kokkos::parallel_for("crush::gauges", RangePolicy(0, ng_), KOKKOS_LAMBDA(const int g) {
      const int k0 = off(g), k1 = off(g + 1);
      Real su = nu(nodes(k0)), sv = nv(nodes(k0));
      if (k1 - k0 > 1) {
        su *= w(k0), sv *= w(k0);
        for (int k = k0 + 1; k < k1; ++k) su += w(k) * nu(nodes(k)), sv += w(k) * nv(nodes(k));
      }
      buf(row, 2 * g) = su;
      buf(row, 2 * g + 1) = sv;
    });
    times_.push_back(t);
    if (++rows_ == chunk_) flush();
  }
  const GaugeHistory& history() {
    flush();
    return hist_;
  }
  void restore(const GaugeHistory& h) {
    hist_ = h;
    rows_ = 0;
    times_.clear();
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
  View1<int> off_, nodes_;
  View1<Real> w_;
  Kokkos::View<Real**, Kokkos::LayoutRight, MemSpace> buf_;
  std::vector<double> times_;
  GaugeHistory hist_;
};

std::string backend_name() { return ExecSpace::name(); }

// SIGINT / SIGTERM: the first one asks the run loop to checkpoint and stop; the handler then
// restores the default action so that a second signal kills at once.
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) {
  g_signal = sig;
  static const char msg[] = "\n[crush] signal received: writing a checkpoint and stopping (again to kill)\n";
  ssize_t r = ::write(2, msg, sizeof msg - 1);
  (void)r;
  std::signal(sig, SIG_DFL);
}
class SignalGuard {
 public:
  explicit SignalGuard(bool on) : on_(on) {
    g_signal = 0;
    if (on_) old_int_ = std::signal(SIGINT, on_signal), old_term_ = std::signal(SIGTERM, on_signal);
  }
  ~SignalGuard() {
    if (on_) std::signal(SIGINT, old_int_), std::signal(SIGTERM, old_term_);
  }

 private:
  bool on_;
  void (*old_int_)(int) = SIG_DFL;
  void (*old_term_)(int) = SIG_DFL;
};

void inject_nan(const Problem& P) {
  const auto& f = P.fault;
  const View1<Real> v = f.nan_field == "node_u"   ? P.mesh.node_u
                        : f.nan_field == "node_x" ? P.mesh.node_x
                        : f.nan_field == "zone_e" ? P.zs.zone_e
                                                  : P.zs.zone_sxx;
  const auto sub = Kokkos::subview(v, std::make_pair(f.nan_index, f.nan_index + 1));
  Kokkos::deep_copy(sub, std::numeric_limits<Real>::quiet_NaN());
}

// Centroid of the zone's nodes that still have a finite position (a NaN failure may have hit some).
std::pair<double, double> finite_centroid(const Mesh& m, int z) {
  auto zn = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_x);
  auto y = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_y);
  double sx = 0, sy = 0;
  int k = 0;
  for (int j = 0; j < 4; ++j) {
    const int n = zn(z, j);
    if (std::isfinite(x(n)) && std::isfinite(y(n))) sx += x(n), sy += y(n), ++k;
  }
  return k ? std::make_pair(sx / k, sy / k) : std::make_pair(std::nan(""), std::nan(""));
}

// The first node with a non-finite position or velocity, for the failure report.
std::string first_bad_node(const Mesh& m) {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_x);
  auto y = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_y);
  auto u = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_u);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_v);
  for (int pass = 0; pass < 2; ++pass) {  // a bad position first: velocities go bad in its wake
    for (int n = 0; n < m.num_nodes; ++n) {
      const bool bx = !std::isfinite(x(n)) || !std::isfinite(y(n)), bu = !std::isfinite(u(n)) || !std::isfinite(v(n));
      if (pass == 0 ? bx : bu) {
        std::ostringstream o;
        o << "; node " << n << " has a non-finite " << (bx ? "position" : "velocity") << " (x " << x(n) << ", y "
          << y(n) << ", u " << u(n) << ", v " << v(n) << ")";
        return o.str();
      }
    }
  }
  return "";
}

}  // namespace

// Bodies by name (the names without an index): first and last body id and the count, for the
// pictures and for users (a grain's body id is in every snapshot).
Json body_groups_json(const Problem& P) {
  Json j = Json::object();
  for (const auto& [name, ids] : P.body_names) {
    if (name.find('[') != std::string::npos || ids.empty()) continue;
    j[name] = {{"first", *std::min_element(ids.begin(), ids.end())},
               {"last", *std::max_element(ids.begin(), ids.end())},
               {"count", ids.size()}};
  }
  return j;
}

// The geometric overlap of the bodies at every snapshot of the run (read back from the snapshot
// files, so a restarted run reports the same): an independent check on the contact.
Json snapshot_overlap_json(const Problem& P, const std::string& dir, const std::vector<SnapshotWriter::Snap>& snaps) {
  const Mesh& m = P.mesh;
  auto zb = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_body);
  auto nb = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_body);
  auto zn = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  const int nz = m.num_zones, nn = m.num_nodes;
  std::vector<int> zbv(zb.data(), zb.data() + nz), nbv(nb.data(), nb.data() + nn), znv(4 * static_cast<size_t>(nz));
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) znv[4 * z + k] = zn(z, k);
  auto s0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.surface.seg_node0);
  auto s1 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.surface.seg_node1);
  double tol = -1.0;  // overlap_tolerance x the shortest boundary segment of the first snapshot
  Json per = Json::array();
  double worst = 0.0, worst_t = 0.0;
  int worst_nodes = 0;
  for (const auto& sn : snaps) {
    std::vector<double> xy;
    try {
      xy = H5In(dir + "/" + sn.file).reals("coordinates");
    } catch (const std::exception&) {
      continue;
    }
    if (xy.size() != 2 * static_cast<size_t>(nn)) continue;
    std::vector<double> x(nn), y(nn);
    for (int n = 0; n < nn; ++n) x[n] = xy[2 * n], y[n] = xy[2 * n + 1];
    if (tol < 0) {
      double hmin = 1e300;
      for (int g = 0; g < P.surface.num_segments; ++g) hmin = std::min(hmin, std::hypot(x[s1(g)] - x[s0(g)], y[s1(g)] - y[s0(g)]));
      tol = P.overlap_tolerance * hmin;
    }
    const OverlapReport r = measure_overlap(x, y, znv, zbv, nbv, 1e-9 * tol);
    Json e = {{"t", sn.t}, {"nodes_inside", r.nodes_inside}, {"max_depth_cm", r.max_depth}};
    if (r.worst_node >= 0)
      e["deepest"] = {{"node", r.worst_node}, {"body", nbv[r.worst_node]}, {"x", x[r.worst_node]}, {"y", y[r.worst_node]},
                      {"inside_zone", r.worst_zone}, {"of_body", zbv[r.worst_zone]}};
    per.push_back(e);
    if (r.max_depth >= worst) worst = r.max_depth, worst_t = sn.t;
    worst_nodes = std::max(worst_nodes, r.nodes_inside);
  }
  Json j;
  j["tolerance_cm"] = tol;
  j["within_tolerance"] = worst <= tol;
  j["max_depth_cm"] = worst;
  j["at_t"] = worst_t;
  j["max_nodes_inside"] = worst_nodes;
  j["snapshots"] = per;
  return j;
}

RunResult run_problem(Problem& P, const Deck& deck, const RunOptions& opt, RunState* restart) {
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
  HydroCycle hydro;  // the cycle and its node-force contributors, in order (integrator.hpp)
  hydro.add(std::make_unique<BoundaryWork>(mesh));
  for (const auto& L : P.pressure_loads)  // (a restart's start time: restart->t)
    hydro.add(std::make_unique<PressureBoundary>(L.edges, L.p, L.ramp, restart ? restart->t : 0.0));
  Contact* contact = nullptr;
  if (P.contact_on) {
    auto c = std::make_unique<Contact>(mesh, P.surface, P.contact);
    contact = c.get();
    hydro.add(std::move(c));
  }
  SignalGuard signals(P.ckpt.on_signal);

  RunState rs;
  if (restart) {
    rs = *restart;
    ++rs.segment;
    gauges.restore(rs.gauges);
    snaps.restore(rs.snaps, P);
  }
  const long long cycle_start = rs.cycle;
  if (contact) contact->set_cycle(rs.cycle);
  // a count per dt cause, the contributors' registered ones included
  if (rs.limit_count.size() < static_cast<size_t>(num_dt_causes())) rs.limit_count.resize(num_dt_causes(), 0);
  int fail_code = 0;
  Gid fail_zone = -1;  // global id
  std::string fail_msg;
  R.status = "completed";
  // snapshot times already written (all of them up to rs.t on a restart)
  size_t next_snap = 0;
  while (next_snap < P.snapshot_times.size() && rs.t >= P.snapshot_times[next_snap] * (1.0 - 1e-12)) ++next_snap;

  DtChoice choice;
  if (!restart) {
    rs.cand = zone_init(mesh, zs, P.hp);
    rs.e_start = total_kinetic_energy(mesh) + total_internal_energy(zs);
    rs.dt_log = "cycle,time,dt,limiter,zone\n";  // which limit and which zone set each dt
    if (rs.cand.dt < 0.0) {
      fail_code = rs.cand.cause, fail_zone = rs.cand.id;
    } else {
      choice.dt = P.dt_init > 0.0 ? std::min(P.dt_init, rs.cand.dt) : 0.1 * rs.cand.dt;
      choice.limiter = kDtInit;
    }
    for (size_t i = 0; i < next_snap; ++i) snaps.write(P, 0.0, 0);
    gauges.record(mesh, 0.0);
  }

  // checkpoints
  const std::string ckdir = opt.dir + "/checkpoints";
  std::vector<std::string> periodic;  // periodic checkpoints, oldest first (for checkpoint.keep)
  if (restart && std::filesystem::is_directory(ckdir)) {  // those carried over from the earlier segments
    for (const auto& e : std::filesystem::directory_iterator(ckdir))
      if (checkpoint_cycle_from_name(e.path().filename().string()) >= 0) periodic.push_back(e.path().string());
    std::sort(periodic.begin(), periodic.end());
  }
  double last_ckpt_wall = 0.0;
  auto checkpoint = [&](const std::string& reason, bool is_periodic) {
    std::filesystem::create_directories(ckdir);
    rs.gauges = gauges.history();
    rs.snaps = snaps.snaps();
    CheckpointMeta meta;
    meta.deck_file = opt.deck_file;
    meta.deck_text = deck.text();
    meta.overrides = opt.overrides;
    meta.reason = reason;
    meta.run_id = opt.run_id;
    const std::string path = ckdir + "/" + checkpoint_name(rs.cycle);
    write_checkpoint(path, P, rs, meta, rs.wall_before + wall());
    R.last_checkpoint = path;
    last_ckpt_wall = wall();
    if (is_periodic) {
      periodic.push_back(path);
      while (static_cast<int>(periodic.size()) > P.ckpt.keep) {
        std::filesystem::remove(periodic.front());
        periodic.erase(periodic.begin());
      }
    }
    if (!opt.quiet)
      std::fprintf(stderr, "[crush] checkpoint %s (cycle %lld, t %.6g, %s)\n", path.c_str(), rs.cycle, rs.t,
                   reason.c_str());
  };

  double last_progress = 0.0;
  bool done = fail_code != 0;
  char dt_line[160];
  while (!done) {
    if (rs.cycle > 0) {
      // after a step (or on entry after a restart): stop tests, checkpoints, the next dt
      if (rs.t >= P.t_end * (1.0 - 1e-14)) break;
      if (rs.cycle >= P.max_cycles) {
        R.status = "max_cycles";
        break;
      }
      if (g_signal != 0) {
        R.status = "interrupted";
        R.exit_code = 128 + g_signal;
        R.message = std::string("interrupted by ") + (g_signal == SIGINT ? "SIGINT" : "SIGTERM");
        checkpoint(g_signal == SIGINT ? "SIGINT" : "SIGTERM", false);
        break;
      }
      if (rs.cycle > cycle_start) {
        const bool by_cycle = P.ckpt.every_cycles > 0 && rs.cycle % P.ckpt.every_cycles == 0;
        const bool by_wall = P.ckpt.every_seconds > 0.0 && wall() - last_ckpt_wall >= P.ckpt.every_seconds;
        if (by_cycle || by_wall) checkpoint(by_cycle ? "every_cycles" : "every_seconds", true);
      }
      const double stop =
          next_snap < P.snapshot_times.size() ? std::min(P.snapshot_times[next_snap], P.t_end) : P.t_end;
      choice = choose_dt(rs.cand, rs.dt_last, rs.t, stop, P.sc);
      if (choice.dt < P.dt_min && choice.limiter != kDtEnd) {
        char b[160];  // %g: 1e-13 is not "0.000000"
        std::snprintf(b, sizeof b, "time step collapsed: dt %.6g us < time.dt_min %.6g us", choice.dt, P.dt_min);
        fail_msg = std::string(b) + " (limited by " + limiter_name(choice.limiter) + ")";
        fail_zone = choice.id;
        break;
      }
      if (!opt.quiet && P.progress_interval > 0.0 && wall() - last_progress >= P.progress_interval) {
        last_progress = wall();
        const double t_seg0 = restart ? restart->t : 0.0;
        const double eta = rs.t > t_seg0 ? last_progress * (P.t_end - rs.t) / (rs.t - t_seg0) : 0.0;
        std::fprintf(stderr,
                     "[crush] cycle %lld  t %.6g / %.6g (%.1f%%)  dt %.3g (%s%s)  elapsed %.1f s  left ~%.1f s\n",
                     rs.cycle, rs.t, P.t_end, 100.0 * rs.t / P.t_end, choice.dt, limiter_name(choice.limiter),
                     choice.id >= 0 ? (" zone " + std::to_string(choice.id)).c_str() : "",
                     rs.wall_before + last_progress, eta);
      }
    }
    const double dt = choice.dt;
    std::snprintf(dt_line, sizeof dt_line, "%lld,%.17g,%.17g,%s,%lld\n", rs.cycle + 1, rs.t, dt,
                  limiter_name(choice.limiter), static_cast<long long>(choice.id));
    rs.dt_log += dt_line;
    ++rs.limit_count[choice.limiter];
    if (choice.id >= 0) ++rs.limit_zone[choice.id];
    rs.cand = hydro.step(mesh, zs, P.hp, dt);
    for (const auto& c : hydro.contributors()) {
      rs.work[c->name()] += c->energy_in();
      if (fail_msg.empty()) fail_msg = c->failure();
    }
    if (!fail_msg.empty()) {
      rs.t += dt, rs.dt_last = dt, ++rs.cycle;
      break;
    }
    rs.t += dt;
    rs.dt_last = dt;
    ++rs.cycle;
    if (rs.cand.dt < 0.0) {
      fail_code = rs.cand.cause, fail_zone = rs.cand.id;
      break;
    }
    if (P.fault.nan_cycle > 0 && rs.cycle == P.fault.nan_cycle) inject_nan(P);
    if (rs.cycle % P.gauge_every == 0) gauges.record(mesh, rs.t);
    while (next_snap < P.snapshot_times.size() && rs.t >= P.snapshot_times[next_snap] * (1.0 - 1e-12)) {
      snaps.write(P, rs.t, static_cast<int>(rs.cycle));
      ++next_snap;
    }
  }
  const long long cycle = rs.cycle;
  const double t = rs.t;
  if (cycle % P.gauge_every != 0 && fail_code == 0) gauges.record(mesh, t);
  Kokkos::fence();
  if (fail_code == 0 && fail_msg.empty() && R.exit_code == 0 && P.ckpt.at_end) {
    checkpoint("end of run", false);
  }
  R.wall = wall();
  R.cycles = cycle;
  R.t = t;
  R.zone_cycles_per_s = R.wall > 0 ? static_cast<double>(cycle - cycle_start) * mesh.num_zones / R.wall : 0.0;
  const double e_end = total_kinetic_energy(mesh) + total_internal_energy(zs);
  double w_in = 0.0;  // energy the contributors put in (boundary work, ...)
  for (const auto& [name, w] : rs.work) w_in += w;
  R.energy_change = e_end - rs.e_start - w_in;
  R.energy_scale = std::max(std::fabs(rs.e_start), std::fabs(e_end));
  R.energy_rel_change = R.energy_change / std::max(R.energy_scale, 1e-300);

  // failure report
  Json fj;
  if (fail_code != 0 || !fail_msg.empty()) {
    R.exit_code = kExitRunFailed;
    R.status = "failed";
    if (fail_msg.empty()) fail_msg = failure_name(fail_code);
    const ZoneFields f = gather_zone_fields(P);
    std::ostringstream m;
    m << fail_msg << " at cycle " << cycle << ", t = " << t;
    const Gid zl = fail_zone - mesh.zone_gid_offset;  // the local zone
    if (fail_zone >= 0 && zl >= 0 && zl < mesh.num_zones) {
      const int z = static_cast<int>(zl);
      const int r = f.region[z];
      const auto [zx, zy] = finite_centroid(mesh, z);
      m << ", zone " << fail_zone << " at (" << zx << ", " << zy << "), region '"
        << P.region_names[r] << "', material '" << P.material_names[P.region_material[r]] << "' (rho "
        << f.rho[z] << ", e " << f.e[z] << ", p " << f.p[z] << ", chi " << f.chi[z] << ")";
      fj["zone"] = fail_zone;
      fj["x"] = json_num(zx);
      fj["y"] = json_num(zy);
      fj["region"] = P.region_names[r];
      fj["material"] = P.material_names[P.region_material[r]];
    }
    if (fail_code == kFailNaN) m << first_bad_node(mesh);
    R.message = m.str();
    fj["cause"] = fail_msg;
    fj["cycle"] = cycle;
    fj["time"] = json_num(t);
  }
  // files
  snaps.write(P, t, static_cast<int>(cycle));  // the final (or failure) state, for ParaView
  write_final_zones_csv(opt.dir + "/final_zones.csv", P);
  write_gauges_csv(opt.dir + "/gauges.csv", P, gauges.history());
  write_file_atomic(opt.dir + "/dt_history.csv", rs.dt_log);

  Json limits = Json::object();
  for (int l = 0; l < static_cast<int>(rs.limit_count.size()); ++l) limits[limiter_name(l)] = rs.limit_count[l];
  Gid top_zone = -1;
  long long top_count = 0;
  for (const auto& [z, c] : rs.limit_zone)
    if (c > top_count) top_zone = z, top_count = c;
  Json s;
  s["status"] = R.status;
  s["title"] = P.title;
  s["deck"] = opt.deck_file;
  if (!R.message.empty()) s["message"] = R.message;
  if (R.status == "failed") s["failure"] = fj;
  s["cycles"] = cycle;
  s["final_time"] = json_num(t);
  s["wall_seconds"] = R.wall;
  s["wall_seconds_total"] = rs.wall_before + R.wall;
  s["restarts"] = rs.segment;
  if (restart) s["restarted_at_cycle"] = cycle_start;
  if (!R.last_checkpoint.empty()) s["last_checkpoint"] = R.last_checkpoint.substr(opt.dir.size() + 1);
  s["geometry"] = P.hp.geometry == kRz ? "rz" : "planar";  // rz: energies and masses per radian
  s["zones"] = mesh.num_zones;
  s["nodes"] = mesh.num_nodes;
  s["zone_cycles_per_second"] = R.zone_cycles_per_s;
  s["energy_initial"] = json_num(rs.e_start);
  s["energy_final"] = json_num(e_end);
  for (const auto& c : hydro.contributors()) s[c->name()] = json_num(rs.work[c->name()]);  // boundary_work, ...
  s["relative_energy_change"] = json_num(R.energy_rel_change);
  {  // momentum: x is exchanged only with prescribed-velocity and fixed nodes (symmetry planes and
     // frictionless walls along x push in y); y also with the symmetry planes
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_mass);
    auto hu = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_u);
    auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_v);
    double px = 0, py = 0, scale = 0;
    for (size_t n = 0; n < m.extent(0); ++n) px += m(n) * hu(n), py += m(n) * hv(n), scale += m(n) * std::fabs(hu(n));
    s["momentum_initial"] = {json_num(P.momentum0[0]), json_num(P.momentum0[1])};
    s["momentum_final"] = {json_num(px), json_num(py)};
    s["momentum_x_relative_change"] = json_num(P.momentum0[0] != 0 ? (px - P.momentum0[0]) / std::fabs(P.momentum0[0]) : px / (scale > 0 ? scale : 1.0));
  }
  s["energy_change"] = json_num(R.energy_change);
  s["dt_limiter_counts"] = limits;
  s["dt_most_limiting_zone"] = top_zone;
  s["git_hash"] = CRUSH_GIT_HASH;
  s["crush_version"] = CRUSH_VERSION;
  s["kokkos_backend"] = backend_name();
  s["threads"] = ExecSpace().concurrency();
  s["snapshots"] = snaps.count();
  s["analysis_time_zero"] = P.analysis.time_zero;
  s["gauge_metrics"] = gauge_metrics_json(P, gauges.history(), P.analysis);
  s["porosity_profile"] = porosity_profile_json(P, gather_zone_fields(P));
  if (!P.contact_note.empty()) s["contact"] = P.contact_note;
  if (P.mesh.num_bodies > 1) s["bodies"] = body_groups_json(P);
  if (contact) s["overlap"] = snapshot_overlap_json(P, opt.dir, snaps.snaps());
  if (contact) {
    const ContactStats& cs = contact->stats();
    Json cj;
    cj["capture_cm"] = contact->capture();
    cj["searches"] = cs.searches;
    cj["searches_triggered"] = cs.searches_triggered;
    cj["candidate_pairs_last_search"] = cs.candidates;
    cj["active_pairs_last_step"] = cs.active;
    cj["max_active_pairs"] = cs.max_active;
    cj["max_penetration_cm"] = cs.max_penetration;
    cj["sweeps_mean"] = cs.sweep_steps > 0 ? static_cast<double>(cs.sweeps) / cs.sweep_steps : 0.0;
    cj["sweeps_max"] = cs.max_sweeps;
    cj["rebound_sweeps_mean"] = cs.rebound_steps > 0 ? static_cast<double>(cs.rebound_sweeps) / cs.rebound_steps : 0.0;
    cj["search_seconds"] = cs.search_seconds;
    cj["enforce_seconds"] = cs.enforce_seconds;
    cj["work"] = json_num(rs.work["contact_work"]);
    s["contact"] = cj;
  }
  {
    auto im = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_iters_max);
    int mx = 0;
    for (size_t z = 0; z < im.extent(0); ++z) mx = std::max(mx, im(z));
    s["porous_max_iterations"] = mx;
  }
  write_file_atomic(opt.dir + "/summary.json", s.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  return R;
}

}  // namespace crush
