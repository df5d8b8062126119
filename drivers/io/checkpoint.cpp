#include "io/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include "io/h5io.hpp"

namespace fs = std::filesystem;

namespace crush {

namespace {

constexpr long long kFormatVersion = 1;
constexpr const char* kFormatName = "crush-checkpoint";

// Every registry field (fields.hpp) with a checkpoint name, with its flags: f(info, view).
template <class F>
void visit_state(Problem& P, F&& f) {
  auto each = [&](const FieldInfo& fi, auto& v) {
    if (fi.flags & (kCkpt | kCompare)) f(fi, v);
  };
  for_each_field(static_cast<NodeState&>(P.mesh), each);
  for_each_field(static_cast<CornerState&>(P.mesh), each);
  for_each_field(P.zs, each);
}
// Connectivity and ids: written, and on restart compared with the mesh built from the deck.
template <class F>
void visit_topology(Topology& m, F&& f) {
  f("mesh/zone_region", m.zone_region);
  f("mesh/zone_body", m.zone_body);
  f("mesh/node_body", m.node_body);
  f("mesh/node_corner_offset", m.node_corner_offset);
  f("mesh/node_corner_list", m.node_corner_list);
}

template <class V>
void put(H5Out& h, const std::string& name, const V& v) {
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), v);
  using T = typename V::non_const_value_type;
  if constexpr (std::is_same_v<T, Real>) h.reals(name, m.data(), m.extent(0));
  else h.ints(name, m.data(), m.extent(0));
}

template <class T>
std::vector<T> take(const H5In& h, const std::string& name, size_t n) {
  if constexpr (std::is_same_v<T, Real>) return h.reals(name, n);
  else return h.ints(name, n);
}

std::vector<int> host_zone_nodes(const Mesh& m) {
  auto zn = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  std::vector<int> c(4 * static_cast<size_t>(m.num_zones));
  for (int z = 0; z < m.num_zones; ++z)
    for (int k = 0; k < 4; ++k) c[4 * z + k] = zn(z, k);
  return c;
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw DeckError("--restart " + path + ": " + why);
}

std::string join_lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}
std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> v;
  size_t pos = 0;
  while (pos < s.size()) {
    const size_t e = s.find('\n', pos);
    v.push_back(s.substr(pos, e == std::string::npos ? std::string::npos : e - pos));
    if (e == std::string::npos) break;
    pos = e + 1;
  }
  return v;
}

}  // namespace

std::string schema_fingerprint() {
  const std::string s = schema_text(false);
  unsigned long long h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", h);
  return b;
}

std::string checkpoint_name(long long cycle) {
  char b[40];
  std::snprintf(b, sizeof b, "ckpt_%09lld.h5", cycle);
  return b;
}

long long checkpoint_cycle_from_name(const std::string& f) {
  long long c = -1;
  char tail[8] = {0};
  if (std::sscanf(f.c_str(), "ckpt_%lld.%3s", &c, tail) == 2 && std::string(tail) == "h5" &&
      f.size() == checkpoint_name(c).size())
    return c;
  return -1;
}

