// crush_phases: where a cycle's time goes, kernel by kernel -- launches and milliseconds per cycle
// of every Kokkos kernel, the contact's kernels apart from the rest, as the rows of the per-phase
// table in docs/performance.md.
//   crush_phases pack N [CYCLES] [kinematic|penalty] [key=value ...]   the dense N x N grain pack
//                                                      (bench_contact's), contact keys to try
//   crush_phases deck FILE CYCLES [key=value ...]      a deck run for CYCLES cycles (into a scratch
//                                                      folder, deleted after; its setup untimed)
// Threads as any Kokkos program: OMP_NUM_THREADS. Check that the machine is idle first.
#include <Kokkos_Core.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "contact/contact.hpp"
#include "deck/deck.hpp"
#include "grain_pack.hpp"
#include "hydro/integrator.hpp"
#include "kernel_timer.hpp"
#include "run/run.hpp"
#include "setup/problem.hpp"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: crush_phases pack N [CYCLES] [kinematic|penalty] [iterations=N sweep_tolerance=X relaxation=X accelerated=1]\n"
               "       crush_phases deck FILE CYCLES [key=value ...]\n"
               "       crush_phases pack-deck N   (the pack's deck on stdout: a whole run of it, over ranks too)\n");
  return 2;
}

void report(const char* what, long long cycles, double wall, long long zones) {
  const auto r = crush_bench::kernel_timer_results();
  double contact = 0.0, all = 0.0;
  long long contact_launches = 0, launches = 0;
  for (const auto& k : r) {
    all += k.seconds, launches += k.launches;
    if (k.name.find("contact") != std::string::npos) contact += k.seconds, contact_launches += k.launches;
  }
  const double c = static_cast<double>(cycles);
  std::printf("# %s: %lld cycles, %lld zones, %d threads, wall %.3f s (%.3f ms a cycle)\n", what, cycles, zones,
              Kokkos::DefaultExecutionSpace().concurrency(), wall, 1e3 * wall / c);
  std::printf("| kernel | launches / cycle | ms / cycle | %% of kernel time |\n|---|---|---|---|\n");
  for (const auto& k : r) {
    if (k.launches < cycles / 10) continue;  // setup and occasional kernels: in the totals only
    std::printf("| %s | %.2f | %.4f | %.1f |\n", k.name.c_str(), k.launches / c, 1e3 * k.seconds / c,
                100.0 * k.seconds / all);
  }
  std::printf("| **contact kernels** | %.1f | %.3f | %.1f |\n", contact_launches / c, 1e3 * contact / c,
              100.0 * contact / all);
  std::printf("| **all kernels** | %.1f | %.3f | 100 |\n", launches / c, 1e3 * all / c);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "pack-deck") {  // the deck only, before Kokkos (which prints)
    const int n = std::atoi(argv[2]);
    if (n < 1) return usage();
    std::fputs(crush_bench::dense_pack_deck(n).c_str(), stdout);
    return 0;
  }
  Kokkos::ScopeGuard guard(argc, argv);
  if (argc < 3) return usage();
  const std::string mode = argv[1];
  using Clock = std::chrono::steady_clock;
  if (mode == "pack") {
    const int n = std::atoi(argv[2]);
    const long long cycles = argc > 3 ? std::atoll(argv[3]) : 40;
    const std::string method = argc > 4 ? argv[4] : "kinematic";
    // then contact keys to try: iterations=N sweep_tolerance=X relaxation=X
    if (n < 1 || cycles < 1 || (method != "kinematic" && method != "penalty")) return usage();
    crush_bench::GrainPack& g = crush_bench::grains(n);
    crush::HydroCycle cycle;
    crush::ContactParams params = g.P.contact;
    params.method = method == "penalty" ? crush::kContactPenalty : crush::kContactKinematic;
    for (int i = 5; i < argc; ++i) {
      const std::string a = argv[i];
      const auto eq = a.find('=');
      if (eq == std::string::npos) return usage();
      const std::string k = a.substr(0, eq);
      const double v = std::atof(a.c_str() + eq + 1);
      if (k == "iterations") params.iterations = static_cast<int>(v);
      else if (k == "sweep_tolerance") params.sweep_tolerance = v;
      else if (k == "relaxation") params.relaxation = v;
      else if (k == "accelerated") params.solver = v != 0.0 ? crush::kSweepAccelerated : crush::kSweepJacobi;
      else return usage();
    }
    auto owned = std::make_unique<crush::Contact>(g.P.mesh, g.P.surface, params);
    const crush::Contact* contact = owned.get();
    cycle.add(std::move(owned));
    const double dt = 0.5 * g.dt;
    for (int c = 0; c < 4; ++c) cycle.step(g.P.mesh, g.P.zs, g.P.hp, dt);  // first-touch, as the benchmark
    Kokkos::fence();
    crush_bench::kernel_timer_start();
    const auto t0 = Clock::now();
    for (long long c = 0; c < cycles; ++c) cycle.step(g.P.mesh, g.P.zs, g.P.hp, dt);
    Kokkos::fence();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    crush_bench::kernel_timer_stop();
    const std::string what = "pack " + std::to_string(n) + "x" + std::to_string(n) + ", " + method;
    report(what.c_str(), cycles, wall, g.P.mesh.num_zones);
    const auto& cs = static_cast<const crush::Contact*>(contact)->stats();
    std::printf("# sweeps a step %.2f (at most %d), rebound sweeps a step %.2f, pairs that push %d, deepest overlap %.3g cm\n",
                cs.sweep_steps ? double(cs.sweeps) / cs.sweep_steps : 0.0, cs.max_sweeps,
                cs.rebound_steps ? double(cs.rebound_sweeps) / cs.rebound_steps : 0.0, cs.active, cs.max_penetration);
    return 0;
  }
  if (mode == "deck" && argc >= 4) {
    const std::string file = argv[2];
    const long long cycles = std::atoll(argv[3]);
    if (cycles < 1) return usage();
    std::vector<std::string> sets = {"time.max_cycles=" + std::to_string(cycles), "output.snapshot_times=[]"};
    for (int i = 4; i < argc; ++i) sets.push_back(argv[i]);
    const crush::Deck deck = crush::Deck::load(file, sets);
    crush::Problem P = crush::build_problem(deck);
    char tmpl[] = "/tmp/crush_phases_XXXXXX";
    if (!mkdtemp(tmpl)) return 6;
    crush::RunOptions opt;
    opt.dir = tmpl;
    opt.quiet = true;
    crush_bench::kernel_timer_start();
    const auto t0 = Clock::now();
    const crush::RunResult r = crush::run_problem(P, deck, opt);
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    crush_bench::kernel_timer_stop();
    std::filesystem::remove_all(tmpl);
    report(file.c_str(), r.cycles, wall, P.mesh.num_zones);
    return r.exit_code;
  }
  return usage();
}
