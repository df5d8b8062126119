// crush: the gauges of a run, recorded on the device every output.gauge_every cycles and copied to
// the host in chunks.
#pragma once
#include <vector>

#include "io/output.hpp"
#include "setup/problem.hpp"

namespace crush {

// Records gauge velocities on the device (each gauge the weighted sum over its nodes, in their
// order: a point gauge's one node is copied exactly); copies to the host in chunks.
class GaugeRecorder {
 public:
  GaugeRecorder(const Problem& P, int chunk = 512) : ng_(static_cast<int>(P.gauges.size())), chunk_(chunk) {
    int total = 0;
    for (const auto& g : P.gauges) total += static_cast<int>(g.nodes.size());
    off_ = View1<int>("gauge_offsets", ng_ + 1);
    nodes_ = View1<int>("gauge_nodes", total);
    w_ = View1<Real>("gauge_weights", total);
    auto ho = Kokkos::create_mirror_view(off_);
    auto hn = Kokkos::create_mirror_view(nodes_);
    auto hw = Kokkos::create_mirror_view(w_);
    int k = 0;
    for (int g = 0; g < ng_; ++g) {
      ho(g) = k;
      for (size_t i = 0; i < P.gauges[g].nodes.size(); ++i, ++k) hn(k) = P.gauges[g].nodes[i], hw(k) = P.gauges[g].w[i];
    }
    ho(ng_) = k;
    Kokkos::deep_copy(off_, ho);
    Kokkos::deep_copy(nodes_, hn);
    Kokkos::deep_copy(w_, hw);
    buf_ = Kokkos::View<Real**, Kokkos::LayoutRight, MemSpace>("gauge_buffer", chunk_, 2 * (ng_ > 0 ? ng_ : 1));
    hist_.u.resize(ng_);
    hist_.v.resize(ng_);
  }
  void record(const Mesh& m, double t) {
    if (ng_ == 0) {
      hist_.t.push_back(t);
      return;
    }
    const auto off = off_;
    const auto nodes = nodes_;
    const auto w = w_;
    const auto buf = buf_;
    const auto nu = m.node_u, nv = m.node_v;
    const int row = rows_;
    Kokkos::parallel_for("crush::gauges", RangePolicy(0, ng_), KOKKOS_LAMBDA(const int g) {
      const int k0 = off(g), k1 = off(g + 1);
      Real su = nu(nodes(k0)), sv = nv(nodes(k0));
      if (k1 - k0 > 1) {
        su *= w(k0), sv *= w(k0);
        for (int k = k0 + 1; k < k1; ++k) su += w(k) * nu(nodes(k)), sv += w(k) * nv(nodes(k));
      }
      buf(row, 2 * g) = su;
      buf(row, 2 * g + 1) = sv;
    });
    times_.push_back(t);
    if (++rows_ == chunk_) flush();
  }
  const GaugeHistory& history() {
    flush();
    return hist_;
  }
  void restore(const GaugeHistory& h) {
    hist_ = h;
    rows_ = 0;
    times_.clear();
  }

 private:
  void flush() {
    if (ng_ == 0 || rows_ == 0) return;
    auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), buf_);
    for (int r = 0; r < rows_; ++r) {
      hist_.t.push_back(times_[r]);
      for (int g = 0; g < ng_; ++g) hist_.u[g].push_back(h(r, 2 * g)), hist_.v[g].push_back(h(r, 2 * g + 1));
    }
    rows_ = 0;
    times_.clear();
  }
  int ng_, chunk_, rows_ = 0;
  View1<int> off_, nodes_;
  View1<Real> w_;
  Kokkos::View<Real**, Kokkos::LayoutRight, MemSpace> buf_;
  std::vector<double> times_;
  GaugeHistory hist_;
};

}  // namespace crush
