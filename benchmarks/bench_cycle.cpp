// The whole hydro cycle on Sedov-like meshes of ~1e4, 1e5, 1e6 zones (and PENNANT's 540^2).
#include <benchmark/benchmark.h>

#include "bench_problem.hpp"
#include "integrator.hpp"

static void BM_Cycle_Sedov(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  crush::Problem P = crush_bench::sedov_problem(n);
  double dt;
  crush_bench::warm_up(P, 20, dt);
  const double dt_fixed = 0.5 * dt;  // a fixed, stable dt: every iteration does the same work
  for (auto _ : st) {
    const crush::DtCandidate c = crush::hydro_cycle(P.mesh, P.zs, P.hp, dt_fixed);
    benchmark::DoNotOptimize(c.dt);
    Kokkos::fence();
  }
  st.counters["zones"] = P.mesh.num_zones;
  st.counters["zone_cycles_per_s"] =
      benchmark::Counter(static_cast<double>(P.mesh.num_zones) * st.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Cycle_Sedov)->Arg(100)->Arg(316)->Arg(540)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();
