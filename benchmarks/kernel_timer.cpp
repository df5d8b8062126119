// crush benchmarks: kernel times through the Kokkos Tools callbacks (see kernel_timer.hpp).
#include "kernel_timer.hpp"

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>

namespace crush_bench {

namespace {
using Clock = std::chrono::steady_clock;
struct Open {
  std::string name;  // copied: a label may be a temporary's
  Clock::time_point t0;
};
bool recording = false, installed = false;
std::vector<Open> open_kernels;              // indexed by the kernel id the begin callback hands out
std::map<std::string, KernelTime> totals;    // by name

bool asynchronous() {
#if defined(KOKKOS_ENABLE_CUDA) || defined(KOKKOS_ENABLE_HIP)
  return true;
#else
  return false;
#endif
}

void begin(const char* name, const uint32_t, uint64_t* id) {
  if (!recording) {
    *id = UINT64_MAX;
    return;
  }
  if (asynchronous()) Kokkos::fence();
  *id = open_kernels.size();
  open_kernels.push_back(Open{std::string(name), Clock::now()});
}
void end(const uint64_t id) {
  if (id == UINT64_MAX || id >= open_kernels.size()) return;
  if (asynchronous()) Kokkos::fence();
  const Open& o = open_kernels[id];
  KernelTime& k = totals[o.name];
  if (k.name.empty()) k.name = o.name;
  ++k.launches;
  k.seconds += std::chrono::duration<double>(Clock::now() - o.t0).count();
  if (id + 1 == open_kernels.size()) open_kernels.pop_back();  // kernels do not nest on the host
}
}  // namespace

void kernel_timer_start() {
  namespace kt = Kokkos::Tools::Experimental;
  if (!installed) {
    kt::set_begin_parallel_for_callback(begin);
    kt::set_end_parallel_for_callback(end);
    kt::set_begin_parallel_reduce_callback(begin);
    kt::set_end_parallel_reduce_callback(end);
    kt::set_begin_parallel_scan_callback(begin);
    kt::set_end_parallel_scan_callback(end);
    installed = true;
  }
  totals.clear();
  open_kernels.clear();
  recording = true;
}

void kernel_timer_stop() { recording = false; }

std::vector<KernelTime> kernel_timer_results() {
  std::vector<KernelTime> r;
  for (const auto& kv : totals) r.push_back(kv.second);
  std::sort(r.begin(), r.end(), [](const KernelTime& a, const KernelTime& b) { return a.seconds > b.seconds; });
  return r;
}

}  // namespace crush_bench
