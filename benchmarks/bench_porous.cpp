// The Menikoff-Kober EOS kernel alone, over states taken from a real compaction run (every
// zone-solve that iterated while a piston drove a compaction wave through MK sugar, replicated to
// 2^20 solves), and the whole cycle on a porous strip.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "deck/deck.hpp"
#include "hydro/integrator.hpp"
#include "bench_problem.hpp"
#include "setup/problem.hpp"

namespace {

std::string read_deck() {
  std::ifstream in(std::string(CRUSH_SOURCE_DIR) + "/inputs/verification/mk_piston.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct SolveSet {
  crush::View1<double> rho, e, chi_old, p, chi;
  crush::View1<int> iters;
  crush::Material mat;
  double mean_iters = 0;
  int max_iters = 0;
};

SolveSet& solve_set() {
  static SolveSet* S = nullptr;
  if (S) return *S;
  S = new SolveSet;
  crush::Problem P = crush::build_problem(crush::Deck::from_string(read_deck(), "mk_piston"));
  S->mat = P.materials[0];
  crush::DtVote c = crush::zone_init(P.mesh, P.zs, P.hp);
  double dt = 0.1 * c.dt;
  std::vector<double> r, e, x;
  for (int cyc = 0; cyc < 3000 && r.size() < 200000; ++cyc) {
    auto chi0 = Kokkos::create_mirror(Kokkos::HostSpace(), P.zs.zone_chi); Kokkos::deep_copy(chi0, P.zs.zone_chi);
    c = crush::hydro_cycle(P.mesh, P.zs, P.hp, dt);
    dt = std::min(c.dt, 1.2 * dt);
    if (cyc % 5) continue;
    auto hr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.zs.zone_rho);
    auto he = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.zs.zone_e);
    auto hi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.zs.zone_iters);
    for (int z = 0; z < P.mesh.num_zones; ++z)
      if (hi(z) > 0) r.push_back(hr(z)), e.push_back(he(z)), x.push_back(chi0(z));
  }
  const int n = 1 << 20;
  S->rho = crush::View1<double>("rho", n), S->e = crush::View1<double>("e", n);
  S->chi_old = crush::View1<double>("chi_old", n), S->p = crush::View1<double>("p", n);
  S->chi = crush::View1<double>("chi", n), S->iters = crush::View1<int>("iters", n);
  auto hr = Kokkos::create_mirror_view(S->rho);
  auto he = Kokkos::create_mirror_view(S->e);
  auto hx = Kokkos::create_mirror_view(S->chi_old);
  for (int i = 0; i < n; ++i) hr(i) = r[i % r.size()], he(i) = e[i % r.size()], hx(i) = x[i % r.size()];
  Kokkos::deep_copy(S->rho, hr);
  Kokkos::deep_copy(S->e, he);
  Kokkos::deep_copy(S->chi_old, hx);
  return *S;
}

// as the cycle runs it: on the host backends in SIMD packs of consecutive states (the lanes of a
// pack iterate in lock step, so a pack costs as much as its slowest lane), else one per thread
// (tau > 0: rate-dependent, relaxed over a step dt; tau = 0: the rate-independent solve)
void mk_solve(const SolveSet& S, double tau, double dt) {
  const auto rho = S.rho, e = S.e, chi_old = S.chi_old, p = S.p, chi = S.chi;
  const auto iters = S.iters;
  crush::Material mat = S.mat;
  mat.porous.tau = tau;
  const int n = static_cast<int>(rho.extent(0));
#if CRUSH_HOST_SIMD
  using crush::VReal;
  constexpr int W = crush::kSimdWidth;
  Kokkos::parallel_for("bench::mk_solve", crush::zone_policy((n + W - 1) / W),
                       KOKKOS_LAMBDA(const int b) {
                         using IO = crush::ZoneIO<VReal>;
                         const int z0 = b * W;
                         const crush::MaterialResultT<VReal> r =
                             crush::material_update(mat, IO::load(rho, z0, n), IO::load(e, z0, n), IO::load(chi_old, z0, n), dt);
                         IO::store(p, z0, n, r.p);
                         IO::store(chi, z0, n, r.chi);
                         IO::store_int(iters, z0, n, r.iters);
                       });
#else
  Kokkos::parallel_for("bench::mk_solve", crush::RangePolicy(0, n), KOKKOS_LAMBDA(const int i) {
    const crush::MaterialResult r = crush::material_update(mat, rho(i), e(i), chi_old(i), dt);
    p(i) = r.p;
    chi(i) = r.chi;
    iters(i) = r.iters;
  });
#endif
}
}  // namespace

