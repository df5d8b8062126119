#include "setup/packing.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "io/output.hpp"

namespace crush {

namespace {
constexpr double kUnits = 100.0;  // Box2D units per cm (1 unit = 0.1 mm)

[[noreturn]] void bad(const std::string& key, const std::string& why) { throw std::invalid_argument(key + ": " + why); }

// The four corners of a square grain (cm).
void corners(const Grain& g, double cx[4], double cy[4]) {
  const double h = 0.5 * g.side, c = std::cos(g.angle), s = std::sin(g.angle);
  const double lx[4] = {-h, h, h, -h}, ly[4] = {-h, -h, h, h};
  for (int k = 0; k < 4; ++k) cx[k] = g.x + c * lx[k] - s * ly[k], cy[k] = g.y + s * lx[k] + c * ly[k];
}

// Distance between two convex quads (0 when they touch or overlap): the smallest vertex-edge distance.
double seg_dist(double px, double py, double ax, double ay, double bx, double by) {
  const double tx = bx - ax, ty = by - ay;
  double t = ((px - ax) * tx + (py - ay) * ty) / (tx * tx + ty * ty);
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return std::hypot(px - ax - t * tx, py - ay - t * ty);
}
double quad_gap(const Grain& a, const Grain& b) {
  double ax[4], ay[4], bx[4], by[4];
  corners(a, ax, ay);
  corners(b, bx, by);
  double d = 1e300;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) {
      d = std::min(d, seg_dist(ax[i], ay[i], bx[k], by[k], bx[(k + 1) & 3], by[(k + 1) & 3]));
      d = std::min(d, seg_dist(bx[i], by[i], ax[k], ay[k], ax[(k + 1) & 3], ay[(k + 1) & 3]));
    }
  return d;
}

// Neighbour lists: grains whose true squares are within `gap` of each other.
std::vector<std::vector<int>> contacts(const std::vector<Grain>& g, double gap) {
  std::vector<std::vector<int>> nb(g.size());
  const double reach = 0.75 * std::sqrt(2.0) * 2.0 * (g.empty() ? 0.0 : g[0].side) + gap;
  // a sort along x keeps this near-linear
  std::vector<int> order(g.size());
  for (size_t i = 0; i < g.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return g[a].x < g[b].x || (g[a].x == g[b].x && a < b); });
  for (size_t p = 0; p < order.size(); ++p)
    for (size_t q = p + 1; q < order.size() && g[order[q]].x - g[order[p]].x <= reach; ++q) {
      const int a = order[p], b = order[q];
      if (std::fabs(g[a].y - g[b].y) > reach) continue;
      if (quad_gap(g[a], g[b]) <= gap) nb[a].push_back(b), nb[b].push_back(a);
    }
  for (auto& v : nb) std::sort(v.begin(), v.end());
  return nb;
}

// Corners of a grain's true square, counter-clockwise.
void grain_corners(const Grain& g, double* cx, double* cy) {
  const double c = std::cos(g.angle), sn = std::sin(g.angle), h = 0.5 * g.side;
  const double px[4] = {-h, h, h, -h}, py[4] = {-h, -h, h, h};
  for (int k = 0; k < 4; ++k) cx[k] = g.x + c * px[k] - sn * py[k], cy[k] = g.y + sn * px[k] + c * py[k];
}

// Separating-axis distance of two convex quads: the largest over both quads' edge normals of the
// smallest signed distance of the other's corners (negative: they overlap by that much), and the
// axis (unit, pointing from a to b).
double sat_gap(const Grain& a, const Grain& b, double& nx, double& ny) {
  double ax[4], ay[4], bx[4], by[4];
  grain_corners(a, ax, ay);
  grain_corners(b, bx, by);
  double best = -1e300;
  for (int pass = 0; pass < 2; ++pass) {
    const double* px = pass ? bx : ax;
    const double* py = pass ? by : ay;
    const double* qx = pass ? ax : bx;
    const double* qy = pass ? ay : by;
    for (int i = 0; i < 4; ++i) {
      const double ex = px[(i + 1) & 3] - px[i], ey = py[(i + 1) & 3] - py[i], l = std::hypot(ex, ey);
      const double mx = ey / l, my = -ex / l;  // outward normal of a counter-clockwise edge
      double d = 1e300;
      for (int k = 0; k < 4; ++k) d = std::min(d, (qx[k] - px[i]) * mx + (qy[k] - py[i]) * my);
      if (d > best) best = d, nx = pass ? -mx : mx, ny = pass ? -my : my;
    }
  }
  return best;
}

