// The machine's per-core vector arithmetic throughput, for the compute floor next to the
// bandwidth floor (docs/performance.md "Compute floor"): independent chains of the host pack
// type (8 doubles on AVX-512), one thread. Counters: pack operations per second (a pack op is
// kSimdWidth lane ops); divide by the clock for ops per cycle.
#include <benchmark/benchmark.h>

#include "core/simd.hpp"

#if CRUSH_HOST_SIMD
namespace {
using crush::VReal;
constexpr int kChains = 16;  // enough independent chains to hide each unit's latency

template <class Op>
void pack_throughput(benchmark::State& st, Op op, int ops_per_chain) {
  VReal a[kChains];
  for (int j = 0; j < kChains; ++j) a[j] = crush::splat(1.0 + 0.01 * j);
  const long n = 1L << 16;
  for (auto _ : st) {
    for (long i = 0; i < n; ++i)
      for (int j = 0; j < kChains; ++j) a[j] = op(a[j]);
    benchmark::DoNotOptimize(a[0]);  // (in registers inside the loop; kept alive here)
  }
  for (int j = 0; j < kChains; ++j) benchmark::DoNotOptimize(a[j]);
  st.counters["pack_ops_per_s"] =
      benchmark::Counter(static_cast<double>(n) * kChains * ops_per_chain * st.iterations(), benchmark::Counter::kIsRate);
  st.counters["lanes"] = crush::kSimdWidth;
}
}  // namespace

static void BM_Machine_PackMulAdd(benchmark::State& st) {  // one multiply and one add per step
  const VReal b = crush::splat(0.9999999), c = crush::splat(1.0e-9);
  pack_throughput(st, [=](VReal x) { return x * b + c; }, 2);
}
static void BM_Machine_PackDiv(benchmark::State& st) {
  const VReal b = crush::splat(1.0000001);
  pack_throughput(st, [=](VReal x) { return b / x; }, 1);
}
static void BM_Machine_PackSqrt(benchmark::State& st) {
  const VReal b = crush::splat(1.0000001);
  pack_throughput(st, [=](VReal x) { return crush::vsqrt(x * b); }, 1);
}
BENCHMARK(BM_Machine_PackMulAdd)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Machine_PackDiv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Machine_PackSqrt)->Unit(benchmark::kMillisecond);
#endif
