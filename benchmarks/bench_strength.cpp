// The strength update alone (rotation, elastic trial, radial return) over 2^20 zones with
// velocity gradients that keep half of them plastic, and the whole cycle on an elastic-plastic
// strip (~3e5 zones, Mie-Grueneisen + J2) after the two-wave structure has formed.
#include <benchmark/benchmark.h>

#include <fstream>
#include <random>
#include <sstream>

#include "deck/deck.hpp"
#include "hydro/integrator.hpp"
#include "bench_problem.hpp"
#include "setup/problem.hpp"
#include "materials/strength.hpp"

namespace {
struct StrengthSet {
  crush::View1<double> sxx, syy, sxy, eps, p, dudx, dudy, dvdx, dvdy;
  crush::StrengthParams m;
};
StrengthSet& strength_set() {
  static StrengthSet* S = nullptr;
  if (S) return *S;
  S = new StrengthSet;
  const int n = 1 << 20;
  S->m.type = crush::kYieldPressure, S->m.G = 0.1, S->m.b = 0.132, S->m.c = 1.9e-3, S->m.d = 1e-4;
  crush::View1<double>* all[] = {&S->sxx, &S->syy, &S->sxy, &S->eps, &S->p, &S->dudx, &S->dudy, &S->dvdx, &S->dvdy};
  for (auto* v : all) *v = crush::View1<double>("s", n);
  std::mt19937 g(3);
  std::uniform_real_distribution<double> d(-1, 1);
  auto fill = [&](crush::View1<double>& v, double a, double b) {
    auto h = Kokkos::create_mirror_view(v);
    for (int i = 0; i < n; ++i) h(i) = a + b * d(g);
    Kokkos::deep_copy(v, h);
  };
  fill(S->sxx, 0, 2e-3), fill(S->syy, 0, 2e-3), fill(S->sxy, 0, 1e-3), fill(S->p, 2e-3, 1e-3);
  fill(S->dudx, -0.05, 0.05), fill(S->dudy, 0, 0.02), fill(S->dvdx, 0, 0.02), fill(S->dvdy, 0, 0.01);
  return *S;
}
// on the host backends in SIMD packs of consecutive zones, as the cycle runs it
template <class T>
KOKKOS_INLINE_FUNCTION void strength_zones(const StrengthSet& S, const crush::StrengthParams& m, double dt, int z0, int n) {
  using IO = crush::ZoneIO<T>;
  const crush::DevStressT<T> s{IO::load(S.sxx, z0, n), IO::load(S.syy, z0, n), IO::load(S.sxy, z0, n)};
  const crush::VelGradT<T> g{IO::load(S.dudx, z0, n), IO::load(S.dudy, z0, n), IO::load(S.dvdx, z0, n),
                             IO::load(S.dvdy, z0, n)};
  const T eps = IO::load(S.eps, z0, n);
  const crush::ReturnResultT<T> r = crush::strength_update(m, s, g, dt, IO::load(S.p, z0, n), eps);
  IO::store(S.sxx, z0, n, r.s.xx), IO::store(S.syy, z0, n, r.s.yy), IO::store(S.sxy, z0, n, r.s.xy);
  IO::store(S.eps, z0, n, eps + r.deps_p);
}
void strength_kernel(const StrengthSet& S, double dt) {
  const StrengthSet set = S;
  const crush::StrengthParams m = S.m;
  const int n = static_cast<int>(S.sxx.extent(0));
#if CRUSH_HOST_SIMD
  constexpr int W = crush::kSimdWidth;
  Kokkos::parallel_for("bench::strength", crush::zone_policy((n + W - 1) / W),
                       KOKKOS_LAMBDA(const int b) { strength_zones<crush::VReal>(set, m, dt, b * W, n); });
#else
  Kokkos::parallel_for("bench::strength", crush::RangePolicy(0, n),
                       KOKKOS_LAMBDA(const int i) { strength_zones<double>(set, m, dt, i, n); });
#endif
}
}  // namespace

static void BM_Kernel_Strength(benchmark::State& st) {
  StrengthSet& S = strength_set();
  for (auto _ : st) {
    strength_kernel(S, 1e-3);
    Kokkos::fence();
  }
  st.counters["zone_cycles_per_s"] =
      benchmark::Counter(static_cast<double>(S.sxx.extent(0)) * st.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Kernel_Strength)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_Cycle_StrengthStrip(benchmark::State& st) {
  std::ifstream in(std::string(CRUSH_SOURCE_DIR) + "/inputs/verification/ep_piston.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  crush::Problem P = crush::build_problem(crush::Deck::from_string(
      ss.str(), "ep_strip", {"mesh.blocks.stack.bar.nx=3000", "mesh.blocks.ny=100", "mesh.blocks.height=0.0833"}));
  crush_bench::time_cycles(st, P, 400);
}
BENCHMARK(BM_Cycle_StrengthStrip)->Unit(benchmark::kMillisecond)->UseRealTime();
