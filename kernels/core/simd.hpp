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

#include "core/types.hpp"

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
KOKKOS_INLINE_FUNCTION int choose(bool m, int a, int b) { return m ? a : b; }
KOKKOS_INLINE_FUNCTION bool choose(bool m, bool a, bool b) { return m ? a : b; }
KOKKOS_INLINE_FUNCTION long long choose(bool m, long long a, long long b) { return m ? a : b; }
KOKKOS_INLINE_FUNCTION bool visfinite(Real x) { return kmath::isfinite(x); }
template <class T>  // a T with every lane x
KOKKOS_INLINE_FUNCTION T fill(Real x) {
  return x;
}

// The mask and integer types that go with a value type: bool and int for one zone; for a pack,
// one 64-bit integer lane per zone (a mask is all ones or zero, an integer holds a count or code).
template <class T>
struct PackTraits {
  using Mask = bool;
  using Int = int;
};
template <class T>
using MaskT = typename PackTraits<T>::Mask;
template <class T>
using IntT = typename PackTraits<T>::Int;
template <class T>  // every lane b
KOKKOS_INLINE_FUNCTION MaskT<T> fill_mask(bool b) {
  return b;
}

// A scalar device function on the lanes that need it (the others are returned unchanged), so a
// pack gives the scalar bits. (exp, log, log1p are arithmetic, a whole pack at once: elementary.hpp.)
// lanes in m: f(x) for a scalar device function f; else x
template <class F>
KOKKOS_INLINE_FUNCTION Real lane_map(bool m, Real x, F f) {
  return m ? f(x) : x;
}

// Zone fields read and written by a kernel body written over T: zone z0 (T = Real), or the zones
// [z0, z0 + kSimdWidth) of a pack (of n zones in all: a partial last block is clamped).
template <class T>
struct ZoneIO {
  template <class V>
  KOKKOS_INLINE_FUNCTION static Real load(const V& v, int z, int) { return v(z); }
  template <class V>
  KOKKOS_INLINE_FUNCTION static void store(const V& v, int z, int, Real x) { v(z) = x; }
  template <class V>  // only where m
  KOKKOS_INLINE_FUNCTION static void store_if(const V& v, int z, int, bool m, Real x) {
    if (m) v(z) = x;
  }
  template <class V>  // an int field
  KOKKOS_INLINE_FUNCTION static void store_int(const V& v, int z, int, int x) { v(z) = x; }
  template <class V>  // an int field: v = max(v, x)
  KOKKOS_INLINE_FUNCTION static void max_int(const V& v, int z, int, int x) {
    if (x > v(z)) v(z) = x;
  }
};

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

