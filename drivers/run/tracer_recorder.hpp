// crush: the tracer histories (deck `histories`) and the specimens' porosity, sampled on the device.
#pragma once
#include <string>
#include <vector>

#include "core/ordered_sum.hpp"
#include "io/output.hpp"
#include "setup/problem.hpp"

namespace crush {

// Samples every tracer whose `every` divides the cycle: one kernel per tracer into a small buffer,
// copied to the host (a tracer has at most some thousands of points).
class TracerRecorder {
 public:
  explicit TracerRecorder(const Problem& P);
  // the state fields a sample reads (registry member names): over ranks only these are gathered
  static const std::vector<std::string>& fields_read();
  // the tracers due at this cycle (all of them with force)
  void record(const Mesh& m, const ZoneState& zs, long long cycle, double t, bool force = false);
  // the end of a run: a sample of every tracer whose last one is not at t
  void finish(const Mesh& m, const ZoneState& zs, double t);
  const std::vector<TracerHistory>& history() const { return hist_; }
  void restore(const std::vector<TracerHistory>& h) { hist_ = h; }
  // one sample of tracer i (public: CUDA's extended lambdas may not live in private members)
  void sample(size_t i, const Mesh& m, const ZoneState& zs, double t);

 private:
  const Problem& P_;
  std::vector<View1<int>> index_;
  View1<Real> buf_;
  typename View1<Real>::HostMirror host_;
  std::vector<TracerHistory> hist_;
};

// The porosity of each specimen, 1 - (its grains' area) / (the area its outline encloses), both
// ordered sums (the same on any number of threads), at t = 0, whenever a step crosses one of
// `samples` equal divisions of [0, time.end], and at the end.
class SpecimenMeter {
 public:
  SpecimenMeter(const Problem& P, int samples = 200);
  double porosity(size_t s, const Mesh& m, const ZoneState& zs);
  void record(const Mesh& m, const ZoneState& zs, double t_prev, double t);  // t_prev < 0: always
  bool due(double t_prev, double t) const;  // would record(t_prev, t) take a sample?
  void finish(const Mesh& m, const ZoneState& zs, double t);
  const std::vector<SpecimenHistory>& history() const { return hist_; }
  void restore(const std::vector<SpecimenHistory>& h) { hist_ = h; }

 private:
  const Problem& P_;
  double h_;
  std::vector<View1<int>> zones_, outline_;
  std::vector<SpecimenHistory> hist_;
  OrderedSum sum_;
};

}  // namespace crush
