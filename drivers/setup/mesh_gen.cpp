#include "setup/mesh_gen.hpp"

#include <cmath>
#include <stdexcept>

namespace crush {

HostMesh generate_blocks(const std::vector<BlockSpec>& blocks, double height, int ny, double x0,
                         double y0, double skew) {
  HostMesh m;
  if (blocks.empty()) throw std::runtime_error("mesh: no blocks");
  // node columns: x position, body, and which block edge they are
  struct Col { double x; int body; };
  std::vector<Col> cols;
  std::vector<int> first_col(blocks.size()), zone_col0(blocks.size());
  double x = x0;
  int zcol = 0;
  for (size_t b = 0; b < blocks.size(); ++b) {
    const auto& B = blocks[b];
    const bool share = b > 0 && blocks[b - 1].body == B.body;
    if (!share) cols.push_back({x, B.body});
    first_col[b] = static_cast<int>(cols.size()) - 1;
    for (int i = 1; i <= B.nx; ++i) cols.push_back({x + B.length * i / B.nx, B.body});
    zone_col0[b] = zcol;
    zcol += B.nx;
    x += B.length;
  }
  const double xlen = x - x0;
  const int ncol = static_cast<int>(cols.size());
  const int nrow = ny + 1;
  m.x.resize(static_cast<size_t>(ncol) * nrow);
  m.y.resize(m.x.size());
  m.node_body.resize(m.x.size());
  auto nid = [&](int c, int j) { return j * ncol + c; };
  for (int j = 0; j < nrow; ++j)
    for (int c = 0; c < ncol; ++c) {
      const int n = nid(c, j);
      const double yy = y0 + height * j / ny;
      double xx = cols[c].x;
      const bool interior_x = c > 0 && c < ncol - 1;
      if (skew > 0.0 && interior_x)  // Saltzman: x += (ny - j) dy sin(pi x/L)
        xx += skew * (height - (yy - y0)) * std::sin(M_PI * (xx - x0) / xlen);
      m.x[n] = xx;
      m.y[n] = yy;
      m.node_body[n] = cols[c].body;
    }
  int nbody = 0;
  for (const auto& B : blocks) nbody = std::max(nbody, B.body + 1);
  m.num_bodies = nbody;
  // zones row by row, x fastest
  const int nzx = zcol;
  m.zone_nodes.reserve(4 * static_cast<size_t>(nzx) * ny);
  for (int j = 0; j < ny; ++j)
    for (size_t b = 0; b < blocks.size(); ++b)
      for (int i = 0; i < blocks[b].nx; ++i) {
        const int c = first_col[b] + i;
        m.zone_nodes.insert(m.zone_nodes.end(), {nid(c, j), nid(c + 1, j), nid(c + 1, j + 1), nid(c, j + 1)});
        int region = blocks[b].region;
        const double yc = y0 + height * (j + 0.5) / ny;
        for (const auto& [ymin, r] : blocks[b].bands)
          if (yc > ymin) region = r;
        m.zone_region.push_back(region);
        m.zone_body.push_back(blocks[b].body);
      }
  // sets
  auto column = [&](int c) {
    std::vector<int> v;
    for (int j = 0; j < nrow; ++j) v.push_back(nid(c, j));
    return v;
  };
  m.node_sets["xmin"] = column(0);
  m.node_set_normal["xmin"] = {-1.0, 0.0};
  m.node_sets["xmax"] = column(ncol - 1);
  m.node_set_normal["xmax"] = {1.0, 0.0};
  std::vector<int> bot, top;
  for (int c = 0; c < ncol; ++c) bot.push_back(nid(c, 0)), top.push_back(nid(c, ny));
  m.node_sets["ymin"] = bot;
  m.node_set_normal["ymin"] = {0.0, -1.0};
  m.node_sets["ymax"] = top;
  m.node_set_normal["ymax"] = {0.0, 1.0};
  for (const auto& B : blocks) m.body_names[B.name] = {B.body};
  for (size_t b = 0; b < blocks.size(); ++b) {
    m.node_sets[blocks[b].name + ".xmin"] = column(first_col[b]);
    m.node_set_normal[blocks[b].name + ".xmin"] = {-1.0, 0.0};
    m.node_sets[blocks[b].name + ".xmax"] = column(first_col[b] + blocks[b].nx);
    m.node_set_normal[blocks[b].name + ".xmax"] = {1.0, 0.0};
  }
  return m;
}

HostMesh generate_polar(double radius, int nr, int ntheta, double angle_deg, int region, double r_inner) {
  HostMesh m;
  const double th = angle_deg * M_PI / 180.0;
  if (r_inner > 0.0) {  // an annular sector: rings i = 0..nr from r_inner to radius, all quads
    auto nid = [&](int i, int j) { return i * (ntheta + 1) + j; };
    for (int i = 0; i <= nr; ++i)
      for (int j = 0; j <= ntheta; ++j) {
        const double r = r_inner + (radius - r_inner) * i / nr, a = th * j / ntheta;
        m.x.push_back(r * std::cos(a));
        m.y.push_back(r * std::sin(a));
      }
    m.node_body.assign(m.x.size(), 0);
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < ntheta; ++j) {
        m.zone_nodes.insert(m.zone_nodes.end(), {nid(i, j), nid(i + 1, j), nid(i + 1, j + 1), nid(i, j + 1)});
        m.zone_region.push_back(region);
        m.zone_body.push_back(0);
      }
    std::vector<int> t0, t1, outer, inner;
    for (int i = 0; i <= nr; ++i) t0.push_back(nid(i, 0)), t1.push_back(nid(i, ntheta));
    for (int j = 0; j <= ntheta; ++j) outer.push_back(nid(nr, j)), inner.push_back(nid(0, j));
    m.node_sets["theta_min"] = t0;
    m.node_set_normal["theta_min"] = {0.0, -1.0};
    m.node_sets["theta_max"] = t1;
    m.node_set_normal["theta_max"] = {-std::sin(th), std::cos(th)};
    m.node_sets["outer"] = outer;
    m.node_sets["inner"] = inner;
    m.body_names["polar"] = {0};
    return m;
  }
  // node 0 is the origin; ring i (1..nr), angle j (0..ntheta): 1 + (i-1)(ntheta+1) + j
  m.x.push_back(0.0);
  m.y.push_back(0.0);
  for (int i = 1; i <= nr; ++i)
    for (int j = 0; j <= ntheta; ++j) {
      const double r = radius * i / nr, a = th * j / ntheta;
      m.x.push_back(r * std::cos(a));
      m.y.push_back(r * std::sin(a));
    }
  m.node_body.assign(m.x.size(), 0);
  auto nid = [&](int i, int j) { return i == 0 ? 0 : 1 + (i - 1) * (ntheta + 1) + j; };
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < ntheta; ++j) {
      if (i == 0)
        m.zone_nodes.insert(m.zone_nodes.end(), {0, nid(1, j), nid(1, j + 1), 0});
      else
        m.zone_nodes.insert(m.zone_nodes.end(), {nid(i, j), nid(i + 1, j), nid(i + 1, j + 1), nid(i, j + 1)});
      m.zone_region.push_back(region);
      m.zone_body.push_back(0);
    }
  std::vector<int> t0{0}, t1{0}, outer;
  for (int i = 1; i <= nr; ++i) t0.push_back(nid(i, 0)), t1.push_back(nid(i, ntheta));
  for (int j = 0; j <= ntheta; ++j) outer.push_back(nid(nr, j));
  m.node_sets["theta_min"] = t0;
  m.node_set_normal["theta_min"] = {0.0, -1.0};
  m.node_sets["theta_max"] = t1;
  m.node_set_normal["theta_max"] = {-std::sin(th), std::cos(th)};
  m.node_sets["outer"] = outer;
  m.node_sets["origin"] = {0};
  m.body_names["polar"] = {0};
  return m;
}

}  // namespace crush
