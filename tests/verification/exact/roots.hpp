// Root finding for the independent reference solutions in the tests (plain bisection: slow, sure).
#pragma once
#include <functional>

namespace crush_test {

inline double bisect(const std::function<double(double)>& f, double a, double b, int iters = 200) {
  double fa = f(a);
  for (int i = 0; i < iters; ++i) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm > 0) == (fa > 0)) a = m, fa = fm; else b = m;
  }
  return 0.5 * (a + b);
}

}  // namespace crush_test