// A whole pack from / to kSimdWidth consecutive doubles (unaligned), as one vector move. Not
// memcpy: GCC expands a 64-byte memcpy as two 32-byte moves where its tuning prefers 256-bit
// vectors (its Intel tunings; GCC 12 tunes this project's Xeon VM as rocketlake), and the pack
// reads back through the stack with a store-forwarding stall (27% of the zone update's samples).
inline VReal load_pack(const Real* p) {
#if defined(__AVX512F__)
  return (VReal)_mm512_loadu_pd(p);
#elif defined(__AVX__)
  return (VReal)_mm256_loadu_pd(p);
#else
  return (VReal)_mm_loadu_pd(p);
#endif
}
inline void store_pack(Real* p, VReal x) {
#if defined(__AVX512F__)
  _mm512_storeu_pd(p, (__m512d)x);
#elif defined(__AVX__)
  _mm256_storeu_pd(p, (__m256d)x);
#else
  _mm_storeu_pd(p, (__m128d)x);
#endif
}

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
inline VMask choose(VMask m, VMask a, VMask b) { return m ? a : b; }  // masks and integer lanes
inline VMask choose(VMask m, VMask a, long long b) { return m ? a : VMask{} + b; }
inline VMask choose(VMask m, long long a, VMask b) { return m ? VMask{} + a : b; }
inline VMask choose(VMask m, long long a, long long b) { return m ? VMask{} + a : VMask{} + b; }
template <>
struct PackTraits<VReal> {
  using Mask = VMask;
  using Int = VMask;
};
template <>
inline VMask fill_mask<VReal>(bool b) {
  return VMask{} - (b ? 1 : 0);
}
inline VMask mand(VMask a, VMask b) { return a & b; }
inline VMask mor(VMask a, VMask b) { return a | b; }
inline VMask mnot(VMask a) { return ~a; }
// bit i set where lane i is: one vptestmq on AVX-512 (no lane-by-lane reduction), else a loop
inline unsigned lane_bits(VMask m) {
#if defined(__AVX512F__)
  return _mm512_test_epi64_mask((__m512i)m, (__m512i)m);
#else
  unsigned r = 0;
  for (int i = 0; i < kSimdWidth; ++i) r |= (m[i] != 0 ? 1u : 0u) << i;
  return r;
#endif
}
inline bool any_of(VMask m) { return lane_bits(m) != 0; }
inline int count_of(VMask m) { return __builtin_popcount(lane_bits(m)); }  // the number of lanes set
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
inline VMask visfinite(VReal x) { return vabs(x) <= 1.7976931348623157e308; }  // false for inf, NaN
template <class F>
inline VReal lane_map(VMask m, VReal x, F f) {
  if (!any_of(m)) return x;  // (the common case: no lane needs it)
  for (int i = 0; i < kSimdWidth; ++i)
    if (m[i]) x[i] = f(x[i]);
  return x;
}

// Lanes of consecutive zones [z0, z0 + kSimdWidth); a last, partial block repeats zone n - 1 in
// its surplus lanes (their results are never stored).
template <class V>
inline VReal load_lanes(const V& view, int z0, int n) {
  VReal r;
  if (z0 + kSimdWidth <= n) {
    r = load_pack(view.data() + z0);
  } else {
    for (int i = 0; i < kSimdWidth; ++i) r[i] = view(z0 + i < n ? z0 + i : n - 1);
  }
  return r;
}
template <class V>
inline void store_lanes(const V& view, int z0, int n, const VReal& r) {
  if (z0 + kSimdWidth <= n) {
    store_pack(view.data() + z0, r);
  } else {
    for (int i = 0; z0 + i < n; ++i) view(z0 + i) = r[i];
  }
}

template <>
struct ZoneIO<VReal> {
  template <class V>
  static VReal load(const V& v, int z0, int n) { return load_lanes(v, z0, n); }
  template <class V>
  static void store(const V& v, int z0, int n, const VReal& x) { store_lanes(v, z0, n, x); }
  // (on AVX-512 a full block is one masked store, one narrowing store, one load-max-store: no
  // lane-by-lane extraction and branches on the hot path)
  template <class V>
  static void store_if(const V& v, int z0, int n, VMask m, const VReal& x) {
#if defined(__AVX512F__)
    if (z0 + kSimdWidth <= n) {
      _mm512_mask_storeu_pd(v.data() + z0, static_cast<__mmask8>(lane_bits(m)), (__m512d)x);
      return;
    }
#endif
    for (int i = 0; i < kSimdWidth && z0 + i < n; ++i)
      if (m[i]) v(z0 + i) = x[i];
  }
  template <class V>
  static void store_int(const V& v, int z0, int n, VMask x) {
#if defined(__AVX512F__)
    if (z0 + kSimdWidth <= n) {
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(v.data() + z0), _mm512_cvtepi64_epi32((__m512i)x));
      return;
    }
#endif
    for (int i = 0; i < kSimdWidth && z0 + i < n; ++i) v(z0 + i) = static_cast<int>(x[i]);
  }
  template <class V>
  static void max_int(const V& v, int z0, int n, VMask x) {
#if defined(__AVX512F__) && defined(__AVX512VL__)  // (the 256-bit compare into a mask is AVX-512VL)
    if (z0 + kSimdWidth <= n) {
      __m256i* p = reinterpret_cast<__m256i*>(v.data() + z0);
      const __m256i old = _mm256_loadu_si256(p), now = _mm512_cvtepi64_epi32((__m512i)x);
      if (_mm256_cmpgt_epi32_mask(now, old)) _mm256_storeu_si256(p, _mm256_max_epi32(old, now));  // (a rare store)
      return;
    }
#endif
    for (int i = 0; i < kSimdWidth && z0 + i < n; ++i)
      if (x[i] > v(z0 + i)) v(z0 + i) = static_cast<int>(x[i]);
  }
};

