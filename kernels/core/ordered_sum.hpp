// crush: a sum whose value does not depend on the number of threads (or on the backend): the
// terms are summed in fixed blocks of kBlock consecutive indices, each block in index order, and the
// block sums in block order on the host. A parallel_reduce adds in an order the threads decide, so
// its last bits differ between 1 and 2 threads; the energy balance and the works in summary.json
// are taken with this instead, so that summary.json is the same on any thread count.
#pragma once
#include "core/types.hpp"

namespace crush {

class OrderedSum {
 public:
  static constexpr int kBlock = 256;
  // sum over i in [0, n) of f(i), f a device-callable Real(int)
  template <class F>
  Real operator()(const char* name, int n, const F& f) {
    const int nb = (n + kBlock - 1) / kBlock;
    if (nb <= 0) return 0.0;
    if (static_cast<int>(part_.extent(0)) < nb) {
      part_ = View1<Real>(Kokkos::view_alloc(std::string("ordered_sum_blocks"), Kokkos::WithoutInitializing), nb);
      host_ = Kokkos::create_mirror_view(part_);
    }
    const auto part = part_;
    Kokkos::parallel_for(
        name, RangePolicy(0, nb), KOKKOS_LAMBDA(const int b) {
          const int i1 = (b + 1) * kBlock < n ? (b + 1) * kBlock : n;
          Real s = 0.0;
          for (int i = b * kBlock; i < i1; ++i) s += f(i);
          part(b) = s;
        });
    Kokkos::deep_copy(host_, part_);
    Real s = 0.0;
    for (int b = 0; b < nb; ++b) s += host_(b);
    return s;
  }
  // the same sum of n host values t[0..n), in the same order: the same bits as operator()
  static Real host(const Real* t, int n) {
    Real s = 0.0;
    for (int b = 0; b * kBlock < n; ++b) {
      const int i1 = (b + 1) * kBlock < n ? (b + 1) * kBlock : n;
      Real p = 0.0;
      for (int i = b * kBlock; i < i1; ++i) p += t[i];
      s += p;
    }
    return s;
  }

 private:
  View1<Real> part_;
  typename View1<Real>::HostMirror host_;
};

}  // namespace crush