// Box2D keeps touching grains ~2 um apart (its polygon skins) but lets a few press through them by a
// fraction of a micron; a mesh must start without overlap. Push every pair closer than min_gap apart
// along its separating axis (half each) and every grain back inside the box, sweep after sweep in a
// fixed order, until none is left. Returns the largest total displacement of a grain.
double separate_grains(std::vector<Grain>& g, double min_gap, double L, double W) {
  std::vector<double> mx(g.size(), 0.0), my(g.size(), 0.0);
  for (int sweep = 0; sweep < 200; ++sweep) {
    const auto nb = contacts(g, 2.0 * min_gap);
    bool moved = false;
    for (size_t a = 0; a < g.size(); ++a)
      for (int b : nb[a]) {
        if (b <= static_cast<int>(a)) continue;
        double nx = 0, ny = 0;
        const double d = sat_gap(g[a], g[b], nx, ny);
        if (d >= min_gap) continue;
        const double push = 0.5 * (2.0 * min_gap - d);  // aim past min_gap: the SAT gap grows slower than the push
        g[a].x -= push * nx, g[a].y -= push * ny, g[b].x += push * nx, g[b].y += push * ny;
        mx[a] -= push * nx, my[a] -= push * ny, mx[b] += push * nx, my[b] += push * ny;
        moved = true;
      }
    for (size_t a = 0; a < g.size(); ++a) {
      double cx[4], cy[4];
      grain_corners(g[a], cx, cy);
      double x0 = cx[0], x1 = cx[0], y0 = cy[0], y1 = cy[0];
      for (int k = 1; k < 4; ++k)
        x0 = std::min(x0, cx[k]), x1 = std::max(x1, cx[k]), y0 = std::min(y0, cy[k]), y1 = std::max(y1, cy[k]);
      const double dx = x0 < min_gap ? min_gap - x0 : (x1 > L - min_gap ? L - min_gap - x1 : 0.0);
      const double dy = y0 < min_gap ? min_gap - y0 : (y1 > W - min_gap ? W - min_gap - y1 : 0.0);
      if (dx != 0 || dy != 0) g[a].x += dx, g[a].y += dy, mx[a] += dx, my[a] += dy, moved = true;
    }
    if (!moved) {
      double worst = 0;
      for (size_t a = 0; a < g.size(); ++a) worst = std::max(worst, std::hypot(mx[a], my[a]));
      return worst;
    }
  }
  bad("porosity", "cannot separate the packed grains (too dense for their box?)");
}
}  // namespace

double porosity_2d_from_3d(double n3, double n3_min, double n3_max, double n2_min, double n2_max) {
  const double D = (n3_max - n3) / (n3_max - n3_min);
  return n2_max - D * (n2_max - n2_min);
}

