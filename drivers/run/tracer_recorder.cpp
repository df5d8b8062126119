#include "run/tracer_recorder.hpp"

#include <cmath>

namespace crush {

namespace {

View1<int> to_device(const std::string& name, const std::vector<int>& v) {
  View1<int> d(name, v.size());
  auto h = Kokkos::create_mirror_view(d);
  for (size_t i = 0; i < v.size(); ++i) h(i) = v[i];
  Kokkos::deep_copy(d, h);
  return d;
}

// The value of tracer field f at zone (or node) i.
KOKKOS_INLINE_FUNCTION Real tracer_value(int f, int i, const NodeState& n, const ZoneState& z) {
  switch (f) {
    case kTrP: return z.zone_p(i);
    case kTrRho: return z.zone_rho(i);
    case kTrE: return z.zone_e(i);
    case kTrQ: return z.zone_q(i);
    case kTrChi: return z.zone_chi(i);
    case kTrSxx: return z.zone_sxx(i);
    case kTrSyy: return z.zone_syy(i);
    case kTrSxy: return z.zone_sxy(i);
    case kTrEpsP: return z.zone_eps_p(i);
    case kTrSigmaXx: return -(z.zone_p(i) + z.zone_q(i)) + z.zone_sxx(i);  // as final_zones.csv
    case kTrSigmaYy: return -(z.zone_p(i) + z.zone_q(i)) + z.zone_syy(i);
    case kTrU: return n.node_u(i);
    case kTrV: return n.node_v(i);
    default: return 0.0;
  }
}

}  // namespace

const std::vector<std::string>& TracerRecorder::fields_read() {  // tracer_value's fields and the positions
  static const std::vector<std::string> f = {"zone_p",   "zone_rho", "zone_e",     "zone_q", "zone_chi",
                                             "zone_sxx", "zone_syy", "zone_sxy",   "zone_eps_p",
                                             "node_u",   "node_v",   "node_x",     "node_y"};
  return f;
}

TracerRecorder::TracerRecorder(const Problem& P) : P_(P), hist_(P.tracers.size()) {
  size_t most = 1;
  for (const auto& T : P.tracers) {
    index_.push_back(to_device("tracer_index", T.index));
    most = std::max(most, T.index.size());
  }
  buf_ = View1<Real>("tracer_buffer", 3 * most);
  host_ = Kokkos::create_mirror_view(buf_);
}

void TracerRecorder::sample(size_t i, const Mesh& m, const ZoneState& zs, double t) {
  const Tracer& T = P_.tracers[i];
  const int np = static_cast<int>(T.index.size()), f = T.field_id;
  const bool node = T.node;
  const auto idx = index_[i];
  const auto buf = buf_;
  const NodeState ns = m;
  const ZoneNodes zn = m.zone_nodes;
  Kokkos::parallel_for("crush::tracers", RangePolicy(0, np), KOKKOS_LAMBDA(const int k) {
    const int j = idx(k);
    buf(3 * k) = tracer_value(f, j, ns, zs);
    Real x, y;
    if (node) {
      x = ns.node_x(j), y = ns.node_y(j);
    } else {  // the zone's centroid as the mean of its corners (a degenerate zone counts a node twice)
      x = 0.25 * (ns.node_x(zn(j, 0)) + ns.node_x(zn(j, 1)) + ns.node_x(zn(j, 2)) + ns.node_x(zn(j, 3)));
      y = 0.25 * (ns.node_y(zn(j, 0)) + ns.node_y(zn(j, 1)) + ns.node_y(zn(j, 2)) + ns.node_y(zn(j, 3)));
    }
    buf(3 * k + 1) = x;
    buf(3 * k + 2) = y;
  });
  Kokkos::deep_copy(host_, buf_);
  TracerHistory& H = hist_[i];
  H.t.push_back(t);
  for (int k = 0; k < np; ++k) H.value.push_back(host_(3 * k)), H.x.push_back(host_(3 * k + 1)), H.y.push_back(host_(3 * k + 2));
}

void TracerRecorder::record(const Mesh& m, const ZoneState& zs, long long cycle, double t, bool force) {
  for (size_t i = 0; i < P_.tracers.size(); ++i)
    if (force || cycle % P_.tracers[i].every == 0) sample(i, m, zs, t);
}

void TracerRecorder::finish(const Mesh& m, const ZoneState& zs, double t) {
  for (size_t i = 0; i < P_.tracers.size(); ++i)
    if (hist_[i].t.empty() || hist_[i].t.back() != t) sample(i, m, zs, t);
}

SpecimenMeter::SpecimenMeter(const Problem& P, int samples)
    : P_(P), h_(P.t_end > 0.0 ? P.t_end / samples : 1.0), hist_(P.specimens.size()) {
  for (const auto& S : P.specimens) {
    zones_.push_back(to_device("specimen_zones", S.grain_zones));
    outline_.push_back(to_device("specimen_outline", S.outline));
  }
}

double SpecimenMeter::porosity(size_t s, const Mesh& m, const ZoneState& zs) {
  const auto z = zones_[s];
  const auto o = outline_[s];
  const auto area = zs.zone_area;
  const auto x = m.node_x, y = m.node_y;
  const int no = static_cast<int>(o.extent(0));
  const Real grains = sum_("crush::specimen_grain_area", static_cast<int>(z.extent(0)),
                           KOKKOS_LAMBDA(const int i) { return area(z(i)); });
  const Real twice = sum_("crush::specimen_outline_area", no, KOKKOS_LAMBDA(const int i) {
    const int a = o(i), b = o(i + 1 < no ? i + 1 : 0);
    return x(a) * y(b) - x(b) * y(a);
  });
  return twice > 0.0 ? 1.0 - 2.0 * grains / twice : 0.0;
}

bool SpecimenMeter::due(double t_prev, double t) const {
  if (P_.specimens.empty()) return false;
  return t_prev < 0.0 || std::floor(t / h_ * (1.0 + 1e-12)) > std::floor(t_prev / h_ * (1.0 + 1e-12));
}

void SpecimenMeter::record(const Mesh& m, const ZoneState& zs, double t_prev, double t) {
  if (!due(t_prev, t)) return;
  for (size_t s = 0; s < P_.specimens.size(); ++s) hist_[s].t.push_back(t), hist_[s].porosity.push_back(porosity(s, m, zs));
}

void SpecimenMeter::finish(const Mesh& m, const ZoneState& zs, double t) {
  for (size_t s = 0; s < P_.specimens.size(); ++s)
    if (hist_[s].t.empty() || hist_[s].t.back() != t) hist_[s].t.push_back(t), hist_[s].porosity.push_back(porosity(s, m, zs));
}

}  // namespace crush
