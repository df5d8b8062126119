// crush: physics metrics of a run, for summary.json, sweeps and the nightly regression.
// Gauge metrics (times relative to analysis.time_zero, velocities in the gauge's x component):
//   arrival:  first time u >= arrival_fraction * max(u) (default 0.5: the half-rise time)
//   plateau:  the first plateau: median of u over [arrival + plateau_delay,
//             arrival + plateau_delay + plateau_window]
//   onset:    first time after arrival that u >= onset_fraction * plateau
//   rise:     10-90% rise time: from the first time u >= 0.1 plateau to the first u >= 0.9 plateau
//   peak_excess: max(u) from arrival to the end of the plateau window, minus the plateau (the
//             "early peak" above the plateau)
//   pre_arrival_rms / _max: rms and largest |u| over [time_zero, arrival - pre_arrival_margin] (time
//             weighted): the fluctuations before the wave, which the mesoscale model shows (paper,
//             Fig. 5a) and a continuum model does not; -1 when that window is empty
#pragma once
#include <string>
#include <vector>

#include "io/analysis.hpp"
#include "io/output.hpp"

namespace crush {

struct GaugeMetrics {
  double arrival = -1, onset = -1, plateau = 0, peak = 0, peak_excess = 0, rise = -1;
  double pre_rms = -1, pre_max = -1;
  bool valid = false;
};

GaugeMetrics gauge_metrics(const std::vector<double>& t, const std::vector<double>& u, const AnalysisParams& a);

// {"<gauge>": {"arrival_us": .., "onset_us": .., "plateau_cm_per_us": .., "plateau_m_per_s": ..,
//  "peak_excess_m_per_s": ..}, ...} as JSON text
Json gauge_metrics_json(const Problem& P, const GaugeHistory& g, const AnalysisParams& a);

// {"<region>": {"x": [...], "porosity": [...], "mean": ..}} for every porous region (1D along x:
// zones averaged over y in columns)
Json porosity_profile_json(const Problem& P, const ZoneFields& f);

// {"<specimen>": {"initial": .., "final": .., "min": .., "t_us": [...], "porosity": [...]}}: each
// specimen's porosity from its grains' own area against the area its deformed face and backing
// enclose (times after analysis.time_zero)
Json specimen_porosity_json(const Problem& P, const std::vector<SpecimenHistory>& h, const AnalysisParams& a);

// {"<history>": {"field": .., "units": .., "points": n, "samples": m}}: what histories.h5 holds
Json tracers_json(const Problem& P, const std::vector<TracerHistory>& h);

}  // namespace crush
