// crush benchmarks: the time and launch count of every Kokkos kernel, by its name, through the
// Kokkos Tools callbacks (no external tool library needed). On an asynchronous backend (CUDA) each
// kernel is fenced at its start and end so that its time is its own; on the host backends the end
// callback already comes after the kernel finished. Measurement only: it adds a call and a clock
// read per launch, so the totals are a little above an untimed run's.
#pragma once
#include <string>
#include <vector>

namespace crush_bench {

struct KernelTime {
  std::string name;
  long long launches = 0;
  double seconds = 0.0;
};

// start timing every kernel from now (installs the callbacks on first use; later calls start over)
void kernel_timer_start();
// what was timed since the start, the costliest first
std::vector<KernelTime> kernel_timer_results();
// stop timing (the callbacks stay installed but record nothing)
void kernel_timer_stop();

}  // namespace crush_bench