PackResult pack_grains(const PackSpec& s) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(s.length > 0)) bad("length", "must be positive");
  if (!(s.width > 0)) bad("width", "must be positive");
  if (!(s.grain > 0)) bad("grain", "must be positive");
  if (!(s.porosity > 0 && s.porosity < 1)) bad("porosity", "must be in (0, 1)");
  const double side = s.area_equivalent ? s.grain * std::sqrt(M_PI) / 2.0 : s.grain;
  if (s.width < 2 * side || s.length < 2 * side) bad("width", "the box must be at least two grains wide and long");
  // Box2D's polygons need an area above ~1e-7 of its units (0.1 mm): a grain below 1 um would
  // abort it; and the rained grains are counted before anything is allocated
  if (side < 1e-4) bad("grain", "a grain side of " + std::to_string(side * 1e4) + " um is below the 1 um Box2D can pack");
  if (const double n = 1.3 * s.length * s.width * 0.85 / (side * side); n > 2.0e6) {
    char b[200];
    std::snprintf(b, sizeof b, "%.3g grains would be rained into the %g x %g cm box: at most 2e6 (a larger grain, or a "
                               "smaller box)", n, s.length, s.width);
    bad("grain", b);
  }
  PackResult R;
  R.side = side;
  R.target = s.porosity;

  // ---- deposition: grains rained along -x into the box, in Box2D units ----
  b2World world(b2Vec2(-10.0f, 0.0f));
  const float L = static_cast<float>(s.length * kUnits), W = static_cast<float>(s.width * kUnits);
  const float h = static_cast<float>(0.5 * side * kUnits);
  const float H = 3.0f * L + 20.0f * h;  // the walls' height: room above the bed for the falling grains
  b2BodyDef gd;
  b2Body* ground = world.CreateBody(&gd);
  b2EdgeShape e;
  e.SetTwoSided(b2Vec2(0, 0), b2Vec2(0, W));
  ground->CreateFixture(&e, 0.0f);
  e.SetTwoSided(b2Vec2(0, 0), b2Vec2(H, 0));
  ground->CreateFixture(&e, 0.0f);
  e.SetTwoSided(b2Vec2(0, W), b2Vec2(H, W));
  ground->CreateFixture(&e, 0.0f);
  // enough grains to fill the box 1.3 times at the packing fraction of a loose square packing
  const int n_total = static_cast<int>(std::ceil(1.3 * s.length * s.width * 0.85 / (side * side)));
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<b2Body*> bodies;
  b2PolygonShape box;
  // the polygon is the true square; Box2D's skin (b2_polygonRadius = 1 um each) keeps touching grains
  // 2 um apart, so the true squares never overlap (the mesh built on them starts without overlap)
  box.SetAsBox(h, h);
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = 1.0f;
  fd.friction = static_cast<float>(s.friction);
  fd.restitution = static_cast<float>(s.restitution);
  const int per_row = std::max(1, static_cast<int>(W / (3.0f * h)));
  const float dt = 1.0f / 120.0f;
  int steps = 0;
  float top = 0.0f;  // the bed's top
  while (static_cast<int>(bodies.size()) < n_total) {
    // a row of grains at random positions (on separate slots across the width) above the bed
    const float x0 = top + 6.0f * h;
    for (int k = 0; k < per_row && static_cast<int>(bodies.size()) < n_total; ++k) {
      if (U(rng) < 0.3) continue;  // not every slot: the rows do not fall as a lattice
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      const float slot = W / per_row;
      bd.position.Set(x0 + static_cast<float>(U(rng)) * 2.0f * h,
                      slot * (k + 0.5f) + static_cast<float>(U(rng) - 0.5) * (slot - 2.9f * h));
      bd.angle = static_cast<float>(U(rng) * M_PI / 2);
      b2Body* b = world.CreateBody(&bd);
      b->CreateFixture(&fd);
      bodies.push_back(b);
    }
    for (int i = 0; i < 15; ++i, ++steps) world.Step(dt, 8, 3);
    top = 0.0f;
    for (b2Body* b : bodies)
      if (b->GetLinearVelocity().Length() < 0.5f) top = std::max(top, b->GetPosition().x + 1.5f * h);
    if (steps > s.max_steps) bad("max_steps", "the deposition did not finish in " + std::to_string(s.max_steps) + " steps");
  }
  for (int i = 0; i < 2000 && steps < s.max_steps; ++i, ++steps) {  // settle
    world.Step(dt, 8, 3);
    bool awake = false;
    for (b2Body* b : bodies) awake = awake || b->IsAwake();
    if (!awake) break;
  }
  // ---- light compression: a piston on the bed's top, pressed by a force of `press` x the bed's weight ----
  {
    float xtop = 0.0f, mass = 0.0f;
    for (b2Body* b : bodies) xtop = std::max(xtop, b->GetPosition().x + 1.5f * h), mass += b->GetMass();
    b2BodyDef pd;
    pd.type = b2_dynamicBody;
    pd.position.Set(xtop + 2.0f * h, 0.5f * W);
    pd.fixedRotation = true;
    b2Body* piston = world.CreateBody(&pd);
    b2PolygonShape ps;
    ps.SetAsBox(h, 0.5f * W - 2.0f * b2_polygonRadius);
    piston->CreateFixture(&ps, 1.0f);
    const b2Vec2 push(-static_cast<float>(s.press) * 10.0f * mass, 0.0f);
    for (int i = 0; i < 600; ++i, ++steps) {
      piston->ApplyForceToCenter(push, true);
      world.Step(dt, 8, 3);
    }
    world.DestroyBody(piston);
    for (int i = 0; i < 300; ++i, ++steps) world.Step(dt, 8, 3);
  }
  R.steps = steps;
  // ---- the specimen: the grains wholly inside the box [0, length] ----
  std::vector<Grain> all;
  for (b2Body* b : bodies) {
    Grain g{0, b->GetPosition().x / kUnits, b->GetPosition().y / kUnits, static_cast<double>(b->GetAngle()), side, 0};
    double cx[4], cy[4];
    corners(g, cx, cy);
    bool inside = true;
    for (int k = 0; k < 4; ++k) inside = inside && cx[k] <= s.length;
    if (inside) all.push_back(g);
  }
  R.deposited = static_cast<int>(all.size());
  const double box_area = s.length * s.width, ga = side * side;
  auto porosity = [&](size_t n) { return 1.0 - static_cast<double>(n) * ga / box_area; };
  R.porosity_before_thinning = porosity(all.size());
  if (R.porosity_before_thinning > s.porosity + 1e-9)
    bad("porosity", "the pluviated bed is already looser (" + std::to_string(R.porosity_before_thinning) +
                        ") than the target: thinning only removes grains (press harder, or aim looser)");
  // ---- thinning: remove the grain with the highest coordination (ties: a seeded order) ----
  const double gap = s.contact_gap * side;
  auto nb = contacts(all, gap);
  std::vector<int> coord(all.size()), prio(all.size());
  for (size_t i = 0; i < all.size(); ++i) coord[i] = static_cast<int>(nb[i].size()), prio[i] = static_cast<int>(i);
  std::shuffle(prio.begin(), prio.end(), rng);
  auto hist = [](const std::vector<int>& c, const std::vector<char>& alive) {
    std::vector<int> hh(13, 0);
    for (size_t i = 0; i < c.size(); ++i)
      if (alive[i]) ++hh[std::min(c[i], 12)];
    return hh;
  };
  std::vector<char> alive(all.size(), 1);
  R.coordination_hist_before = hist(coord, alive);
  double sum_before = 0;
  for (int c : coord) sum_before += c;
  R.mean_coordination_before = all.empty() ? 0 : sum_before / all.size();
  size_t n_alive = all.size();
  const size_t n_keep = static_cast<size_t>(std::ceil((1.0 - s.porosity) * box_area / ga - 1e-9));
  double sum_removed = 0;
  while (n_alive > n_keep) {
    int best = -1;
    for (size_t i = 0; i < all.size(); ++i) {
      if (!alive[i]) continue;
      // never leave a neighbour floating (with no contact left)
      bool ok = true;
      for (int j : nb[i]) ok = ok && (!alive[j] || coord[j] > 1);
      if (!ok) continue;
      if (best < 0 || coord[i] > coord[best] || (coord[i] == coord[best] && prio[i] < prio[best])) best = static_cast<int>(i);
    }
    if (best < 0) bad("porosity", "cannot thin to the target without leaving grains floating");
    alive[best] = 0;
    sum_removed += coord[best];
    ++R.removed;
    --n_alive;
    for (int j : nb[best])
      if (alive[j]) --coord[j];
  }
  R.mean_coordination_removed = R.removed ? sum_removed / R.removed : 0.0;
  R.coordination_hist_after = hist(coord, alive);
  double sum_after = 0;
  for (size_t i = 0; i < all.size(); ++i)
    if (alive[i]) {
      Grain g = all[i];
      g.id = static_cast<int>(R.grains.size());
      g.coordination = coord[i];
      sum_after += coord[i];
      if (coord[i] == 0) ++R.floating;
      R.grains.push_back(g);
    }
  R.mean_coordination_after = R.grains.empty() ? 0 : sum_after / R.grains.size();
  R.mean_coordination_kept = R.mean_coordination_after;
  R.porosity = porosity(R.grains.size());
  R.separation_shift = separate_grains(R.grains, 1e-3 * side, s.length, s.width);
  R.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return R;
}