// The material of block z0 when its kSimdWidth zones share one (a full block), else -1: such a
// block runs the material functions on a pack, any other zone by zone.
template <class V>
inline int block_material(const V& zmat, int z0, int n) {
  if (z0 + kSimdWidth > n) return -1;
  const int m = zmat(z0);
#if defined(__AVX512F__) && defined(__AVX512VL__)
  const __m256i ids = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&zmat(z0)));
  return _mm256_cmpneq_epi32_mask(ids, _mm256_set1_epi32(m)) == 0 ? m : -1;
#else
  for (int i = 1; i < kSimdWidth; ++i)
    if (zmat(z0 + i) != m) return -1;
  return m;
#endif
}

// Indexed loads for the zones of one full block (z0 + kSimdWidth <= number of zones), with the
// hardware gathers where there are some (AVX2, AVX-512).
typedef int VInt __attribute__((vector_size(sizeof(int) * kSimdWidth)));
inline VInt lane_offsets(int stride) {  // {0, stride, 2 stride, ...}
  VInt r;
  for (int i = 0; i < kSimdWidth; ++i) r[i] = i * stride;
  return r;
}
// The node ids of the 4 corners of a full block's zones: id[k][i] = p[4 i + k] for p = &zn(z0, 0).
// On AVX-512 two 16-int loads and four two-source permutes (a strided gather is microcoded and
// slow on AMD Zen 4 and 5; a 512-bit store reloaded as 256-bit halves would stall store forwarding).
inline void load_corner_ids(const int* p, VInt id[4]) {
#if defined(__AVX512F__)
  const __m512i a = _mm512_loadu_si512(p), b = _mm512_loadu_si512(p + 16);
  for (int k = 0; k < 4; ++k) {
    const __m512i sel = _mm512_setr_epi32(k, k + 4, k + 8, k + 12, k + 16, k + 20, k + 24, k + 28, 0, 0, 0, 0, 0,
                                          0, 0, 0);
    id[k] = (VInt)_mm512_castsi512_si256(_mm512_permutex2var_epi32(a, sel, b));
  }
#else
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < kSimdWidth; ++i) id[k][i] = p[4 * i + k];
#endif
}
// p[idx[i]]
inline VReal gather(const Real* p, VInt idx) {
#if defined(__AVX512F__)
  return (VReal)_mm512_i32gather_pd((__m256i)idx, p, 8);
#elif defined(__AVX2__)
  return (VReal)_mm256_i32gather_pd(p, (__m128i)idx, 8);
#else
  VReal r;
  for (int i = 0; i < kSimdWidth; ++i) r[i] = p[idx[i]];
  return r;
#endif
}
// p[idx[i]], as one vector load when the ids are consecutive (most blocks of a mesh numbered
// row by row): `consecutive(idx)` is tested once per index vector.
inline bool consecutive(VInt idx) {
  const VInt expect = lane_offsets(1) + idx[0];
#if defined(__AVX512F__) && defined(__AVX512VL__)
  return _mm256_cmpneq_epi32_mask((__m256i)idx, (__m256i)expect) == 0;  // one compare into a mask
#else
  const VInt d = idx - expect;
  int r = 0;
  for (int i = 0; i < kSimdWidth; ++i) r |= d[i];
  return r == 0;
#endif
}
inline VReal gather(const Real* p, VInt idx, bool consec) {
  if (consec) {
    return load_pack(p + idx[0]);
  }
  return gather(p, idx);
}

