#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace crush {

GaugeMetrics gauge_metrics(const std::vector<double>& t, const std::vector<double>& u, const AnalysisParams& a) {
  GaugeMetrics m;
  if (t.size() < 3) return m;
  const double umax = *std::max_element(u.begin(), u.end());
  if (!(umax > 0.0)) return m;
  size_t ia = 0;
  while (ia < u.size() && u[ia] < a.arrival_fraction * umax) ++ia;
  if (ia == u.size()) return m;
  auto at = [&](size_t i, double level) {  // interpolated crossing time before sample i
    if (i == 0) return t[0];
    const double f = (level - u[i - 1]) / (u[i] - u[i - 1]);
    return t[i - 1] + std::clamp(f, 0.0, 1.0) * (t[i] - t[i - 1]);
  };
  m.arrival = at(ia, a.arrival_fraction * umax) - a.time_zero;
  std::vector<double> w;
  const double ta = t[ia], t0 = ta + a.plateau_delay, t1 = t0 + a.plateau_window;
  size_t iend = ia;
  for (size_t i = ia; i < t.size() && t[i] <= t1; ++i) {
    if (t[i] >= t0) w.push_back(u[i]);
    iend = i;
  }
  if (w.empty()) return m;
  std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
  m.plateau = w[w.size() / 2];
  size_t io = ia;
  while (io < u.size() && u[io] < a.onset_fraction * m.plateau) ++io;
  m.onset = io < u.size() ? at(io, a.onset_fraction * m.plateau) - a.time_zero : -1;
  m.peak = *std::max_element(u.begin() + ia, u.begin() + iend + 1);
  m.peak_excess = m.peak - m.plateau;
  m.valid = true;
  return m;
}

std::string gauge_metrics_json(const Problem& P, const GaugeHistory& g, const AnalysisParams& a) {
  std::string s = "{";
  for (size_t k = 0; k < P.gauges.size(); ++k) {
    const GaugeMetrics m = gauge_metrics(g.t, g.u[k], a);
    Json j;
    j.num("arrival_us", m.arrival).num("onset_us", m.onset).num("plateau_cm_per_us", m.plateau);
    j.num("plateau_m_per_s", m.plateau * 1e4).num("peak_m_per_s", m.peak * 1e4);
    j.num("peak_excess_m_per_s", m.peak_excess * 1e4).str("valid", m.valid ? "yes" : "no");
    s += std::string(k ? ", " : "") + json_escape(P.gauges[k].name) + ": " + j.render(4);
  }
  return s + "}";
}

std::string porosity_profile_json(const Problem& P, const ZoneFields& f) {
  std::string s = "{";
  bool first = true;
  for (size_t r = 0; r < P.region_names.size(); ++r) {
    if (P.materials[P.region_material[r]].porous.type == kPorousNone) continue;
    std::map<long long, std::pair<double, double>> col;  // x bin -> (sum porosity, count)
    std::map<long long, double> colx;
    for (size_t z = 0; z < f.chi.size(); ++z) {
      if (f.region[z] != static_cast<int>(r)) continue;
      const long long key = std::llround(f.cx[z] * 1e7);
      col[key].first += 1.0 - f.chi[z];
      col[key].second += 1.0;
      colx[key] = f.cx[z];
    }
    std::string xs = "[", ps = "[";
    double mean = 0;
    int n = 0;
    char b[64];
    for (const auto& [k, v] : col) {
      std::snprintf(b, sizeof b, "%s%.6g", n ? ", " : "", colx[k]);
      xs += b;
      std::snprintf(b, sizeof b, "%s%.6g", n ? ", " : "", v.first / v.second);
      ps += b;
      mean += v.first / v.second;
      ++n;
    }
    Json j;
    j.raw("x_cm", xs + "]").raw("porosity", ps + "]").num("mean", n ? mean / n : 0.0);
    s += std::string(first ? "" : ", ") + json_escape(P.region_names[r]) + ": " + j.render(4);
    first = false;
  }
  return s + "}";
}

}  // namespace crush