void write_checkpoint(const std::string& path, const Problem& Pc, const RunState& rs, const CheckpointMeta& meta,
                      double wall_total) {
  Problem& P = const_cast<Problem&>(Pc);  // visitors take non-const views; nothing is modified
  Kokkos::fence();
  H5Out h(path);
  h.group("meta");
  h.text("meta/format", kFormatName);
  h.integer("meta/format_version", kFormatVersion);
  h.text("meta/crush_version", CRUSH_VERSION);
  h.text("meta/git_hash", CRUSH_GIT_HASH);
  h.text("meta/schema_hash", schema_fingerprint());
  h.text("meta/deck_file", meta.deck_file);
  h.text("meta/deck_text", meta.deck_text);
  h.text("meta/deck_overrides", join_lines(meta.overrides));
  h.text("meta/reason", meta.reason);
  h.text("meta/run_id", meta.run_id);
  h.text("meta/backend", ExecSpace::name());
  h.integer("meta/num_zones", P.mesh.num_zones);
  h.integer("meta/num_nodes", P.mesh.num_nodes);

  h.group("mesh");
  h.group("nodes");
  h.group("zones");
  h.group("corners");
  const auto zn = host_zone_nodes(P.mesh);
  h.ints("mesh/zone_nodes", zn.data(), P.mesh.num_zones, 4);
  visit_topology(P.mesh, [&](const std::string& name, const auto& v) { put(h, name, v); });
  visit_state(P, [&](const FieldInfo& fi, const auto& v) { put(h, fi.ckpt, v); });

  h.group("run");
  h.real("run/t", rs.t);
  h.integer("run/cycle", rs.cycle);
  h.real("run/cand_dt", rs.cand.dt);
  h.integer("run/cand_id", rs.cand.id);
  h.integer("run/cand_cause", rs.cand.cause);
  h.real("run/dt_last", rs.dt_last);
  h.real("run/e_start", rs.e_start);
  {
    std::string names;
    std::vector<double> values;
    for (const auto& [name, w] : rs.work) names += name + "\n", values.push_back(w);
    h.text("run/work_names", names);
    h.reals("run/work", values);
  }
  h.longs("run/limit_count", rs.limit_count.data(), rs.limit_count.size());
  std::vector<long long> lz_zone, lz_count;
  for (const auto& [z, c] : rs.limit_zone) lz_zone.push_back(z), lz_count.push_back(c);
  h.longs("run/limit_zone_ids", lz_zone.data(), lz_zone.size());
  h.longs("run/limit_zone_counts", lz_count.data(), lz_count.size());
  h.text("run/dt_log", rs.dt_log);
  h.real("run/wall_before", wall_total);
  h.integer("run/segment", rs.segment);

  h.group("gauges");
  const size_t ng = rs.gauges.u.size(), ns = rs.gauges.t.size();
  std::vector<double> gu(ng * ns), gv(ng * ns);
  for (size_t g = 0; g < ng; ++g)
    for (size_t i = 0; i < ns; ++i) gu[g * ns + i] = rs.gauges.u[g][i], gv[g * ns + i] = rs.gauges.v[g][i];
  h.reals("gauges/t", rs.gauges.t);
  h.integer("gauges/count", static_cast<long long>(ng));
  h.reals("gauges/u", gu.data(), ng, ns);
  h.reals("gauges/v", gv.data(), ng, ns);

  h.group("histories");  // the tracers' samples, then the specimens' porosity
  h.integer("histories/count", static_cast<long long>(rs.tracers.size()));
  for (size_t i = 0; i < rs.tracers.size(); ++i) {
    const std::string g = "histories/" + std::to_string(i);
    const TracerHistory& T = rs.tracers[i];
    const size_t nt = T.t.size(), np = nt ? T.value.size() / nt : 0;
    h.group(g);
    h.reals(g + "/t", T.t);
    h.reals(g + "/value", T.value.data(), nt, np);
    h.reals(g + "/x", T.x.data(), nt, np);
    h.reals(g + "/y", T.y.data(), nt, np);
  }
  h.group("specimens");
  h.integer("specimens/count", static_cast<long long>(rs.specimens.size()));
  for (size_t i = 0; i < rs.specimens.size(); ++i) {
    const std::string g = "specimens/" + std::to_string(i);
    h.group(g);
    h.reals(g + "/t", rs.specimens[i].t);
    h.reals(g + "/porosity", rs.specimens[i].porosity);
  }

  h.group("snapshots");
  std::vector<double> st;
  std::vector<int> snn, snz;
  std::string files;
  for (const auto& s : rs.snaps) st.push_back(s.t), snn.push_back(s.nn), snz.push_back(s.nz), files += s.file + "\n";
  h.reals("snapshots/t", st);
  h.ints("snapshots/nn", snn);
  h.ints("snapshots/nz", snz);
  h.text("snapshots/files", files);
  h.commit();
}

