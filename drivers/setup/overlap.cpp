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
  double hmax = 0;  // bucket size: the largest zone edge
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) {
      const int a = zn[4 * z + k], b = zn[4 * z + ((k + 1) & 3)];
      hmax = std::max(hmax, std::hypot(x[b] - x[a], y[b] - y[a]));
    }
  if (!(hmax > 0)) return r;
  // a point inside a quad is within two edges of its centre along each axis: cells of 2 hmax, 3 x 3
  const double h = 2.0 * hmax;
  auto cell = [&](double px, double py) {
    // row * 2^32 + column as a multiplication: a negative row shifted left is undefined in C++17
    return static_cast<long long>(std::floor(py / h)) * 4294967296LL + static_cast<long long>(std::floor(px / h));
  };
  std::unordered_map<long long, std::vector<int>> bins;
  for (int z = 0; z < nz; ++z) {
    double cx = 0, cy = 0;
    for (int k = 0; k < 4; ++k) cx += 0.25 * x[zn[4 * z + k]], cy += 0.25 * y[zn[4 * z + k]];
    bins[cell(cx, cy)].push_back(z);
  }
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
    const long long c0 = cell(x[n], y[n]);
    double deepest = -1.0;
    int zd = -1;
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx) {
        auto it = bins.find(c0 + dy * 4294967296LL + dx);
        if (it == bins.end()) continue;
        for (int z : it->second) {
          if (zone_body[z] == node_body[n]) continue;
          double depth = 1e300;  // distance inside: the smallest over the zone's edges
          for (int k = 0; k < 4 && depth > tol; ++k) {
            const int a = zn[4 * z + k], b = zn[4 * z + ((k + 1) & 3)];
            if (a == b) continue;
            const double ex = x[b] - x[a], ey = y[b] - y[a], len = std::hypot(ex, ey);
            depth = std::min(depth, (ex * (y[n] - y[a]) - ey * (x[n] - x[a])) / len);
          }
          if (depth > tol && depth > deepest) deepest = depth, zd = z;
        }
      }
    if (zd >= 0) {
      ++r.nodes_inside;
      deepest = surface_distance(n, zone_body[zd], deepest);
      if (deepest > r.max_depth) r.max_depth = deepest, r.worst_node = n, r.worst_zone = zd;
    }
  }
  for (int zc = 0; zc < nz; ++zc) {
    double px = 0, py = 0;
    for (int k = 0; k < 4; ++k) px += 0.25 * x[zn[4 * zc + k]], py += 0.25 * y[zn[4 * zc + k]];
    const long long c0 = cell(px, py);
    bool found = false;
    for (long long dy = -1; dy <= 1 && !found; ++dy)
      for (long long dx = -1; dx <= 1 && !found; ++dx) {
        auto it = bins.find(c0 + dy * 4294967296LL + dx);
        if (it == bins.end()) continue;
        for (int z : it->second) {
          if (zone_body[z] == zone_body[zc]) continue;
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
            break;
          }
        }
      }
    if (found) ++r.centres_inside;
  }
  return r;
}

}  // namespace crush
