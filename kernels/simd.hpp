// crush: the value types the per-zone device functions are written over.
// Every geometry and viscosity function is a template on its scalar type T:
//  - T = Real (double): one zone per call, as each GPU thread (and the unit tests) runs it;
//  - T = VReal: a pack of kSimdWidth doubles (GCC/Clang vector extension) holding kSimdWidth
//    consecutive zones, used by the host backends (OpenMP, Serial) only. One call then evaluates
//    that many zones in SIMD registers, which GCC does not do on its own for these loops.
// Branches are written as masks and `choose(mask, a, b)`, evaluated in the same order with the
// same operations as the scalar form, so a pack gives results bit-identical to the scalar call
// (the build never contracts to FMA: -std=c++17 implies -ffp-contract=off for GCC).
#pragma once
#include <cstring>

#include "types.hpp"

#if !defined(__CUDACC__) && !defined(KOKKOS_ENABLE_CUDA) && defined(__GNUC__)
#define CRUSH_HOST_SIMD 1
// GCC 12 warns about the deliberately undefined pass-through operand inside _mm512_sqrt_pd
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#else
#define CRUSH_HOST_SIMD 0
#endif

namespace crush {

// ---- scalar forms (device and host) ----
KOKKOS_INLINE_FUNCTION Real choose(bool m, Real a, Real b) { return m ? a : b; }
KOKKOS_INLINE_FUNCTION bool mand(bool a, bool b) { return a && b; }
KOKKOS_INLINE_FUNCTION bool mor(bool a, bool b) { return a || b; }
KOKKOS_INLINE_FUNCTION bool mnot(bool a) { return !a; }
KOKKOS_INLINE_FUNCTION bool any_of(bool m) { return m; }
KOKKOS_INLINE_FUNCTION Real vsqrt(Real x) { return kmath::sqrt(x); }
KOKKOS_INLINE_FUNCTION Real vabs(Real x) { return kmath::fabs(x); }
template <class T>  // a T with every lane x
KOKKOS_INLINE_FUNCTION T fill(Real x) {
  return x;
}

#if CRUSH_HOST_SIMD
// ---- packs of doubles for the host backends ----
#if defined(__AVX512F__)
constexpr int kSimdWidth = 8;
#elif defined(__AVX__)
constexpr int kSimdWidth = 4;
#else
constexpr int kSimdWidth = 2;
#endif
typedef Real VReal __attribute__((vector_size(sizeof(Real) * kSimdWidth)));
using VMask = decltype(VReal{} < VReal{});  // lanes all-ones (true) or zero

inline VReal splat(Real x) {  // (not 0 + x: that would turn -0 into +0)
  VReal r;
  for (int i = 0; i < kSimdWidth; ++i) r[i] = x;
  return r;
}
template <>
inline VReal fill<VReal>(Real x) {
  return splat(x);
}
inline VReal choose(VMask m, VReal a, VReal b) { return m ? a : b; }
inline VReal choose(VMask m, VReal a, Real b) { return m ? a : splat(b); }
inline VReal choose(VMask m, Real a, VReal b) { return m ? splat(a) : b; }
inline VMask mand(VMask a, VMask b) { return a & b; }
inline VMask mor(VMask a, VMask b) { return a | b; }
inline VMask mnot(VMask a) { return ~a; }
inline bool any_of(VMask m) {
  long long r = 0;
  for (int i = 0; i < kSimdWidth; ++i) r |= m[i];
  return r != 0;
}
inline VReal vsqrt(VReal x) {
#if defined(__AVX512F__)
  return (VReal)_mm512_sqrt_pd((__m512d)x);
#elif defined(__AVX__)
  return (VReal)_mm256_sqrt_pd((__m256d)x);
#else
  return (VReal)_mm_sqrt_pd((__m128d)x);
#endif
}
inline VReal vabs(VReal x) {  // clears the sign bit, exactly like fabs
  using VBits = decltype(VReal{} < VReal{});
  VBits b;
  std::memcpy(&b, &x, sizeof b);
  b &= VBits{} + 0x7fffffffffffffffLL;
  std::memcpy(&x, &b, sizeof x);
  return x;
}
// Lanes of consecutive zones [z0, z0 + kSimdWidth); a last, partial block repeats zone n - 1 in
// its surplus lanes (their results are never stored).
template <class V>
inline VReal load_lanes(const V& view, int z0, int n) {
  VReal r;
  if (z0 + kSimdWidth <= n) {
    std::memcpy(&r, view.data() + z0, sizeof r);
  } else {
    for (int i = 0; i < kSimdWidth; ++i) r[i] = view(z0 + i < n ? z0 + i : n - 1);
  }
  return r;
}
template <class V>
inline void store_lanes(const V& view, int z0, int n, const VReal& r) {
  if (z0 + kSimdWidth <= n) {
    std::memcpy(view.data() + z0, &r, sizeof r);
  } else {
    for (int i = 0; z0 + i < n; ++i) view(z0 + i) = r[i];
  }
}
#endif

}  // namespace crush