CheckpointMeta read_checkpoint_meta(const std::string& path) {
  if (!fs::is_regular_file(path)) refuse(path, "no such file");
  CheckpointMeta m;
  try {
    const H5In h(path);
    h.verify(false);
    if (!h.has("meta/format") || h.text("meta/format") != kFormatName) refuse(path, "not a crush checkpoint");
    const long long fv = h.integer("meta/format_version");
    if (fv != kFormatVersion)
      refuse(path, "checkpoint format " + std::to_string(fv) + ", this crush reads format " +
                       std::to_string(kFormatVersion));
    m.crush_version = h.text("meta/crush_version");
    m.git_hash = h.text("meta/git_hash");
    m.schema_hash = h.text("meta/schema_hash");
    if (m.crush_version != CRUSH_VERSION)
      refuse(path, "written by crush " + m.crush_version + " (" + m.git_hash + "), this is crush " + CRUSH_VERSION +
                       " (" + CRUSH_GIT_HASH + "); restart it with the crush that wrote it");
    if (m.schema_hash != schema_fingerprint())
      refuse(path, "written with another deck schema (fingerprint " + m.schema_hash + ", this crush has " +
                       schema_fingerprint() + "); restart it with the crush that wrote it (" + m.git_hash + ")");
    // then every dataset against its checksum (a flipped bit anywhere is refused here); the version
    // and schema come first (read unverified), as the more useful message for a file of another crush
    h.verify(true);
    if (!h.has_checksums()) refuse(path, "has no checksums (altered, or written by a crush before checksums)");
    h.verify_all();
    m.deck_file = h.text("meta/deck_file");
    m.deck_text = h.text("meta/deck_text");
    m.overrides = split_lines(h.text("meta/deck_overrides"));
    m.reason = h.text("meta/reason");
    m.run_id = h.has("meta/run_id") ? h.text("meta/run_id") : "";
    m.cycle = h.integer("run/cycle");
    m.t = h.real("run/t");
    // texts that reach the console, summary.json and the next checkpoint: UTF-8 (the deck's own
    // text is checked by the deck loader, with its line)
    // (an explicit array: nvcc cannot deduce a braced list of pairs in a range-for)
    const std::pair<const char*, const std::string*> texts[] = {
        {"meta/deck_file", &m.deck_file}, {"meta/reason", &m.reason}, {"meta/run_id", &m.run_id},
        {"meta/git_hash", &m.git_hash}};
    for (const auto& wt : texts)
      if (utf8_invalid_at(*wt.second) != std::string::npos) refuse(path, std::string(wt.first) + " is not UTF-8 text");
  } catch (const DeckError&) {
    throw;
  } catch (const std::exception& e) {
    refuse(path, std::string("unreadable checkpoint: ") + e.what());
  }
  return m;
}