static void mk_solve_bench(benchmark::State& st, double tau) {
  SolveSet& S = solve_set();
  for (auto _ : st) {
    mk_solve(S, tau, 0.002);  // dt 0.002 us: the sugar strip's (20 um zones)
    Kokkos::fence();
  }
  auto hi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), S.iters);
  double sum = 0;
  int mx = 0;
  for (size_t i = 0; i < hi.extent(0); ++i) sum += hi(i), mx = std::max(mx, hi(i));
  const double n = static_cast<double>(S.rho.extent(0));
  st.counters["zone_solves_per_s"] = benchmark::Counter(n * st.iterations(), benchmark::Counter::kIsRate);
  st.counters["mean_iters"] = sum / n;
  st.counters["max_iters"] = mx;
}
static void BM_Kernel_MKSolve(benchmark::State& st) { mk_solve_bench(st, 0.0); }
BENCHMARK(BM_Kernel_MKSolve)->Unit(benchmark::kMillisecond)->UseRealTime();
// rate-dependent compaction (tau 0.005 us, the relaxed sugar case's): the same solve, then the
// relaxation and one more residual at the relaxed chi
static void BM_Kernel_MKSolveRelaxed(benchmark::State& st) { mk_solve_bench(st, 0.005); }
BENCHMARK(BM_Kernel_MKSolveRelaxed)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_Cycle_PorousStrip(benchmark::State& st) {
  // ~3e5 zones: 3000 x 100 MK sugar strip with a piston at 0.02 cm/us, after 400 cycles
  crush::Problem P = crush::build_problem(crush::Deck::from_string(
      read_deck(), "mk_strip", {"mesh.blocks.stack.sugar.nx=3000", "mesh.blocks.ny=100", "mesh.blocks.height=0.1"}));
  crush_bench::time_cycles(st, P, 400);
}
BENCHMARK(BM_Cycle_PorousStrip)->Unit(benchmark::kMillisecond)->UseRealTime();

// the paper's continuum sugar on an nx x ny strip: Mie-Grueneisen + MK chi solve + J2 with Y(P)
// (tau > 0: with rate-dependent compaction)
static crush::Problem sugar_strip(int nx, int ny, double tau = 0.0) {
  return crush::build_problem(crush::Deck::from_string(
      read_deck(), "sugar_strip",
      {"mesh.blocks.stack.sugar.nx=" + std::to_string(nx), "mesh.blocks.ny=" + std::to_string(ny),
       "materials.sugar.porous.menikoff_kober.relaxation_time=" + std::to_string(tau),
       "mesh.blocks.height=0.1", "materials.sugar.strength.shear_modulus=0.1",
       "materials.sugar.strength.yield.pressure_sigmoid.b=0.132",
       "materials.sugar.strength.yield.pressure_sigmoid.c=1.9e-3",
       "materials.sugar.strength.yield.pressure_sigmoid.d=1e-4"}));
}

static void BM_Cycle_SugarStrip(benchmark::State& st) {
  // ~3e5 zones (~120 MB of fields: from DRAM)
  crush::Problem P = sugar_strip(3000, 100);
  crush_bench::time_cycles(st, P, 400);
}
BENCHMARK(BM_Cycle_SugarStrip)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_Cycle_CachedSugarStrip(benchmark::State& st) {
  // the same strip in 300 x 100 zones (3e4, ~12 MB: within one L3 slice of this VM's EPYC): if it
  // runs at the 3e5 strip's rate per zone, memory bandwidth is not what limits the full cycle
  crush::Problem P = sugar_strip(300, 100);
  crush_bench::time_cycles(st, P, 400);
}
BENCHMARK(BM_Cycle_CachedSugarStrip)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_Cycle_L2SugarStrip(benchmark::State& st) {
  // the same strip in 300 x 10 zones (3e3, ~1.2 MB: within one core's L2): the arithmetic alone,
  // without the shared L3 and DRAM of a busy VM -- the steadiest A/B of a kernel change
  crush::Problem P = sugar_strip(300, 10);
  crush_bench::time_cycles(st, P, 400);
}
BENCHMARK(BM_Cycle_L2SugarStrip)->Unit(benchmark::kMillisecond)->UseRealTime();

// the two strips above with rate-dependent compaction (tau 0.005 us)
static void BM_Cycle_SugarStripRelaxed(benchmark::State& st) {
  crush::Problem P = sugar_strip(3000, 100, 0.005);
  crush_bench::time_cycles(st, P, 400);
}
BENCHMARK(BM_Cycle_SugarStripRelaxed)->Unit(benchmark::kMillisecond)->UseRealTime();
static void BM_Cycle_L2SugarStripRelaxed(benchmark::State& st) {
  crush::Problem P = sugar_strip(300, 10, 0.005);
  crush_bench::time_cycles(st, P, 400);
}
BENCHMARK(BM_Cycle_L2SugarStripRelaxed)->Unit(benchmark::kMillisecond)->UseRealTime();
