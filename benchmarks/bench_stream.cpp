// STREAM triad a = b + s c in the same binary, so every report carries the machine's bandwidth.
#include <benchmark/benchmark.h>

#include "core/types.hpp"

static void BM_StreamTriad(benchmark::State& st) {
  const int n = 1 << 25;  // 3 x 256 MiB, far beyond cache
  crush::View1<double> a("a", n), b("b", n), c("c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  const double s = 3.0;
  for (auto _ : st) {
    Kokkos::parallel_for("bench::triad", crush::RangePolicy(0, n), KOKKOS_LAMBDA(const int i) { a(i) = b(i) + s * c(i); });
    Kokkos::fence();
  }
  st.counters["bytes_per_s"] = benchmark::Counter(3.0 * 8.0 * n * st.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StreamTriad)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