void read_checkpoint_state(const std::string& path, Problem& P, RunState& rs) {
  try {
    const H5In h(path);
    if (h.integer("meta/num_zones") != P.mesh.num_zones || h.integer("meta/num_nodes") != P.mesh.num_nodes)
      refuse(path, "its mesh has " + std::to_string(h.integer("meta/num_zones")) + " zones and " +
                       std::to_string(h.integer("meta/num_nodes")) + " nodes, the deck's has " +
                       std::to_string(P.mesh.num_zones) + " and " + std::to_string(P.mesh.num_nodes));
    if (h.ints("mesh/zone_nodes", 4 * static_cast<size_t>(P.mesh.num_zones)) != host_zone_nodes(P.mesh))
      refuse(path, "its connectivity differs from the mesh the deck builds");
    auto check = [&](const std::string& name, const auto& v) {
      using T = typename std::decay_t<decltype(v)>::non_const_value_type;
      auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), v);
      const auto d = take<T>(h, name, m.extent(0));
      if (!std::equal(d.begin(), d.end(), m.data())) refuse(path, "'" + name + "' differs from the mesh the deck builds");
    };
    visit_topology(P.mesh, check);
    visit_state(P, [&](const FieldInfo& fi, const auto& v) {
      if (fi.flags & kCompare) return check(fi.ckpt, v);
      using T = typename std::decay_t<decltype(v)>::non_const_value_type;
      auto m = Kokkos::create_mirror_view(v);
      const auto d = take<T>(h, fi.ckpt, m.extent(0));
      if constexpr (std::is_same_v<T, Real>) {
        // every value in range before it is used: finite everywhere; a density, a volume and a solid
        // fraction that a run can reach (a run stops at the first zone that leaves them)
        const std::string name = fi.ckpt;
        const bool positive = name == "zones/rho" || name == "zones/area";
        for (size_t i = 0; i < d.size(); ++i) {
          if (!std::isfinite(d[i]))
            refuse(path, "'" + name + "' holds a value that is not finite (entry " + std::to_string(i) + ")");
          if (positive && !(d[i] > 0.0))
            refuse(path, "'" + name + "' holds a value that is not positive (entry " + std::to_string(i) + ")");
          if (name == "zones/chi" && !(d[i] > 0.0 && d[i] <= 1.0))
            refuse(path, "'" + name + "' holds a solid fraction outside (0, 1] (entry " + std::to_string(i) + ")");
        }
      }
      std::copy(d.begin(), d.end(), m.data());
      Kokkos::deep_copy(v, m);
    });

    rs.t = h.real("run/t");
    rs.cycle = h.integer("run/cycle");
    rs.cand.dt = h.real("run/cand_dt");
    rs.cand.id = h.integer("run/cand_id");
    rs.cand.cause = static_cast<int>(h.integer("run/cand_cause"));
    rs.dt_last = h.real("run/dt_last");
    rs.e_start = h.real("run/e_start");
    {
      const auto names = split_lines(h.text("run/work_names"));
      const auto values = h.reals("run/work", names.size());
      rs.work.clear();
      for (size_t i = 0; i < names.size(); ++i) rs.work[names[i]] = values[i];
    }
    // every value read is checked before it is used (a checkpoint may come from anywhere)
    if (!(rs.t >= 0.0) || !std::isfinite(rs.t)) refuse(path, "run/t is not a time (negative or not finite)");
    if (rs.cycle < 0) refuse(path, "run/cycle is negative");
    if (!(rs.dt_last >= 0.0) || !std::isfinite(rs.dt_last)) refuse(path, "run/dt_last is not a step (negative or not finite)");
    if (!(rs.cand.dt > 0.0)) refuse(path, "run/cand_dt is not a positive step");
    if (rs.cand.cause < 0 || rs.cand.cause >= num_dt_causes())
      refuse(path, "run/cand_cause " + std::to_string(rs.cand.cause) + " is not a dt cause (0.." +
                       std::to_string(num_dt_causes() - 1) + ")");
    if (rs.cand.id < 0) refuse(path, "run/cand_id is negative");
    rs.limit_count = h.longs("run/limit_count");  // its causes: the built-in ones and the deck's contributors'
    if (rs.limit_count.size() < static_cast<size_t>(kNumBuiltinDtLimits)) refuse(path, "too few dt cause counts");
    if (rs.limit_count.size() > static_cast<size_t>(num_dt_causes()))
      refuse(path, "run/limit_count has " + std::to_string(rs.limit_count.size()) + " dt causes, this run knows " +
                       std::to_string(num_dt_causes()));
    for (long long c : rs.limit_count)
      if (c < 0) refuse(path, "run/limit_count has a negative count");
    const auto lz = h.longs("run/limit_zone_ids"), lc = h.longs("run/limit_zone_counts", lz.size());
    rs.limit_zone.clear();
    for (size_t i = 0; i < lz.size(); ++i) {
      if (lz[i] < 0 || lc[i] < 0) refuse(path, "run/limit_zone_ids or _counts has a negative entry");
      rs.limit_zone[lz[i]] = lc[i];
    }
    for (const auto& [name, w] : rs.work)
      if (!std::isfinite(w)) refuse(path, "run/work of '" + name + "' is not finite");
    if (!std::isfinite(rs.e_start)) refuse(path, "run/e_start is not finite");
    for (const auto& [name, w] : rs.work)
      if (utf8_invalid_at(name) != std::string::npos) refuse(path, "run/work_names is not UTF-8 text");
    rs.dt_log = h.text("run/dt_log");
    if (utf8_invalid_at(rs.dt_log) != std::string::npos) refuse(path, "run/dt_log is not UTF-8 text");
    rs.wall_before = h.real("run/wall_before");
    if (!(rs.wall_before >= 0.0) || !std::isfinite(rs.wall_before)) refuse(path, "run/wall_before is not a duration");
    const long long segment = h.integer("run/segment");
    if (segment < 0 || segment > 1000000) refuse(path, "run/segment " + std::to_string(segment) + " is not a segment count");
    rs.segment = static_cast<int>(segment);

    const size_t ng = static_cast<size_t>(h.integer("gauges/count"));
    if (ng != P.gauges.size())
      refuse(path, "it has " + std::to_string(ng) + " gauges, the deck has " + std::to_string(P.gauges.size()));
    rs.gauges.t = h.reals("gauges/t");
    const size_t ns = rs.gauges.t.size();
    const auto gu = h.reals("gauges/u", ng * ns), gv = h.reals("gauges/v", ng * ns);
    rs.gauges.u.assign(ng, {});
    rs.gauges.v.assign(ng, {});
    for (const double x : rs.gauges.t)
      if (!std::isfinite(x) || x < 0.0) refuse(path, "gauges/t holds a time that is negative or not finite");
    for (size_t i = 0; i < gu.size(); ++i)
      if (!std::isfinite(gu[i]) || !std::isfinite(gv[i])) refuse(path, "gauges/u or gauges/v holds a value that is not finite");
    for (size_t g = 0; g < ng; ++g) {
      rs.gauges.u[g].assign(gu.begin() + g * ns, gu.begin() + (g + 1) * ns);
      rs.gauges.v[g].assign(gv.begin() + g * ns, gv.begin() + (g + 1) * ns);
    }
    const size_t nh = h.has("histories/count") ? static_cast<size_t>(h.integer("histories/count")) : 0;
    if (nh != P.tracers.size())
      refuse(path, "it has " + std::to_string(nh) + " histories, the deck has " + std::to_string(P.tracers.size()));
    rs.tracers.assign(nh, {});
    for (size_t i = 0; i < nh; ++i) {
      const std::string g = "histories/" + std::to_string(i);
      TracerHistory& T = rs.tracers[i];
      T.t = h.reals(g + "/t");
      const size_t n = T.t.size() * P.tracers[i].index.size();
      T.value = h.reals(g + "/value", n), T.x = h.reals(g + "/x", n), T.y = h.reals(g + "/y", n);
      for (const double x : T.t)
        if (!std::isfinite(x) || x < 0.0) refuse(path, g + "/t holds a time that is negative or not finite");
    }
    const size_t nsp = h.has("specimens/count") ? static_cast<size_t>(h.integer("specimens/count")) : 0;
    if (nsp != P.specimens.size())
      refuse(path, "it has " + std::to_string(nsp) + " specimens, the deck has " + std::to_string(P.specimens.size()));
    rs.specimens.assign(nsp, {});
    for (size_t i = 0; i < nsp; ++i) {
      const std::string g = "specimens/" + std::to_string(i);
      rs.specimens[i].t = h.reals(g + "/t");
      rs.specimens[i].porosity = h.reals(g + "/porosity", rs.specimens[i].t.size());
    }
    const auto st = h.reals("snapshots/t");
    const auto snn = h.ints("snapshots/nn", st.size()), snz = h.ints("snapshots/nz", st.size());
    const auto files = split_lines(h.text("snapshots/files"));
    if (files.size() != st.size()) refuse(path, "inconsistent snapshot list");
    rs.snaps.clear();
    for (size_t i = 0; i < st.size(); ++i) {
      // a snapshot is a plain file name crush writes (snap_NNNNN.h5), never a path: the restart
      // copies these files into the new run directory
      const std::string& f = files[i];
      bool plain = f.size() >= 13 && f.rfind("snap_", 0) == 0 && f.compare(f.size() - 3, 3, ".h5") == 0;
      for (size_t k = 5; plain && k + 3 < f.size(); ++k) plain = f[k] >= '0' && f[k] <= '9';
      if (!plain) refuse(path, "snapshot name '" + f + "' is not a snapshot file name (snap_NNNNN.h5)");
      if (snn[i] != P.mesh.num_nodes || snz[i] != P.mesh.num_zones)
        refuse(path, "snapshot " + f + " is of another mesh (" + std::to_string(snn[i]) + " nodes, " +
                         std::to_string(snz[i]) + " zones)");
      if (!std::isfinite(st[i]) || st[i] < 0.0) refuse(path, "snapshot " + f + " has no valid time");
      rs.snaps.push_back({st[i], f, snn[i], snz[i]});
    }
  } catch (const DeckError&) {
    throw;
  } catch (const std::exception& e) {
    refuse(path, std::string("unreadable checkpoint: ") + e.what());
  }
}

