#include "setup/probes.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace crush {

namespace {

struct FieldName {
  const char* name;
  int id;
  bool node;
};
constexpr FieldName kFields[] = {
    {"p", kTrP, false},          {"rho", kTrRho, false},     {"e", kTrE, false},         {"q", kTrQ, false},
    {"chi", kTrChi, false},      {"s_xx", kTrSxx, false},    {"s_yy", kTrSyy, false},    {"s_xy", kTrSxy, false},
    {"eps_p", kTrEpsP, false},   {"sigma_xx", kTrSigmaXx, false}, {"sigma_yy", kTrSigmaYy, false},
    {"u", kTrU, true},           {"v", kTrV, true}};

}  // namespace

bool point_in_quad(const HostMesh& hm, int z, double px, double py, double tol) {
  for (int k = 0; k < 4; ++k) {
    const int a = hm.zone_nodes[4 * z + k], b = hm.zone_nodes[4 * z + ((k + 1) & 3)];
    if (a == b) continue;
    const double ex = hm.x[b] - hm.x[a], ey = hm.y[b] - hm.y[a];
    const double c = (ex * (py - hm.y[a]) - ey * (px - hm.x[a])) / std::hypot(ex, ey);  // distance to the left
    if (c < -tol) return false;
  }
  return true;
}

int nearest_corner(const HostMesh& hm, int z, double x, double y) {
  int best = hm.zone_nodes[4 * z];
  double bd = 1e300;
  for (int k = 0; k < 4; ++k) {
    const int n = hm.zone_nodes[4 * z + k];
    const double d = std::hypot(hm.x[n] - x, hm.y[n] - y);
    if (d < bd) bd = d, best = n;
  }
  return best;
}

int zone_holding(const HostMesh& hm, double x, double y, double tol) {
  for (int z = 0; z < hm.num_zones(); ++z) {
    double h = 0, xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (int k = 0; k < 4; ++k) {
      const int a = hm.zone_nodes[4 * z + k], b = hm.zone_nodes[4 * z + ((k + 1) & 3)];
      h = std::max(h, std::hypot(hm.x[b] - hm.x[a], hm.y[b] - hm.y[a]));
      xmin = std::min(xmin, hm.x[a]), xmax = std::max(xmax, hm.x[a]);
      ymin = std::min(ymin, hm.y[a]), ymax = std::max(ymax, hm.y[a]);
    }
    const double t = tol * h;
    if (x < xmin - t || x > xmax + t || y < ymin - t || y > ymax + t) continue;
    if (point_in_quad(hm, z, x, y, t)) return z;
  }
  return -1;
}

void place_tracers(const DeckNode& root, Problem& P, const HostMesh& hm) {
  std::set<std::string> names;
  const auto list = root.child("histories").list();
  if (list.size() > 1000) root.child("histories").fail("", std::to_string(list.size()) + " histories: at most 1000");
  size_t points = 0;
  for (const auto& h : list) {
    Tracer T;
    T.name = h.str("name");
    if (!names.insert(T.name).second) h.fail("name", "duplicate history name '" + T.name + "'");
    if (T.name.empty() || T.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") !=
                              std::string::npos || T.name[0] == '.')
      h.fail("name", "a history name is letters, digits, '_', '-' and '.' (it names a group of histories.h5)");
    T.field = h.str("field");
    for (const auto& f : kFields)
      if (T.field == f.name) T.field_id = f.id, T.node = f.node;
    T.every = static_cast<int>(h.integer("every"));
    const bool line = h.has("line");
    if (line == (h.has("x") || h.has("y")))
      h.fail(line ? "line" : "x", line ? "give a point (x, y) or a line, not both" : "missing: a point (x, y) or a line");
    std::vector<std::pair<double, double>> pts;
    if (line) {
      const DeckNode L = h.child("line");
      const auto a = L.reals("from"), b = L.reals("to");
      if (a.size() != 2) L.fail("from", "a point: [x, y]");
      if (b.size() != 2) L.fail("to", "a point: [x, y]");
      const int n = static_cast<int>(L.integer("points"));
      for (int i = 0; i < n; ++i) {
        const double s = n > 1 ? static_cast<double>(i) / (n - 1) : 0.5;
        pts.emplace_back(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]));
      }
    } else {
      if (!h.has("x")) h.fail("x", "missing required key (a point needs x and y)");
      if (!h.has("y")) h.fail("y", "missing required key (a point needs x and y)");
      pts.emplace_back(h.real("x"), h.real("y"));
    }
    for (const auto& [x, y] : pts) {
      const int z = zone_holding(hm, x, y);
      if (z < 0) {
        if (!line)
          h.fail("x", "history point (" + std::to_string(x) + ", " + std::to_string(y) + ") is in no zone of the mesh");
        continue;  // a line crossing a pore or a gap: that point has no material to follow
      }
      T.index.push_back(T.node ? nearest_corner(hm, z, x, y) : z);
      T.x0.push_back(x);
      T.y0.push_back(y);
    }
    if (T.index.empty()) h.fail("line", "no point of the line lies in a zone of the mesh");
    points += T.index.size();
    if (points > 1000000) h.fail("", "more than 10^6 history points in all");
    P.tracers.push_back(std::move(T));
  }
}

void find_specimens(const DeckNode& root, Problem& P, const HostMesh& hm) {
  const DeckNode mesh = root.child("mesh");
  if (mesh.only_key() != "layers") return;
  if (P.hp.geometry == kRz) return;  // an area fraction: planar strips only
  const auto stack = mesh.child("layers").child("stack").list();
  auto packed = [](const DeckNode& ln) { return ln.has("packing") || ln.has("packing_file"); };
  for (size_t i = 1; i + 1 < stack.size(); ++i) {
    if (!packed(stack[i]) || packed(stack[i - 1]) || packed(stack[i + 1])) continue;
    const std::string name = stack[i].str("name");
    const auto face = hm.node_sets.find(stack[i - 1].str("name") + ".xmax");
    const auto back = hm.node_sets.find(stack[i + 1].str("name") + ".xmin");
    const auto bodies = hm.body_names.find(name);
    if (face == hm.node_sets.end() || back == hm.node_sets.end() || bodies == hm.body_names.end()) continue;
    Specimen S;
    S.name = name;
    std::vector<int> f = face->second, b = back->second;
    // counter-clockwise: up the backing's face, then down the impact face's back
    std::stable_sort(b.begin(), b.end(), [&](int p, int q) { return hm.y[p] < hm.y[q]; });
    std::stable_sort(f.begin(), f.end(), [&](int p, int q) { return hm.y[p] > hm.y[q]; });
    S.outline = b;
    S.outline.insert(S.outline.end(), f.begin(), f.end());
    const std::set<int> mine(bodies->second.begin(), bodies->second.end());
    for (int z = 0; z < hm.num_zones(); ++z)
      if (mine.count(hm.zone_body[z])) S.grain_zones.push_back(z);
    P.specimens.push_back(std::move(S));
  }
}

}  // namespace crush
