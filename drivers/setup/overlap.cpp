#include "setup/overlap.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cmath>
#include <unordered_map>

namespace crush {

OverlapReport measure_overlap(const std::vector<double>& x, const std::vector<double>& y, const std::vector<int>& zn,
                              const std::vector<int>& zone_body, const std::vector<int>& node_body, double tol) {
  OverlapReport r;
  const int nz = static_cast<int>(zone_body.size());
  if (nz == 0) return r;
  // each zone's longest edge; the zones binned by size class (a factor of 2 each), every class on
  // its own grid of cells twice its longest edge: a point inside a quad is within two edges of its
  // centre along each axis, so the 3 x 3 cells around a point hold every zone of a class it can be
  // in. (One grid of twice the longest edge anywhere put thousands of fine grain zones in one cell
  // beside a coarse plate: quadratic.)
  std::vector<double> edge(nz, 0.0);
  double hmax = 0, hmin = 1e300;
  for (int z = 0; z < nz; ++z) {
    for (int k = 0; k < 4; ++k) {
      const int a = zn[4 * z + k], b = zn[4 * z + ((k + 1) & 3)];
      edge[z] = std::max(edge[z], std::hypot(x[b] - x[a], y[b] - y[a]));
    }
    hmax = std::max(hmax, edge[z]);
    if (edge[z] > 0) hmin = std::min(hmin, edge[z]);
  }
  if (!(hmax > 0)) return r;
  const double h = 2.0 * hmax;  // the surface edges' cells (searched only for a node found inside)
  auto cell_of = [](double px, double py, double hc) {
    // row * 2^32 + column as a multiplication: a negative row shifted left is undefined in C++17
    return static_cast<long long>(std::floor(py / hc)) * 4294967296LL + static_cast<long long>(std::floor(px / hc));
  };
  auto cell = [&](double px, double py) { return cell_of(px, py, h); };
  const int nclass = 1 + static_cast<int>(std::floor(std::log2(hmax / hmin)));
  std::vector<int> zclass(nz, 0);
  std::vector<double> class_h(nclass, 0.0);
  for (int z = 0; z < nz; ++z) {
    const int c = edge[z] > 0 ? std::min(nclass - 1, std::max(0, static_cast<int>(std::floor(std::log2(edge[z] / hmin))))) : 0;
    zclass[z] = c;
    class_h[c] = std::max(class_h[c], 2.0 * edge[z]);
  }
  std::vector<std::unordered_map<long long, std::vector<int>>> bins(nclass);
  for (int z = 0; z < nz; ++z) {
    double cx = 0, cy = 0;
    for (int k = 0; k < 4; ++k) cx += 0.25 * x[zn[4 * z + k]], cy += 0.25 * y[zn[4 * z + k]];
    const double hc = class_h[zclass[z]] > 0 ? class_h[zclass[z]] : h;
    bins[zclass[z]][cell_of(cx, cy, hc)].push_back(z);
  }
  // every zone of any class whose 3 x 3 cells around (px, py) hold it, to f (which returns true to stop)
  auto zones_near = [&](double px, double py, const auto& f) {
    for (int c = 0; c < nclass; ++c) {
      if (bins[c].empty()) continue;
      const double hc = class_h[c] > 0 ? class_h[c] : h;
      const long long c0 = cell_of(px, py, hc);
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dx = -1; dx <= 1; ++dx) {
          auto it = bins[c].find(c0 + dy * 4294967296LL + dx);
          if (it == bins[c].end()) continue;
          for (int z : it->second) {
            ++r.zone_tests;
            if (f(z)) return;
          }
        }
    }
  };
  // each body's surface: the zone edges no other zone of it shares (bodies share no nodes), binned
  // by midpoint: a node found inside another body is as deep as its distance to that body's surface
  // (the zone it is in gives only a lower bound: its edges inside the body are not surface)
  std::unordered_map<long long, int> edge_uses;
  auto edge_key = [](int a, int b) { return static_cast<long long>(std::min(a, b)) * 4294967296LL + std::max(a, b); };
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) {
      const int a = zn[4 * z + k], b = zn[4 * z + ((k + 1) & 3)];
      if (a != b) ++edge_uses[edge_key(a, b)];
    }
  std::unordered_map<long long, std::vector<std::array<int, 3>>> sbins;  // (a, b, body) per cell
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) {
      const int a = zn[4 * z + k], b = zn[4 * z + ((k + 1) & 3)];
      if (a == b || edge_uses[edge_key(a, b)] != 1) continue;
      sbins[cell(0.5 * (x[a] + x[b]), 0.5 * (y[a] + y[b]))].push_back({a, b, zone_body[z]});
    }
  auto surface_distance = [&](int n, int body, double lower) {
    double best = 1e300;
    const long long c0 = cell(x[n], y[n]);
    for (long long R = 1; R <= 16; ++R) {
      for (long long dy = -R; dy <= R; ++dy)
        for (long long dx = -R; dx <= R; ++dx) {
          if (std::max(std::llabs(dx), std::llabs(dy)) != R && R > 1) continue;  // the new ring only
          auto it = sbins.find(c0 + dy * 4294967296LL + dx);
          if (it == sbins.end()) continue;
          for (const auto& e : it->second) {
            if (e[2] != body) continue;
            const double ex = x[e[1]] - x[e[0]], ey = y[e[1]] - y[e[0]];
            const double rx = x[n] - x[e[0]], ry = y[n] - y[e[0]];
            double t = (rx * ex + ry * ey) / (ex * ex + ey * ey);
            t = t < 0 ? 0 : (t > 1 ? 1 : t);
            best = std::min(best, std::hypot(rx - t * ex, ry - t * ey));
          }
        }
      // an edge whose midpoint lies beyond this square is at least R h - hmax / 2 away
      if (best <= static_cast<double>(R) * h - 0.5 * hmax) break;
    }
    return best < 1e300 ? std::max(best, lower) : lower;
  };
  const int nn = static_cast<int>(x.size());
  for (int n = 0; n < nn; ++n) {
    double deepest = -1.0;
    int zd = -1;
    zones_near(x[n], y[n], [&](int z) {
      if (zone_body[z] == node_body[n]) return false;
      double depth = 1e300;  // distance inside: the smallest over the zone's edges
      for (int k = 0; k < 4 && depth > tol; ++k) {
        const int a = zn[4 * z + k], b = zn[4 * z + ((k + 1) & 3)];
        if (a == b) continue;
        const double ex = x[b] - x[a], ey = y[b] - y[a], len = std::hypot(ex, ey);
        depth = std::min(depth, (ex * (y[n] - y[a]) - ey * (x[n] - x[a])) / len);
      }
      if (depth > tol && depth > deepest) deepest = depth, zd = z;
      return false;
    });
    if (zd >= 0) {
      ++r.nodes_inside;
      deepest = surface_distance(n, zone_body[zd], deepest);
      if (deepest > r.max_depth) r.max_depth = deepest, r.worst_node = n, r.worst_zone = zd;
    }
  }
  for (int zc = 0; zc < nz; ++zc) {
    double px = 0, py = 0;
    for (int k = 0; k < 4; ++k) px += 0.25 * x[zn[4 * zc + k]], py += 0.25 * y[zn[4 * zc + k]];
    bool found = false;
    zones_near(px, py, [&](int z) {
      if (zone_body[z] == zone_body[zc]) return false;
      double depth = 1e300;
      for (int k = 0; k < 4 && depth > tol; ++k) {
        const int a = zn[4 * z + k], b = zn[4 * z + ((k + 1) & 3)];
        if (a == b) continue;
        const double ex = x[b] - x[a], ey = y[b] - y[a], len = std::hypot(ex, ey);
        depth = std::min(depth, (ex * (py - y[a]) - ey * (px - x[a])) / len);
      }
      if (depth > tol) {
        found = true;
        if (r.centres_inside == 0) r.worst_centre_zone = zc, r.centre_in_zone = z;
        return true;
      }
      return false;
    });
    if (found) ++r.centres_inside;
  }
  return r;
}

}  // namespace crush