std::string resolve_checkpoint(const std::string& arg) {
  if (fs::is_regular_file(arg)) return arg;
  std::string d = arg;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  if (!fs::is_directory(d) && !fs::is_directory(d + ".partial"))
    refuse(arg, "no such checkpoint file or run directory");
  std::vector<std::pair<long long, std::string>> all;
  for (const std::string& dir : {d + "/checkpoints", d + ".partial/checkpoints", d}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      const long long c = checkpoint_cycle_from_name(e.path().filename().string());
      std::error_code lec;  // only regular files: a FIFO named like a checkpoint would block the reader
      if (c >= 0 && fs::is_regular_file(fs::symlink_status(e.path(), lec))) all.emplace_back(c, e.path().string());
    }
  }
  if (all.empty()) refuse(arg, "no checkpoint (checkpoints/ckpt_*.h5) in this run directory or its .partial");
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  // the run the directory belongs to (its marker, or its .partial's): another run's checkpoint
  // dropped into it is passed over (and left where it is), never continued
  std::string own;
  for (const std::string& m : {d + "/.crush_run", d + ".partial/.crush_run"}) {
    std::ifstream in(m);
    for (std::string line; own.empty() && std::getline(in, line);)
      if (line.rfind("id: ", 0) == 0) own = line.substr(4);
    if (!own.empty()) break;
  }
  // the newest checkpoint that is whole: a truncated or corrupt one is passed over, and said so
  std::string why;
  for (const auto& [c, p] : all) {
    try {
      const CheckpointMeta m = read_checkpoint_meta(p);
      if (!own.empty() && m.run_id != own) {
        std::fprintf(stderr, "crush: warning: %s belongs to another run (%s, this directory's is %s): not continued, "
                             "left in place\n", p.c_str(), m.run_id.empty() ? "unknown" : m.run_id.c_str(), own.c_str());
        why += (why.empty() ? "" : "; ") + p + " belongs to another run";
        continue;
      }
      if (!why.empty())
        std::fprintf(stderr, "crush: warning: falling back to %s (cycle %lld): %s\n", p.c_str(), c, why.c_str());
      return p;
    } catch (const DeckError& e) {
      why += (why.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  refuse(arg, "no valid checkpoint: " + why);
}

}  // namespace crush
