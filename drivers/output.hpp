// crush: what a run writes -- summary.json, final_zones.csv, gauges.csv and HDF5 snapshots with
// an XDMF index (relative paths, one Time per snapshot) that ParaView opens as a time series.
// Every file is written to a temporary name and renamed, so a crash never leaves a half file
// where a good one stood.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "problem.hpp"

namespace crush {

// Write `text` to `path` atomically (write `path`.tmp, then rename).
void write_file_atomic(const std::string& path, const std::string& text);

// A minimal JSON object builder (flat keys, nested objects by pre-rendered values).
class Json {
 public:
  Json& num(const std::string& k, double v);
  Json& integer(const std::string& k, long long v);
  Json& str(const std::string& k, const std::string& v);
  Json& raw(const std::string& k, const std::string& json);
  std::string render(int indent = 0) const;

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};
std::string json_escape(const std::string& s);

// Host copies of the zone-centred output fields.
struct ZoneFields {
  std::vector<double> cx, cy, rho, p, e, u, v, cs, q, chi, cs_eq, sxx, syy, sxy, eps_p, sigma_xx, wp;
  std::vector<int> region, iters;
};
ZoneFields gather_zone_fields(const Problem& P);

void write_final_zones_csv(const std::string& path, const Problem& P);

struct GaugeHistory {
  std::vector<double> t;
  std::vector<std::vector<double>> u, v;  // [gauge][sample]
};
void write_gauges_csv(const std::string& path, const Problem& P, const GaugeHistory& g);

class SnapshotWriter {
 public:
  explicit SnapshotWriter(std::string dir) : dir_(std::move(dir)) {}
  // Writes snap_NNNNN.h5 and rewrites fields.xdmf to list every snapshot so far.
  void write(const Problem& P, double t, int cycle);
  int count() const { return static_cast<int>(snaps_.size()); }
  struct Snap { double t; std::string file; int nn, nz; };
  const std::vector<Snap>& snaps() const { return snaps_; }
  // After a restart: the snapshots the run had written so far (their files already in dir).
  void restore(std::vector<Snap> s, const Problem& P) { snaps_ = std::move(s); if (!snaps_.empty()) write_xdmf(P); }

 private:
  void write_xdmf(const Problem& P) const;
  std::string dir_;
  std::vector<Snap> snaps_;
};

}  // namespace crush
