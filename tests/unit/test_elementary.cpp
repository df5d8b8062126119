// exp_arith, log_arith, log1p_arith (kernels/core/elementary.hpp): the arithmetic-only functions every
// backend and pack width shares.
// Against glibc's exp (correctly rounded in practice): within 1 ulp over the whole range,
// subnormal results included, the special values exact; a pack gives its lanes' scalar bits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/elementary.hpp"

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

TEST(Elementary, LogWithinOneUlpLog1pWithinTwo) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> ex(-1074.0, 1023.9), near1(0.5, 2.0), unit(-1.0, 1.0);
  long long worst = 0, worst1 = 0;
  double wx = 0.0, wa = 0.0;
  for (int i = 0; i < 600000; ++i) {
    const double x = i % 2 ? std::exp2(ex(gen)) : near1(gen);  // subnormal to huge, and near 1
    const long long u = ulp_distance(log_arith(x), std::log(x));
    if (u > worst) worst = u, wx = x;
    const double a = i % 3 == 0 ? unit(gen) : (i % 3 == 1 ? std::exp2(0.05 * ex(gen)) - 1.0 : std::exp2(-60.0 * std::fabs(unit(gen))) * unit(gen));
    const long long v = ulp_distance(log1p_arith(a), std::log1p(a));
    if (v > worst1) worst1 = v, wa = a;
  }
  EXPECT_LE(worst, 1) << "log at x = " << wx;
  EXPECT_LE(worst1, 2) << "log1p at a = " << wa;
}

TEST(Elementary, LogSpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(log_arith(1.0), 0.0);
  EXPECT_EQ(log_arith(0.0), -inf);
  EXPECT_EQ(log_arith(inf), inf);
  EXPECT_TRUE(std::isnan(log_arith(-1.0)));
  EXPECT_TRUE(std::isnan(log_arith(std::nan(""))));
  EXPECT_LE(ulp_distance(log_arith(std::numeric_limits<double>::denorm_min()), -744.44007192138122), 1);
  EXPECT_LE(ulp_distance(log_arith(std::numeric_limits<double>::max()), 709.78271289338397), 1);
  EXPECT_EQ(log1p_arith(0.0), 0.0);
  EXPECT_EQ(log1p_arith(1.0e-300), 1.0e-300);  // 1 + a rounds to 1: a itself
  EXPECT_EQ(log1p_arith(-1.0), -inf);
  EXPECT_EQ(log1p_arith(inf), inf);
  EXPECT_TRUE(std::isnan(log1p_arith(-2.0)));
  for (int k = -30; k <= 30; ++k) EXPECT_LE(ulp_distance(log_arith(std::ldexp(1.0, k)), k * std::log(2.0)), 1) << k;
  // exp and log invert each other to a few ulp (of max(|x|, 1): near 0, e^x rounds near 1)
  for (double x : {-700.0, -3.3, -1.0e-8, 0.25, 1.0, 42.0, 700.0})
    EXPECT_NEAR(log_arith(exp_arith(x)), x, 4.0e-16 * std::fmax(std::fabs(x), 1.0)) << x;  // e^x ~ 1: absolute
}

#if CRUSH_HOST_SIMD
TEST(Elementary, LogPackLanesEqualScalarBitForBit) {
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 3.0), e(-300.0, 300.0);
  for (int rep = 0; rep < 2000; ++rep) {
    VReal x, a, b;
    VMask m, act;
    for (int i = 0; i < kSimdWidth; ++i) {
      x[i] = std::exp2(e(gen)), a[i] = u(gen), b[i] = std::fabs(u(gen));
      // 1 + a == 1 (a zone at rest at chi_ref has a = -0): a whole pack, or some lanes
      if (rep % 7 == 0 || (rep % 11 == 0 && i % 2)) a[i] = i % 3 == 0 ? -0.0 : 1.0e-17 * (i - 3.5);
      m[i] = (rep + i) % 2 ? -1 : 0;
      act[i] = rep % 3 == 0 ? (i == rep % kSimdWidth ? -1 : 0) : ((rep + i) % 5 ? -1 : 0);  // 1 lane, or most
    }
    const VReal l = log_arith(x), l1 = log1p_arith(a), s = vlog1p_or_log(m, a, b, act);
    for (int i = 0; i < kSimdWidth; ++i) {
      ASSERT_EQ(real_bits(l[i]), real_bits(log_arith(x[i])));
      ASSERT_EQ(real_bits(l1[i]), real_bits(log1p_arith(a[i])));
      ASSERT_EQ(real_bits(s[i]), real_bits(vlog1p_or_log(m[i] != 0, a[i], b[i], act[i] != 0)));
      if (act[i] != 0)  // the selector is log1p(a) or log(b) exactly
        ASSERT_EQ(real_bits(s[i]), real_bits(m[i] != 0 ? log1p_arith(a[i]) : log_arith(b[i])));
    }
  }
}
#endif