double rasterised_porosity(const PackResult& r, const PackSpec& s, int cells_per_side) {
  const double hcell = r.side / cells_per_side;
  const int nx = static_cast<int>(std::ceil(s.length / hcell)), ny = static_cast<int>(std::ceil(s.width / hcell));
  std::vector<char> solid(static_cast<size_t>(nx) * ny, 0);
  for (const Grain& g : r.grains) {
    const double c = std::cos(g.angle), sn = std::sin(g.angle), h = 0.5 * g.side;
    const int i0 = std::max(0, static_cast<int>((g.x - g.side) / hcell)), i1 = std::min(nx - 1, static_cast<int>((g.x + g.side) / hcell));
    const int j0 = std::max(0, static_cast<int>((g.y - g.side) / hcell)), j1 = std::min(ny - 1, static_cast<int>((g.y + g.side) / hcell));
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) {
        const double px = (i + 0.5) * hcell - g.x, py = (j + 0.5) * hcell - g.y;
        const double lx = c * px + sn * py, ly = -sn * px + c * py;  // into the grain's frame
        if (std::fabs(lx) <= h && std::fabs(ly) <= h) solid[static_cast<size_t>(i) * ny + j] = 1;
      }
  }
  double in = 0, tot = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double cx = (i + 0.5) * hcell, cy = (j + 0.5) * hcell;
      if (cx > s.length || cy > s.width) continue;
      tot += 1, in += solid[static_cast<size_t>(i) * ny + j];
    }
  return 1.0 - in / tot;
}

