// crush: exp as arithmetic only (no libm), a template on the value type like every per-zone
// function (simd.hpp): one zone (T = Real, on the GPU and in the unit tests) or a host pack of
// zones. One body means every backend and every pack width gets the same bits -- libm's exp
// differs between glibc and CUDA, and a pack would otherwise make one scalar call per lane.
// Within 1 ulp of the correctly rounded result over the whole double range (tests/test_elementary.cpp),
// subnormal results included; exp(+-inf) = inf, 0; NaN stays NaN.
//
// Method (Cody & Waite's reduction, as in fdlibm): x = n ln2 + r with n = round(x / ln2) and
// |r| <= ln2/2, ln2 split in a 32-bit head (n * head exact) and a tail; e^r - 1 by its Taylor
// series to r^13 (truncation < 1e-18 relative), so that 1 + (e^r - 1) rounds once; the scale 2^n
// as two exact powers of two, 2^(n/2) 2^(n - n/2), so that neither overflows before the product
// does and a subnormal result is rounded once.
#pragma once
#include "simd.hpp"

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
  T q = fill<T>(c[11]);
  for (int i = 10; i >= 0; --i) q = c[i] + r * q;
  const T p = 1.0 + (r + (r * r) * q);
  const auto n1 = n >> 1, n2 = n - n1;  // each within [-538, 512]: normal powers of two
  return p * bits_real((n1 + 1023) << 52) * bits_real((n2 + 1023) << 52);
}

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
