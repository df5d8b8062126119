// crush: the real dilogarithm Li2(x) = -int_0^x ln(1-t)/t dt for x <= 1, device-callable.
// Bernoulli series in u = -ln(1-x) for |x| <= 1/2, the reflection
// Li2(x) = pi^2/6 - ln(x) ln(1-x) - Li2(1-x) above; accurate to about 1e-16.
#pragma once
#include "core/types.hpp"

namespace crush {

KOKKOS_INLINE_FUNCTION Real dilog_series(Real x) {  // |x| <= 1/2
  // Li2 = sum_n B_n u^(n+1) / (n+1)!, u = -ln(1-x)
  const Real u = -kmath::log1p(-x);
  const Real u2 = u * u;
  // odd-power coefficients B_{2k}/(2k+1)! for k = 1..9
  constexpr Real c[9] = {1.0 / 36.0,
                         -1.0 / 3600.0,
                         1.0 / 211680.0,
                         -1.0 / 10886400.0,
                         1.0 / 526901760.0,
                         -4.064761645144226e-11,
                         8.921691020456453e-13,
                         -1.993929586072108e-14,
                         4.518980029619919e-16};
  Real s = c[8];
  for (int k = 7; k >= 0; --k) s = s * u2 + c[k];
  return u - 0.25 * u2 + u * u2 * s;
}

KOKKOS_INLINE_FUNCTION Real dilog(Real x) {
  constexpr Real pi2_6 = 1.6449340668482264;
  if (x >= 1.0) return pi2_6;
  if (x <= 0.5) return dilog_series(x);
  return pi2_6 - kmath::log(x) * kmath::log1p(-x) - dilog_series(1.0 - x);
}

}  // namespace crush
