#include "run/summary.hpp"

#include <algorithm>
#include <cmath>

#include "hydro/dt_vote.hpp"
#include "io/h5io.hpp"
#include "setup/overlap.hpp"

namespace crush {

// Bodies by name (the names without an index): first and last body id and the count, for the
// pictures and for users (a grain's body id is in every snapshot).
Json body_groups_json(const Problem& P) {
  Json j = Json::object();
  for (const auto& [name, ids] : P.body_names) {
    if (name.find('[') != std::string::npos || ids.empty()) continue;
    j[name] = {{"first", *std::min_element(ids.begin(), ids.end())},
               {"last", *std::max_element(ids.begin(), ids.end())},
               {"count", ids.size()}};
  }
  return j;
}

// The geometric overlap of the bodies at every snapshot of the run (read back from the snapshot
// files, so a restarted run reports the same): an independent check on the contact.
Json snapshot_overlap_json(const Problem& P, const std::string& dir, const std::vector<SnapshotWriter::Snap>& snaps) {
  const Mesh& m = P.mesh;
  auto zb = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_body);
  auto nb = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_body);
  auto zn = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  const int nz = m.num_zones, nn = m.num_nodes;
  std::vector<int> zbv(zb.data(), zb.data() + nz), nbv(nb.data(), nb.data() + nn), znv(4 * static_cast<size_t>(nz));
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) znv[4 * z + k] = zn(z, k);
  // overlap_tolerance x the shortest boundary segment at t = 0 (it was the first snapshot's: a run
  // whose first snapshot came late in a crushed pack measured against a crushed segment)
  const double tol = P.overlap_tolerance * P.overlap_length;
  Json per = Json::array();
  double worst = 0.0, worst_t = 0.0;
  int worst_nodes = 0, worst_centres = 0;
  Json skipped = Json::array();  // snapshots that could not be read: named, never silently left out
  for (const auto& sn : snaps) {
    std::vector<double> xy;
    try {
      xy = H5In(dir + "/" + sn.file).reals("coordinates");
    } catch (const std::exception& e) {
      skipped.push_back({{"file", sn.file}, {"t", sn.t}, {"reason", e.what()}});
      continue;
    }
    if (xy.size() != 2 * static_cast<size_t>(nn)) {
      skipped.push_back({{"file", sn.file}, {"t", sn.t}, {"reason", "coordinates are not 2 x the run's node count"}});
      continue;
    }
    std::vector<double> x(nn), y(nn);
    for (int n = 0; n < nn; ++n) x[n] = xy[2 * n], y[n] = xy[2 * n + 1];
    const OverlapReport r = measure_overlap(x, y, znv, zbv, nbv, 1e-9 * tol);
    Json e = {{"t", sn.t}, {"nodes_inside", r.nodes_inside}, {"max_depth_cm", r.max_depth},
              {"zone_centres_inside", r.centres_inside}};
    if (r.worst_node >= 0)
      e["deepest"] = {{"node", r.worst_node}, {"body", nbv[r.worst_node]}, {"x", x[r.worst_node]}, {"y", y[r.worst_node]},
                      {"inside_zone", r.worst_zone}, {"of_body", zbv[r.worst_zone]}};
    per.push_back(e);
    if (r.max_depth >= worst) worst = r.max_depth, worst_t = sn.t;
    worst_nodes = std::max(worst_nodes, r.nodes_inside);
    worst_centres = std::max(worst_centres, r.centres_inside);
  }
  Json j;
  j["tolerance_cm"] = tol;
  j["within_tolerance"] = worst <= tol;
  j["max_depth_cm"] = worst;
  j["at_t"] = worst_t;
  j["max_nodes_inside"] = worst_nodes;
  // zone centres inside another body: overlap that no node shows (bodies wrapped around each
  // other's corners, docs/validation.md "Specimen porosity and grain interpenetration")
  j["max_zone_centres_inside"] = worst_centres;
  j["snapshots"] = per;
  if (!skipped.empty()) j["snapshots_not_read"] = skipped;
  return j;
}

Json to_json(const Contact& contact, double work) {
  const ContactStats& cs = contact.stats();
  Json cj;
  cj["capture_cm"] = contact.capture();
  cj["searches"] = cs.searches;
  cj["searches_triggered"] = cs.searches_triggered;
  cj["candidate_pairs_last_search"] = cs.candidates;
  cj["active_pairs_last_step"] = cs.active;
  cj["max_active_pairs"] = cs.max_active;
  cj["max_penetration_cm"] = cs.max_penetration;
  cj["sweeps_mean"] = cs.sweep_steps > 0 ? static_cast<double>(cs.sweeps) / cs.sweep_steps : 0.0;
  cj["sweeps_max"] = cs.max_sweeps;
  cj["rebound_sweeps_mean"] = cs.rebound_steps > 0 ? static_cast<double>(cs.rebound_sweeps) / cs.rebound_steps : 0.0;
  cj["search_seconds"] = cs.search_seconds;
  cj["enforce_seconds"] = cs.enforce_seconds;
  cj["work"] = json_num(work);
  cj["method"] = contact.params().method == kContactPenalty ? "penalty" : "kinematic";
  if (contact.params().method == kContactPenalty) cj["spring_energy"] = json_num(cs.stored_energy);
  return cj;
}

Json momentum_json(const Problem& P) {
  // x is exchanged only with prescribed-velocity and fixed nodes (symmetry planes and frictionless
  // walls along x push in y); y also with the symmetry planes
  const Mesh& mesh = P.mesh;
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_mass);
  auto hu = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_u);
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), mesh.node_v);
  double px = 0, py = 0, scale = 0;
  for (size_t n = 0; n < m.extent(0); ++n) px += m(n) * hu(n), py += m(n) * hv(n), scale += m(n) * std::fabs(hu(n));
  Json j;
  j["momentum_initial"] = {json_num(P.momentum0[0]), json_num(P.momentum0[1])};
  j["momentum_final"] = {json_num(px), json_num(py)};
  j["momentum_x_relative_change"] =
      json_num(P.momentum0[0] != 0 ? (px - P.momentum0[0]) / std::fabs(P.momentum0[0]) : px / (scale > 0 ? scale : 1.0));
  return j;
}

Json dt_limits_json(const RunState& rs, Gid* top_zone) {
  Json limits = Json::object();
  for (int l = 0; l < static_cast<int>(rs.limit_count.size()); ++l) limits[dt_cause_name(l)] = rs.limit_count[l];
  Gid top = -1;
  long long top_count = 0;
  for (const auto& [z, c] : rs.limit_zone)
    if (c > top_count) top = z, top_count = c;
  *top_zone = top;
  return limits;
}

int porous_max_iterations(const ZoneState& zs) {
  auto im = Kokkos::create_mirror_view_and_copy(HostSpace(), zs.zone_iters_max);
  int mx = 0;
  for (size_t z = 0; z < im.extent(0); ++z) mx = std::max(mx, im(z));
  return mx;
}

}  // namespace crush