// The 4 corners of the zones of a full block: c[k][i] = p[4 i + k] for p = &field(4 z0), and back.
// A 4 x kSimdWidth transpose in registers (GCC's __builtin_shuffle), else lane by lane.
typedef long long VI64 __attribute__((vector_size(sizeof(Real) * kSimdWidth)));
inline void load_corners(const Real* p, VReal c[4]) {
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__)
  const VReal a[4] = {load_pack(p), load_pack(p + kSimdWidth), load_pack(p + 2 * kSimdWidth),
                      load_pack(p + 3 * kSimdWidth)};
  {  // kSimdWidth 8: a[j] = corners 0-3 of zones 2j, 2j+1
    const VI64 lo = {0, 4, 8, 12, 1, 5, 9, 13}, hi = {2, 6, 10, 14, 3, 7, 11, 15};
    const VReal b0 = __builtin_shuffle(a[0], a[1], lo), b1 = __builtin_shuffle(a[0], a[1], hi);
    const VReal b2 = __builtin_shuffle(a[2], a[3], lo), b3 = __builtin_shuffle(a[2], a[3], hi);
    const VI64 first = {0, 1, 2, 3, 8, 9, 10, 11}, second = {4, 5, 6, 7, 12, 13, 14, 15};
    c[0] = __builtin_shuffle(b0, b2, first);
    c[1] = __builtin_shuffle(b0, b2, second);
    c[2] = __builtin_shuffle(b1, b3, first);
    c[3] = __builtin_shuffle(b1, b3, second);
    return;
  }
#elif defined(__GNUC__) && !defined(__clang__) && defined(__AVX__)
  const VReal a[4] = {load_pack(p), load_pack(p + kSimdWidth), load_pack(p + 2 * kSimdWidth),
                      load_pack(p + 3 * kSimdWidth)};
  {  // kSimdWidth 4: a[j] = corners 0-3 of zone j
    const VI64 lo = {0, 4, 1, 5}, hi = {2, 6, 3, 7};
    const VReal b0 = __builtin_shuffle(a[0], a[1], lo), b1 = __builtin_shuffle(a[0], a[1], hi);
    const VReal b2 = __builtin_shuffle(a[2], a[3], lo), b3 = __builtin_shuffle(a[2], a[3], hi);
    const VI64 first = {0, 1, 4, 5}, second = {2, 3, 6, 7};
    c[0] = __builtin_shuffle(b0, b2, first);
    c[1] = __builtin_shuffle(b0, b2, second);
    c[2] = __builtin_shuffle(b1, b3, first);
    c[3] = __builtin_shuffle(b1, b3, second);
    return;
  }
#endif
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < kSimdWidth; ++i) c[k][i] = p[4 * i + k];
}
inline void store_corners(Real* p, const VReal c[4]) {
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__)
  {  // kSimdWidth 8
    const VI64 lo = {0, 8, 1, 9, 2, 10, 3, 11}, hi = {4, 12, 5, 13, 6, 14, 7, 15};
    const VReal b0 = __builtin_shuffle(c[0], c[1], lo), b1 = __builtin_shuffle(c[0], c[1], hi);
    const VReal b2 = __builtin_shuffle(c[2], c[3], lo), b3 = __builtin_shuffle(c[2], c[3], hi);
    // b0 = (z0c0 z0c1 z1c0 z1c1 z2c0 z2c1 z3c0 z3c1), b2 the same for corners 2, 3
    const VI64 p0 = {0, 1, 8, 9, 2, 3, 10, 11}, p1 = {4, 5, 12, 13, 6, 7, 14, 15};
    VReal a[4] = {__builtin_shuffle(b0, b2, p0), __builtin_shuffle(b0, b2, p1), __builtin_shuffle(b1, b3, p0),
                  __builtin_shuffle(b1, b3, p1)};
    for (int j = 0; j < 4; ++j) store_pack(p + j * kSimdWidth, a[j]);
    return;
  }
