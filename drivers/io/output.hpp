// crush: what a run writes -- summary.json, final_zones.csv, gauges.csv and HDF5 snapshots with
// an XDMF index (relative paths, one Time per snapshot) that ParaView opens as a time series.
// Every file is written to a temporary name and renamed, so a crash never leaves a half file
// where a good one stood.
#pragma once
#include <cmath>
#include <string>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "setup/problem.hpp"

namespace crush {

// Write `text` to `path` atomically (write `path`.tmp, then rename).
void write_file_atomic(const std::string& path, const std::string& text);

// JSON documents (summary.json, metrics) through nlohmann-json, keys in insertion order.
using Json = nlohmann::ordered_json;
// A double for JSON: a non-finite value becomes null (JSON has no NaN or Inf).
inline Json json_num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// Host copies of the zone-centred output fields.
struct ZoneFields {
  std::vector<double> cx, cy, rho, p, e, u, v, cs, q, chi, cs_eq, sxx, syy, sxy, eps_p, sigma_xx, wp, chi_lag;
  std::vector<int> region, iters;
};
ZoneFields gather_zone_fields(const Problem& P);

void write_final_zones_csv(const std::string& path, const Problem& P);

struct GaugeHistory {
  std::vector<double> t;
  std::vector<std::vector<double>> u, v;  // [gauge][sample]
};
void write_gauges_csv(const std::string& path, const Problem& P, const GaugeHistory& g);

// A tracer's samples: value, x and y row-major [sample][point] (x, y: where the zone's centroid or
// the node is at that time).
struct TracerHistory {
  std::vector<double> t, value, x, y;
};
// A specimen's porosity against time.
struct SpecimenHistory {
  std::vector<double> t, porosity;
};
// histories.h5: a group per tracer (t, value, x, y, x0, y0, index, field, units, kind); nothing
// when the deck has no histories.
void write_histories_h5(const std::string& path, const Problem& P, const std::vector<TracerHistory>& h);
// The units of a tracer field ("" dimensionless).
const char* tracer_units(int field_id);

class SnapshotWriter {
 public:
  explicit SnapshotWriter(std::string dir) : dir_(std::move(dir)) {}
  // Writes snap_NNNNN.h5 and adds it to fields.xdmf (which lists every snapshot so far).
  void write(const Problem& P, double t, int cycle);
  int count() const { return static_cast<int>(snaps_.size()); }
  struct Snap { double t; std::string file; int nn, nz; };
  const std::vector<Snap>& snaps() const { return snaps_; }
  // After a restart: the snapshots the run had written so far (their files already in dir).
  void restore(std::vector<Snap> s, const Problem& P) { snaps_ = std::move(s); if (!snaps_.empty()) write_xdmf(P); }

 private:
  void write_xdmf(const Problem& P) const;
  void append_xdmf(const Problem& P) const;
  std::string dir_;
  std::vector<Snap> snaps_;
};

}  // namespace crush