void write_packing(const PackResult& r, const PackSpec& s, const std::string& dir) {
  std::string csv = "id,x,y,angle,side,coordination\n";
  char b[160];
  for (const Grain& g : r.grains) {
    std::snprintf(b, sizeof b, "%d,%.17g,%.17g,%.17g,%.17g,%d\n", g.id, g.x, g.y, g.angle, g.side, g.coordination);
    csv += b;
  }
  write_file_atomic(dir + "/packing.csv", csv);
  Json j;
  j["grains"] = r.grains.size();
  j["porosity"] = r.porosity;
  j["target"] = r.target;
  j["porosity_before_thinning"] = r.porosity_before_thinning;
  j["deposited_in_box"] = r.deposited;
  j["removed"] = r.removed;
  j["floating"] = r.floating;
  j["side_cm"] = r.side;
  j["equivalent_diameter_cm"] = s.grain;
  j["equivalent"] = s.area_equivalent ? "area" : "side";
  j["box_cm"] = {s.length, s.width};
  j["coordination_mean_before"] = r.mean_coordination_before;
  j["coordination_mean_after"] = r.mean_coordination_after;
  j["coordination_mean_removed"] = r.mean_coordination_removed;
  j["coordination_histogram_before"] = r.coordination_hist_before;
  j["coordination_histogram_after"] = r.coordination_hist_after;
  j["seed"] = s.seed;
  j["engine"] = "Box2D " + std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) + "." +
                std::to_string(b2_version.revision);
  j["box2d_steps"] = r.steps;
  j["separation_shift_cm"] = r.separation_shift;
  j["wall_seconds"] = r.wall_seconds;
  write_file_atomic(dir + "/packing.json", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace crush

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>

#include "deck/deck.hpp"

namespace crush {

PackSpec read_pack_spec(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw DeckError(file + ": cannot open the packing spec");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw DeckError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                    ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw DeckError(file + ":1:1: the packing spec must be a map of `key: value` lines");
  auto where = [&](const YAML::Node& n, const std::string& key) {
    return file + ":" + std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1) + ": key '" +
           key + "'";
  };
  const std::set<std::string> known{"length", "width", "grain", "equivalent", "porosity", "porosity_3d",
                                    "range_3d", "range_2d", "friction", "restitution", "press", "contact_gap",
                                    "seed", "max_steps"};
  PackSpec s;
  std::set<std::string> seen;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.Scalar();
    // a key given twice is refused, as in a deck (yaml-cpp would keep the first without a word)
    if (!seen.insert(k).second) throw DeckError(where(it->first, k) + ": duplicate key");
    if (!known.count(k)) {
      std::string all;
      for (const auto& x : known) all += " " + x;
      throw DeckError(where(it->first, k) + ": unknown key; allowed:" + all);
    }
  }
  auto real = [&](const std::string& k, double lo, double hi, double def) {
    if (!root[k]) return def;
    double v;
    try {
      v = root[k].as<double>();
    } catch (const YAML::Exception&) {
      throw DeckError(where(root[k], k) + ": '" + root[k].Scalar() + "' is not a number");
    }
    if (!(v > lo && v <= hi)) throw DeckError(where(root[k], k) + ": value out of range (" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  };
  s.length = real("length", 0.0, 100.0, s.length);
  s.width = real("width", 0.0, 100.0, s.width);
  s.grain = real("grain", 0.0, 10.0, s.grain);
  if (root["equivalent"]) {
    const std::string e = root["equivalent"].Scalar();
    if (e != "area" && e != "side") throw DeckError(where(root["equivalent"], "equivalent") + ": must be area or side");
    s.area_equivalent = e == "area";
  }
  if (root["porosity"] && root["porosity_3d"])
    throw DeckError(where(root["porosity_3d"], "porosity_3d") + ": give porosity (2D) or porosity_3d, not both");
  s.porosity = real("porosity", 0.0, 0.999999, s.porosity);
  if (root["porosity_3d"]) {
    const double n3 = real("porosity_3d", 0.0, 0.999999, 0.35);
    std::vector<double> r3{0.0, 0.66}, r2{0.0, 0.5};
    for (auto [k, r] : {std::make_pair(std::string("range_3d"), &r3), std::make_pair(std::string("range_2d"), &r2)})
      if (root[k]) {
        try {
          *r = root[k].as<std::vector<double>>();
        } catch (const YAML::Exception&) {
          throw DeckError(where(root[k], k) + ": must be [min, max]");
        }
        if (r->size() != 2 || !((*r)[0] < (*r)[1])) throw DeckError(where(root[k], k) + ": must be [min, max], min < max");
      }
    s.porosity = porosity_2d_from_3d(n3, r3[0], r3[1], r2[0], r2[1]);
    if (!(s.porosity > 0 && s.porosity < 1)) throw DeckError(where(root["porosity_3d"], "porosity_3d") + ": maps to a 2D porosity outside (0, 1)");
  }
  s.friction = real("friction", -1e-300, 10.0, s.friction);
  s.restitution = real("restitution", -1e-300, 1.0, s.restitution);
  s.press = real("press", -1e-300, 1000.0, s.press);
  s.contact_gap = real("contact_gap", 0.0, 1.0, s.contact_gap);
  // whole numbers, as the deck loader has them: a fractional seed (1.9) is refused, not truncated
  auto whole = [&](const std::string& k, double lo, double hi, double def) {
    const double v = real(k, lo, hi, def);
    if (root[k] && v != std::floor(v)) throw DeckError(where(root[k], k) + ": '" + root[k].Scalar() + "' is not an integer");
    return v;
  };
  s.seed = static_cast<unsigned>(whole("seed", -1.0, 4294967295.0, s.seed));
  s.max_steps = static_cast<int>(whole("max_steps", 0.0, 1e8, s.max_steps));
  return s;
}

}  // namespace crush
