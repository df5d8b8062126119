// OrderedSum (kernels/core/ordered_sum.hpp): blocks of kBlock terms each summed in index order, the
// block sums in block order. The device sum and the host one (the works over ranks) are the same
// bits, and that order is not the plain left-to-right one: a sum that changed its blocking would
// change the bits of summary.json's energies.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/ordered_sum.hpp"

using namespace crush;

namespace crush_test_ordered_sum {
struct Term {  // a functor, not a lambda: a CUDA build takes no device lambda in a gtest body
  View1<Real> v;
  KOKKOS_INLINE_FUNCTION Real operator()(const int i) const { return v(i); }
};
}  // namespace crush_test_ordered_sum

TEST(OrderedSum, HostAndDeviceSumsAreTheSameBitsInBlockOrder) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  OrderedSum dev;
  for (const int n : {0, 1, 255, 256, 257, 1000, 4099}) {
    std::vector<Real> t(n);
    for (auto& x : t) x = u(rng) * std::pow(10.0, 8.0 * u(rng));
    View1<Real> v("terms", n);
    auto h = Kokkos::create_mirror_view(v);
    for (int i = 0; i < n; ++i) h(i) = t[i];
    Kokkos::deep_copy(v, h);
    const Real d = dev("test_ordered_sum", n, crush_test_ordered_sum::Term{v});
    EXPECT_EQ(d, OrderedSum::host(t.data(), n)) << n << " terms";
  }
  // 1 at index 0, then 511 terms of 2^-53, each lost against 1 in a left-to-right sum; in block
  // order the first block is 1 as well, but the second block sums its 256 to 2^-45 first, which 1 keeps
  std::vector<Real> t(512, 0x1p-53);
  t[0] = 1.0;
  Real plain = 0.0;
  for (const Real x : t) plain += x;
  EXPECT_EQ(plain, 1.0);
  EXPECT_EQ(OrderedSum::host(t.data(), 512), 1.0 + 0x1p-45);
  EXPECT_NE(OrderedSum::host(t.data(), 512), plain);
}
