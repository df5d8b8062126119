#include "io/metrics.hpp"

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
  // rise time: first crossings of 10% and 90% of the plateau
  if (m.plateau > 0.0) {
    size_t i10 = 0, i90;
    while (i10 < u.size() && u[i10] < 0.1 * m.plateau) ++i10;
    i90 = i10;
    while (i90 < u.size() && u[i90] < 0.9 * m.plateau) ++i90;
    if (i90 < u.size()) m.rise = at(i90, 0.9 * m.plateau) - at(i10, 0.1 * m.plateau);
  }
  m.peak = *std::max_element(u.begin() + ia, u.begin() + iend + 1);
  m.peak_excess = m.peak - m.plateau;
  // pre-arrival fluctuations: trapezoid time average of u^2 over [time_zero, arrival - margin]
  const double tend = m.arrival + a.time_zero - a.pre_arrival_margin;
  double s2 = 0, span = 0, umx = 0;
  for (size_t i = 1; i < t.size() && t[i] <= tend; ++i) {
    if (t[i - 1] < a.time_zero) continue;
    const double dt = t[i] - t[i - 1];
    s2 += 0.5 * dt * (u[i - 1] * u[i - 1] + u[i] * u[i]);
    span += dt;
    umx = std::max({umx, std::fabs(u[i - 1]), std::fabs(u[i])});
  }
  if (span > 0) m.pre_rms = std::sqrt(s2 / span), m.pre_max = umx;
  m.valid = true;
  return m;
}

Json gauge_metrics_json(const Problem& P, const GaugeHistory& g, const AnalysisParams& a) {
  Json s = Json::object();
  for (size_t k = 0; k < P.gauges.size(); ++k) {
    const GaugeMetrics m = gauge_metrics(g.t, g.u[k], a);
    Json& j = s[P.gauges[k].name];
    j["arrival_us"] = json_num(m.arrival);
    j["onset_us"] = json_num(m.onset);
    j["plateau_cm_per_us"] = json_num(m.plateau);
    j["plateau_m_per_s"] = json_num(m.plateau * 1e4);
    j["rise_10_90_us"] = json_num(m.rise);
    j["peak_m_per_s"] = json_num(m.peak * 1e4);
    j["peak_excess_m_per_s"] = json_num(m.peak_excess * 1e4);
    j["pre_arrival_rms_m_per_s"] = m.pre_rms >= 0 ? json_num(m.pre_rms * 1e4) : Json(nullptr);
    j["pre_arrival_max_m_per_s"] = m.pre_max >= 0 ? json_num(m.pre_max * 1e4) : Json(nullptr);
    if (P.gauges[k].reference_onset >= 0.0) {
      j["reference_onset_us"] = json_num(P.gauges[k].reference_onset);
      j["onset_minus_reference_us"] = m.onset >= 0 ? json_num(m.onset - P.gauges[k].reference_onset) : Json(nullptr);
    }
    j["valid"] = m.valid ? "yes" : "no";
  }
  return s;
}

Json porosity_profile_json(const Problem& P, const ZoneFields& f) {
  Json s = Json::object();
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
    Json xs = Json::array(), ps = Json::array();
    double mean = 0;
    int n = 0;
    auto six = [](double v) {  // 6 significant digits, as the profile has always been written
      char b[32];
      std::snprintf(b, sizeof b, "%.6g", v);
      return std::strtod(b, nullptr);
    };
    for (const auto& [k, v] : col) {
      xs.push_back(six(colx[k]));
      ps.push_back(six(v.first / v.second));
      mean += v.first / v.second;
      ++n;
    }
    Json& j = s[P.region_names[r]];
    j["x_cm"] = xs;
    j["porosity"] = ps;
    j["mean"] = json_num(n ? mean / n : 0.0);
  }
  return s;
}

Json specimen_porosity_json(const Problem& P, const std::vector<SpecimenHistory>& h, const AnalysisParams& a) {
  Json s = Json::object();
  for (size_t i = 0; i < P.specimens.size() && i < h.size(); ++i) {
    const SpecimenHistory& H = h[i];
    if (H.t.empty()) continue;
    Json& j = s[P.specimens[i].name];
    j["about"] = "1 - grain area / area enclosed by the deformed face, backing and strip edges";
    j["initial"] = json_num(H.porosity.front());
    j["final"] = json_num(H.porosity.back());
    j["min"] = json_num(*std::min_element(H.porosity.begin(), H.porosity.end()));
    Json ts = Json::array(), ps = Json::array();
    for (size_t k = 0; k < H.t.size(); ++k) ts.push_back(json_num(H.t[k] - a.time_zero)), ps.push_back(json_num(H.porosity[k]));
    j["t_us"] = ts;
    j["porosity"] = ps;
  }
  return s;
}

Json tracers_json(const Problem& P, const std::vector<TracerHistory>& h) {
  Json s = Json::object();
  for (size_t i = 0; i < P.tracers.size() && i < h.size(); ++i) {
    Json& j = s[P.tracers[i].name];
    j["field"] = P.tracers[i].field;
    j["units"] = tracer_units(P.tracers[i].field_id);
    j["points"] = P.tracers[i].index.size();
    j["samples"] = h[i].t.size();
    j["file"] = "histories.h5";
  }
  return s;
}

}  // namespace crush
