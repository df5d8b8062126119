// crush: one place for the scalar type, execution/memory spaces and View aliases.
// Naming scheme (used everywhere): the entity comes first (node_, zone_, corner_), the
// time level last where it matters (_0 start of step, _h half step, none = end of step).
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>

namespace crush {

// Kokkos' math functions moved from Kokkos::Experimental to Kokkos in 3.7; crush supports both.
#if KOKKOS_VERSION >= 30700
namespace kmath = ::Kokkos;
#else
namespace kmath = ::Kokkos::Experimental;
#endif

using Real = double;
using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;
using HostSpace = Kokkos::HostSpace;

// 1D fields over one entity, contiguous (structure of arrays).
template <class T>
using View1 = Kokkos::View<T*, Kokkos::LayoutRight, MemSpace>;
// zone -> 4 node ids, counter-clockwise; the 4 ids of a zone are contiguous.
using ZoneNodes = Kokkos::View<int* [4], Kokkos::LayoutRight, MemSpace>;

template <class T>
using ConstView1 = Kokkos::View<const T*, Kokkos::LayoutRight, MemSpace>;
template <class T>
using RandomView1 =
    Kokkos::View<const T*, Kokkos::LayoutRight, MemSpace, Kokkos::MemoryTraits<Kokkos::RandomAccess>>;

using RangePolicy = Kokkos::RangePolicy<ExecSpace>;
// The zone loops of the cycle are scheduled dynamically, a chunk of iterations at a time: their
// cost per zone varies by an order of magnitude (a compressing corner's viscosity, a compacting
// zone's chi iterations, a yielding zone's return), and with static halves one thread waited
// for the other at every launch (14% of the sugar-strip cycle on 2 threads). Results do not
// depend on the schedule: every zone writes only its own data, and the dt reduction breaks ties
// by zone. (On a GPU the schedule is ignored.)
// Chunks of at most 64 iterations, and at least 8 chunks per thread, so a small mesh is not
// split into a few unequal chunks.
using ZonePolicy = Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Dynamic>>;
inline ZonePolicy zone_policy(int n) {
  const int per = n / (8 * ExecSpace().concurrency());
  return ZonePolicy(0, n, Kokkos::ChunkSize(per < 1 ? 1 : (per > 64 ? 64 : per)));
}

constexpr Real kTiny = 1.0e-300;

// A loop over the 4 corners of a zone that the CPU compiler should evaluate in one SIMD register
// (OpenMP's `simd`; nothing on a GPU, where each zone is a thread already).
#if defined(_OPENMP) && !defined(__CUDA_ARCH__) && !defined(__CUDACC__)
#define CRUSH_SIMD _Pragma("omp simd")
#else
#define CRUSH_SIMD
#endif

// Unroll the 4-corner loop that follows (GCC keeps a large loop body rolled; nvcc's own pragma).
#if defined(__CUDACC__)
#define CRUSH_UNROLL4 _Pragma("unroll 4")
#elif defined(__GNUC__) && !defined(__clang__)
#define CRUSH_UNROLL4 _Pragma("GCC unroll 4")
#elif defined(__clang__)
#define CRUSH_UNROLL4 _Pragma("clang loop unroll_count(4)")
#else
#define CRUSH_UNROLL4
#endif

}  // namespace crush