#elif defined(__GNUC__) && !defined(__clang__) && defined(__AVX__)
  {  // kSimdWidth 4
    const VI64 lo = {0, 4, 1, 5}, hi = {2, 6, 3, 7};
    const VReal b0 = __builtin_shuffle(c[0], c[1], lo), b1 = __builtin_shuffle(c[0], c[1], hi);
    const VReal b2 = __builtin_shuffle(c[2], c[3], lo), b3 = __builtin_shuffle(c[2], c[3], hi);
    const VI64 first = {0, 1, 4, 5}, second = {2, 3, 6, 7};
    VReal a[4] = {__builtin_shuffle(b0, b2, first), __builtin_shuffle(b0, b2, second),
                  __builtin_shuffle(b1, b3, first), __builtin_shuffle(b1, b3, second)};
    for (int j = 0; j < 4; ++j) store_pack(p + j * kSimdWidth, a[j]);
    return;
  }
#endif
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < kSimdWidth; ++i) p[4 * i + k] = c[k][i];
}

// The node ids of the 4 corners of block z0's zones (a partial last block repeats zone n - 1),
// and whether each set is consecutive; then node and corner fields over the block.
struct BlockNodes {
  VInt id[4];
  bool consec[4];
};
template <class ZN>
inline BlockNodes block_nodes(const ZN& zn, int z0, int n) {
  BlockNodes b;
  if (z0 + kSimdWidth <= n) {
    load_corner_ids(&zn(z0, 0), b.id);
    for (int k = 0; k < 4; ++k) b.consec[k] = consecutive(b.id[k]);
  } else {
    for (int k = 0; k < 4; ++k) {
      for (int i = 0; i < kSimdWidth; ++i) b.id[k][i] = zn(z0 + i < n ? z0 + i : n - 1, k);
      b.consec[k] = false;
    }
  }
  return b;
}
// out[k][i] = field(node of corner k of zone z0 + i)
template <class V>
inline void gather_nodes(const V& field, const BlockNodes& b, VReal out[4]) {
  for (int k = 0; k < 4; ++k) out[k] = gather(field.data(), b.id[k], b.consec[k]);
}
// Software prefetch of the block kPrefetchBlocks blocks ahead of block z0 in a field of PerZone
// values per zone (1: a zone field, one line of doubles; 4: a corner field or the zone-node table).
// A zone kernel reads ~20 streams, more than the hardware stream prefetcher follows. A prefetch
// changes no value; a block past the end of the field is skipped.
#ifndef CRUSH_PREFETCH_BLOCKS
#define CRUSH_PREFETCH_BLOCKS 4
#endif
constexpr int kPrefetchBlocks = CRUSH_PREFETCH_BLOCKS;
template <int PerZone, class V>
inline void prefetch_block(const V& field, int z0) {
  const int z = z0 + kPrefetchBlocks * kSimdWidth;
  if (kPrefetchBlocks <= 0 || (z + kSimdWidth) * PerZone > static_cast<int>(field.size())) return;
  const char* p = reinterpret_cast<const char*>(field.data() + PerZone * z);
  for (int b = 0; b < PerZone * kSimdWidth * static_cast<int>(sizeof(*field.data())); b += 64) __builtin_prefetch(p + b);
}
// out[k][i] = field(4 (z0 + i) + k), a corner field
template <class V>
inline void load_corner_lanes(const V& field, int z0, int n, VReal out[4]) {
  if (z0 + kSimdWidth <= n) {
    load_corners(field.data() + 4 * z0, out);
  } else {
    for (int i = 0; i < kSimdWidth; ++i)
      for (int k = 0; k < 4; ++k) out[k][i] = field(4 * (z0 + i < n ? z0 + i : n - 1) + k);
  }
}
template <class V>
inline void store_corner_lanes(const V& field, int z0, int n, const VReal c[4]) {
  if (z0 + kSimdWidth <= n) {
    store_corners(field.data() + 4 * z0, c);
  } else {
    for (int i = 0; z0 + i < n; ++i)
      for (int k = 0; k < 4; ++k) field(4 * (z0 + i) + k) = c[k][i];
  }
}
#endif

}  // namespace crush
