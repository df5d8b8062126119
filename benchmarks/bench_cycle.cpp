// The whole hydro cycle on Sedov-like meshes of ~1e4, 1e5, 1e6 zones (and PENNANT's 540^2).
#include <benchmark/benchmark.h>

#include "bench_problem.hpp"
#include "hydro/integrator.hpp"

static void BM_Cycle_Sedov(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  crush::Problem P = crush_bench::sedov_problem(n);
  crush_bench::time_cycles(st, P, 20);
}
BENCHMARK(BM_Cycle_Sedov)->Arg(100)->Arg(316)->Arg(540)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same cycle with the node phase split (gather into node_fx/fy, then advance), as it runs when
// a contributor adds node forces (contact): the price of the seam, against BM_Cycle_Sedov/540.
static void BM_Cycle_SedovSplitNodes(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  crush::Problem P = crush_bench::sedov_problem(n);
  crush_bench::time_cycles(st, P, 20, true);
}
BENCHMARK(BM_Cycle_SedovSplitNodes)->Arg(540)->Unit(benchmark::kMillisecond)->UseRealTime();

// The rz cycle on the same meshes (spherical Sedov): the rz volumes, the hoop-weighted work, the
// split node phase (the rz gather sums the area masses too). The rz milestone's target: within 25% of
// BM_Cycle_Sedov's zone-cycles/s.
static void BM_Cycle_SedovRZ(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  crush::Problem P = crush_bench::sedov_problem(n, true);
  crush_bench::time_cycles(st, P, 20);
}
// The planar cycle with the edge viscosity and its limiter (the limiter's own pass over the zone
// edges, then the edge forces), against BM_Cycle_Sedov's tensor viscosity.
static void BM_Cycle_SedovEdgeLimited(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  crush::Problem P = crush_bench::sedov_problem(n, false, "viscosity: edge, edge_limiter: true");
  crush_bench::time_cycles(st, P, 20);
}
BENCHMARK(BM_Cycle_SedovEdgeLimited)->Arg(316)->Arg(540)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Cycle_SedovRZ)->Arg(100)->Arg(316)->Arg(540)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();
