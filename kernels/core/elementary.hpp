// crush: exp, log and log1p as arithmetic only (no libm), a template on the value type like every per-zone
// function (simd.hpp): one zone (T = Real, on the GPU and in the unit tests) or a host pack of
// zones. One body means every backend and every pack width gets the same bits -- libm's exp
// differs between glibc and CUDA, and a pack would otherwise make one scalar call per lane.
// exp and log within 1 ulp, log1p within 2 ulp of the correctly rounded result over the whole
// double range (tests/unit/test_elementary.cpp), subnormals included; the IEEE special values.
//
// Method (Cody & Waite's reduction, as in fdlibm): x = n ln2 + r with n = round(x / ln2) and
// |r| <= ln2/2, ln2 split in a 32-bit head (n * head exact) and a tail; e^r - 1 by its Taylor
// series to r^13 (truncation < 1e-18 relative; evaluated by Estrin's scheme), so that
// 1 + (e^r - 1) rounds once; the scale 2^n as two exact powers of two, 2^(n/2) 2^(n - n/2), so
// that neither overflows before the product does and a subnormal result is rounded once.
#pragma once
#include "core/simd.hpp"

namespace crush {

// the bits of a double and back, for one value and for a pack
KOKKOS_INLINE_FUNCTION long long real_bits(Real x) {
#if defined(__CUDA_ARCH__)
  return __double_as_longlong(x);
#else
  long long b;
  std::memcpy(&b, &x, sizeof b);
  return b;
#endif
}
KOKKOS_INLINE_FUNCTION Real bits_real(long long b) {
#if defined(__CUDA_ARCH__)
  return __longlong_as_double(b);
#else
  Real x;
  std::memcpy(&x, &b, sizeof x);
  return x;
#endif
}
#if CRUSH_HOST_SIMD
inline VMask real_bits(VReal x) {
  VMask b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
inline VReal bits_real(VMask b) {
  VReal x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}
#endif

// k << 52 without signed overflow (exp of a NaN makes a garbage k; its lanes are NaN anyway):
// the same bits as the two's-complement shift
KOKKOS_INLINE_FUNCTION long long shl52(long long k) {
  return static_cast<long long>(static_cast<unsigned long long>(k) << 52);
}
#if CRUSH_HOST_SIMD
inline VMask shl52(VMask k) {
  typedef unsigned long long VU64 __attribute__((vector_size(sizeof(VMask))));
  return (VMask)((VU64)k << 52);
}
#endif

template <class T>
KOKKOS_INLINE_FUNCTION T exp_arith(T x) {
  constexpr Real kLog2e = 1.4426950408889634;        // 1/ln 2
  constexpr Real kLn2Hi = 6.93147180369123816490e-01;  // ln 2, first 32 bits
  constexpr Real kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
  constexpr Real kShift = 6755399441055744.0;          // 1.5 * 2^52: adding it rounds to an integer
  // beyond these e^x is inf or 0 anyway; the clamp keeps n within the two-factor scale
  x = choose(x > 710.0, 710.0, x);
  x = choose(x < -746.0, -746.0, x);
  const T t = x * kLog2e + kShift;
  const T nd = t - kShift;  // n as a double, exact
  const auto n = real_bits(t) - real_bits(kShift);  // long long, or a pack of them
  const T r = (x - nd * kLn2Hi) - nd * kLn2Lo;
  // e^r - 1 = r + r^2 (1/2! + r (1/3! + ... + r / 13!))
  constexpr Real c[12] = {1.0 / 2.0,
                          1.0 / 6.0,
                          1.0 / 24.0,
                          1.0 / 120.0,
                          1.0 / 720.0,
                          1.0 / 5040.0,
                          1.0 / 40320.0,
                          1.0 / 362880.0,
                          1.0 / 3628800.0,
                          1.0 / 39916800.0,
                          1.0 / 479001600.0,
                          1.0 / 6227020800.0};
  // Estrin's scheme (pairs, then pairs of pairs): a dependency chain of 7 operations, not 24
  const T r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const T e0 = c[0] + c[1] * r, e1 = c[2] + c[3] * r, e2 = c[4] + c[5] * r;
  const T e3 = c[6] + c[7] * r, e4 = c[8] + c[9] * r, e5 = c[10] + c[11] * r;
  const T q = ((e0 + e1 * r2) + (e2 + e3 * r2) * r4) + (e4 + e5 * r2) * r8;
  const T p = 1.0 + (r + (r * r) * q);
  const auto n1 = n >> 1, n2 = n - n1;  // each within [-538, 512]: normal powers of two
  return p * bits_real(shl52(n1 + 1023)) * bits_real(shl52(n2 + 1023));
}

// a 64-bit integer (or a pack of them) as a double
KOKKOS_INLINE_FUNCTION Real int_real(long long k) { return static_cast<Real>(k); }
#if CRUSH_HOST_SIMD
inline VReal int_real(VMask k) { return __builtin_convertvector(k, VReal); }
#endif

// ln x, within 1 ulp (fdlibm's method, own series): x = 2^k m with m in [sqrt(1/2), sqrt(2)),
// f = m - 1 exact, s = f / (2 + f), ln(1 + f) = f - f^2/2 + s (f^2/2 + R(s^2)) with R the atanh
// series 2 z/3 + 2 z^2/5 + ... to z^11 (z <= 0.0295: truncation < 1e-17 relative).
// ln 0 = -inf, ln of a negative number or NaN = NaN, ln inf = inf; subnormal x is scaled first.
template <class T>
KOKKOS_INLINE_FUNCTION T log_arith(T x) {
  constexpr Real kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  constexpr Real kTwo54 = 18014398509481984.0;
  const auto sub = x < 2.2250738585072014e-308;  // subnormal (or zero, negative: fixed below)
  const T xs = choose(sub, x * kTwo54, x);
  const auto bits = real_bits(xs);
  auto k = (bits >> 52) - 1023 - choose(sub, 54LL, 0LL);
  T m = bits_real((bits & 0x000fffffffffffffLL) | 0x3ff0000000000000LL);  // in [1, 2)
  const auto big = m > 1.4142135623730951;
  m = choose(big, 0.5 * m, m);
  k = k + choose(big, 1LL, 0LL);
  const T f = m - 1.0;
  const T s = f / (2.0 + f), z = s * s;
  constexpr Real c[11] = {2.0 / 3.0,  2.0 / 5.0,  2.0 / 7.0,  2.0 / 9.0,  2.0 / 11.0, 2.0 / 13.0,
                          2.0 / 15.0, 2.0 / 17.0, 2.0 / 19.0, 2.0 / 21.0, 2.0 / 23.0};
  // Estrin's scheme in z (short dependency chains, as exp)
  const T z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const T e0 = c[0] + c[1] * z, e1 = c[2] + c[3] * z, e2 = c[4] + c[5] * z;
  const T e3 = c[6] + c[7] * z, e4 = c[8] + c[9] * z;
  T r = ((e0 + e1 * z2) + (e2 + e3 * z2) * z4) + (e4 + c[10] * z2) * z8;
  r = z * r;
  const T hfsq = 0.5 * f * f;
  const T kd = int_real(k);
  T y = kd * kLn2Hi + (f - (hfsq - (s * (hfsq + r) + kd * kLn2Lo)));
  y = choose(x == 0.0, bits_real(static_cast<long long>(0xfff0000000000000ULL)), y);  // -inf
  y = choose(x < 0.0, bits_real(0x7ff8000000000000LL), y);                            // NaN
  return choose(mor(x != x, x > 1.7976931348623157e308), x, y);  // NaN, inf
}

// m ? ln(1 + a) : ln b, on every lane (one ln for both: ln(1 + a) = ln u + (a - (u - 1))/u, u = 1 + a)
template <class M, class T>
KOKKOS_INLINE_FUNCTION T log1p_or_log_all(M m, T a, T b) {
  const T u = 1.0 + a;
  const T l = log_arith(choose(m, u, b));
  const T l1p = choose(u == 1.0, a, l + (a - (u - 1.0)) / u);
  return choose(m, choose(mor(u == 0.0, u > 1.7976931348623157e308), l, l1p), l);
}
// ln(1 + a), within 2 ulp: u = 1 + a rounded, ln u corrected by the rounding error
// (a - (u - 1)) / u; a itself where 1 + a rounds to 1.
template <class T>
KOKKOS_INLINE_FUNCTION T log1p_arith(T a) {
  return log1p_or_log_all(fill_mask<T>(true), a, a);
}
// ... on the lanes in active (the others keep a). A pack with few active lanes (the last
// iterations of a lock-step MK solve) evaluates them one by one: the same bits either way.
// A log1p lane with 1 + a == 1 is a itself (zones at rest at chi_ref: a = -0), so it needs no ln.
KOKKOS_INLINE_FUNCTION Real vlog1p_or_log(bool m, Real a, Real b, bool active) {
  return active && !(m && 1.0 + a == 1.0) ? log1p_or_log_all(m, a, b) : a;
}
#if CRUSH_HOST_SIMD
inline VReal vlog1p_or_log(VMask m, VReal a, VReal b, VMask active) {
  active = mand(active, mnot(mand(m, 1.0 + a == 1.0)));
  const int n = count_of(active);
  if (n == 0) return a;
  if (4 * n <= kSimdWidth) {
    for (int i = 0; i < kSimdWidth; ++i)
      if (active[i]) a[i] = log1p_or_log_all(m[i] != 0, a[i], b[i]);
    return a;
  }
  return choose(active, log1p_or_log_all(m, a, b), a);
}
#endif

// e^x on the lanes in m (the others keep x), and on every lane
template <class M, class T>
KOKKOS_INLINE_FUNCTION T vexp(M m, T x) {
  if (!any_of(m)) return x;  // (the MK iteration often needs it on no lane)
  return choose(m, exp_arith(x), x);
}
template <class T>
KOKKOS_INLINE_FUNCTION T vexp(T x) {
  return exp_arith(x);
}

}  // namespace crush
