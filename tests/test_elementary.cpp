// exp_arith (kernels/elementary.hpp): the arithmetic-only exp every backend and pack width shares.
// Against glibc's exp (correctly rounded in practice): within 1 ulp over the whole range,
// subnormal results included, the special values exact; a pack gives its lanes' scalar bits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "elementary.hpp"

using namespace crush;

namespace {

// distance in units in the last place (of the ordered bit patterns: subnormals count in their own ulps)
long long ulp_distance(double a, double b) {
  long long x = real_bits(a), y = real_bits(b);
  if (x < 0) x = static_cast<long long>(0x8000000000000000ULL) - x;
  if (y < 0) y = static_cast<long long>(0x8000000000000000ULL) - y;
  return x > y ? x - y : y - x;
}

}  // namespace

TEST(Elementary, ExpWithinOneUlpOverTheWholeRange) {
  std::mt19937_64 gen(20261215);
  std::uniform_real_distribution<double> wide(-745.2, 709.8), narrow(-2.0, 2.0), deep(-745.2, -700.0);
  long long worst = 0, exact = 0;
  double worst_x = 0.0;
  const int n = 600000;
  for (int i = 0; i < n; ++i) {
    const double x = i % 3 == 0 ? wide(gen) : (i % 3 == 1 ? narrow(gen) : deep(gen));
    const long long u = ulp_distance(exp_arith(x), std::exp(x));
    if (u > worst) worst = u, worst_x = x;
    exact += u == 0;
  }
  EXPECT_LE(worst, 1) << "at x = " << worst_x;
  EXPECT_GT(exact, n * 8 / 10);  // most results are the correctly rounded ones
}

TEST(Elementary, ExpSpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(exp_arith(0.0), 1.0);
  EXPECT_EQ(exp_arith(-0.0), 1.0);
  EXPECT_EQ(exp_arith(1.0e-300), 1.0);
  EXPECT_EQ(exp_arith(inf), inf);
  EXPECT_EQ(exp_arith(-inf), 0.0);
  EXPECT_EQ(exp_arith(709.79), inf);  // overflow
  EXPECT_EQ(exp_arith(1.0e6), inf);
  EXPECT_EQ(exp_arith(-745.2), 0.0);  // below half the smallest subnormal
  EXPECT_EQ(exp_arith(-1.0e6), 0.0);
  EXPECT_EQ(exp_arith(-745.1), std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::isnan(exp_arith(std::nan(""))));
  EXPECT_LE(ulp_distance(exp_arith(709.78), std::exp(709.78)), 1);  // largest finite results
  EXPECT_LE(ulp_distance(exp_arith(-708.4), std::exp(-708.4)), 1);  // normal/subnormal boundary
  for (int k = -20; k <= 20; ++k)  // e^(k ln2) ~ 2^k: the reduction's integer part
    EXPECT_LE(ulp_distance(exp_arith(k * 0.6931471805599453), std::exp(k * 0.6931471805599453)), 1) << k;
}

TEST(Elementary, ExpIdentities) {
  // e^a e^b = e^(a+b) and e^x e^-x = 1 to a few ulp: a broken reduction or polynomial fails these
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int i = 0; i < 1000; ++i) {
    const double a = u(gen);
    EXPECT_NEAR(exp_arith(a) * exp_arith(-a), 1.0, 4.0e-16) << a;
    EXPECT_NEAR(exp_arith(0.5 * a) * exp_arith(0.5 * a) / exp_arith(a), 1.0, 6.0e-16) << a;
  }
}

#if CRUSH_HOST_SIMD
TEST(Elementary, ExpPackLanesEqualScalarBitForBit) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-750.0, 715.0);
  for (int rep = 0; rep < 2000; ++rep) {
    VReal x;
    for (int i = 0; i < kSimdWidth; ++i) x[i] = u(gen);
    if (rep == 0) x[0] = std::nan(""), x[kSimdWidth - 1] = -0.0;
    const VReal e = exp_arith(x);
    const VMask m = x > 0.0;
    const VReal em = vexp(m, x);
    for (int i = 0; i < kSimdWidth; ++i) {
      ASSERT_EQ(real_bits(e[i]), real_bits(exp_arith(x[i]))) << x[i];
      ASSERT_EQ(real_bits(em[i]), real_bits(vexp(x[i] > 0.0, x[i]))) << x[i];
    }
  }
}
#endif
