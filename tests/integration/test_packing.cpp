// Grain packing (drivers/setup/packing.hpp): Eq. 3's mapping, the target porosity reached with no overlap
// and no floating grain, porosity measured two ways, thinning takes the most-coordinated grains,
// determinism, and bad specs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "deck/deck.hpp"
#include "helpers.hpp"
#include "setup/packing.hpp"

using namespace crush;

namespace {
PackSpec small_spec(unsigned seed = 3) {
  PackSpec s;
  s.length = 0.2, s.width = 0.12, s.seed = seed;  // a quarter of the default box: ~150 grains
  return s;
}
// exact overlap test of two squares: separating axes of both
bool overlap(const Grain& a, const Grain& b, double tol) {
  const Grain* g[2] = {&a, &b};
  double cx[2][4], cy[2][4];
  for (int q = 0; q < 2; ++q) {
    const double h = 0.5 * g[q]->side, c = std::cos(g[q]->angle), s = std::sin(g[q]->angle);
    const double lx[4] = {-h, h, h, -h}, ly[4] = {-h, -h, h, h};
    for (int k = 0; k < 4; ++k) cx[q][k] = g[q]->x + c * lx[k] - s * ly[k], cy[q][k] = g[q]->y + s * lx[k] + c * ly[k];
  }
  for (int q = 0; q < 2; ++q)
    for (int k = 0; k < 2; ++k) {  // two axes per square
      const double ax = cx[q][k + 1] - cx[q][k], ay = cy[q][k + 1] - cy[q][k];
      double mn[2] = {1e300, 1e300}, mx[2] = {-1e300, -1e300};
      for (int r = 0; r < 2; ++r)
        for (int i = 0; i < 4; ++i) {
          const double p = cx[r][i] * ax + cy[r][i] * ay;
          mn[r] = std::min(mn[r], p), mx[r] = std::max(mx[r], p);
        }
      const double len = std::hypot(ax, ay);
      if (mx[0] < mn[1] + tol * len || mx[1] < mn[0] + tol * len) return false;  // separated on this axis
    }
  return true;
}
}  // namespace

TEST(Packing, Eq3MapsThePapers3DPorosityTo0265) {
  EXPECT_NEAR(porosity_2d_from_3d(0.35), 0.2651515, 1e-6);  // paper: "0.27"
  EXPECT_NEAR(porosity_2d_from_3d(0.66), 0.5, 1e-15);  // the ranges' ends map onto each other
  EXPECT_NEAR(porosity_2d_from_3d(0.0), 0.0, 1e-15);
}

TEST(Packing, ReachesTheTargetWithoutOverlapOrFloatingGrains) {
  const PackSpec s = small_spec();
  const PackResult r = pack_grains(s);
  ASSERT_GT(r.grains.size(), 50u);
  EXPECT_NEAR(r.porosity, s.porosity, 0.005);
  EXPECT_EQ(r.floating, 0);
  EXPECT_LT(r.porosity_before_thinning, r.porosity);  // pluviation packs denser; thinning loosens
  // no two true squares closer than 1e-3 of a side (Box2D's skin keeps most ~2 um apart, and the
  // final separation pass pushes apart the few it lets press through)
  for (size_t i = 0; i < r.grains.size(); ++i)
    for (size_t j = i + 1; j < r.grains.size(); ++j)
      if (std::hypot(r.grains[i].x - r.grains[j].x, r.grains[i].y - r.grains[j].y) < 1.5 * r.side)
        EXPECT_FALSE(overlap(r.grains[i], r.grains[j], -0.999e-3 * r.side)) << i << " " << j;
  // every grain inside the box
  for (const Grain& g : r.grains) {
    EXPECT_GT(g.x, 0.0);
    EXPECT_LT(g.x, s.length);
    EXPECT_GT(g.y, 0.0);
    EXPECT_LT(g.y, s.width);
  }
  // porosity two independent ways: grain areas vs a rasterised count
  EXPECT_NEAR(rasterised_porosity(r, s, 40), r.porosity, 0.002);
  // thinning took the most-coordinated grains first
  EXPECT_GT(r.mean_coordination_removed, r.mean_coordination_kept);
}

// The mesoscale deck's specimen (620 grains): Box2D lets one pair press 0.03 um into each other
// there; after the separation pass every pair is >= 1e-3 side apart and every grain inside the box.
TEST(Packing, TheMesoscaleSpecimenStartsWithoutOverlap) {
  const PackSpec s = read_pack_spec(crush_test::deck_path("packing/sugar_mesoscale.yaml"));
  const PackResult r = pack_grains(s);
  ASSERT_GT(r.grains.size(), 600u);
  EXPECT_GT(r.separation_shift, 0.0);            // the pass had work to do
  EXPECT_LT(r.separation_shift, 0.01 * r.side);  // and moved no grain more than 1% of a side
  int close = 0;
  for (size_t i = 0; i < r.grains.size(); ++i)
    for (size_t j = i + 1; j < r.grains.size(); ++j)
      if (std::hypot(r.grains[i].x - r.grains[j].x, r.grains[i].y - r.grains[j].y) < 1.5 * r.side) {
        const bool o = overlap(r.grains[i], r.grains[j], -0.999e-3 * r.side);
        EXPECT_FALSE(o) << i << " " << j;
        close += o;
      }
  EXPECT_EQ(close, 0);
}

TEST(Packing, SameSeedSameBytesOtherSeedOtherPacking) {
  const PackSpec a = small_spec(5), b = small_spec(6);
  const std::string d1 = crush_test::scratch_dir("pack1"), d2 = crush_test::scratch_dir("pack2"),
                    d3 = crush_test::scratch_dir("pack3");
  const PackResult r1 = pack_grains(a), r2 = pack_grains(a), r3 = pack_grains(b);
  write_packing(r1, a, d1), write_packing(r2, a, d2), write_packing(r3, b, d3);
  auto text = [](const std::string& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_EQ(text(d1 + "/packing.csv"), text(d2 + "/packing.csv"));
  EXPECT_NE(text(d1 + "/packing.csv"), text(d3 + "/packing.csv"));
  EXPECT_NEAR(r1.porosity, r3.porosity, 0.005);
}

TEST(Packing, UnreachableTargetsAndBadSpecsAreClearErrors) {
  PackSpec s = small_spec();
  s.porosity = 0.8;
  EXPECT_THROW(pack_grains(s), std::invalid_argument);
  try {
    pack_grains(s);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("porosity"), std::string::npos) << e.what();
  }
  s = small_spec();
  s.width = 0.5 * s.grain;  // a box narrower than a grain
  EXPECT_THROW(pack_grains(s), std::invalid_argument);
  const std::string d = crush_test::scratch_dir("packspec");
  const char* bad[] = {"length: -1.0\n", "porosity: 1.5\n", "widht: 0.2\n", "grain: abc\n", "porosity: 0.3\nporosity_3d: 0.35\n"};
  const char* key[] = {"'length'", "'porosity'", "'widht'", "'grain'", "'porosity_3d'"};
  const int line[] = {2, 2, 2, 2, 3};
  for (int i = 0; i < 5; ++i) {
    const std::string f = d + "/bad" + std::to_string(i) + ".yaml";
    std::ofstream(f) << "seed: 1\n" << bad[i];
    try {
      read_pack_spec(f);
      ADD_FAILURE() << "accepted: " << bad[i];
    } catch (const DeckError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(f + ":" + std::to_string(line[i]) + ":"), std::string::npos) << m;
      EXPECT_NE(m.find(key[i]), std::string::npos) << m;
    }
  }
  const std::string f = d + "/good.yaml";
  std::ofstream(f) << "porosity_3d: 0.35\nseed: 9\n";
  const PackSpec g = read_pack_spec(f);
  EXPECT_NEAR(g.porosity, 0.2651515, 1e-6);
  EXPECT_EQ(g.seed, 9u);
}

#include "setup/problem.hpp"

namespace {
// A deck of one assembly piece of sugar grains whose copies come from `source` (packing_file: ... or
// packing_spec: ...), each grain n x n zones.
std::string grain_deck(int n, const std::string& source, const std::string& extra = "") {
  return R"(mesh:
  assembly:
    pieces:
      - name: grain
        region: sugar
        rectangle: {nx: )" + std::to_string(n) + ", ny: " + std::to_string(n) + R"(}
        )" + source + R"(
materials:
  sugar: {eos: {mie_gruneisen: {rho0: 1.5805, c0: 0.304, s: 2.0, gamma0: 1.04}}}
regions:
  sugar: {material: sugar, rho: 1.5805, p: 0.0}
)" + extra + "time: {end: 1.0}\n";
}
}  // namespace

TEST(Packing, AMeshOfThePackingOneBodyPerGrainWithoutOverlap) {
  const PackSpec s = small_spec(4);
  const PackResult r = pack_grains(s);
  const std::string d = crush_test::scratch_dir("pack_mesh");
  write_packing(r, s, d);
  const std::string deck = d + "/deck.yaml";
  std::ofstream(deck) << grain_deck(3, "packing_file: packing.csv", "contact: {}\n");
  const Problem P = build_problem(Deck::load(deck));
  EXPECT_EQ(P.mesh.num_bodies, static_cast<int>(r.grains.size()));
  EXPECT_EQ(P.mesh.num_zones, 9 * static_cast<int>(r.grains.size()));
  auto za = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.zs.zone_area);
  double area = 0;
  for (size_t z = 0; z < za.extent(0); ++z) area += za(z);
  EXPECT_NEAR(1.0 - area / (s.length * s.width), r.porosity, 1e-12);  // the mesh has the packing's porosity
  // two grains moved onto each other: the setup refuses, naming both
  std::ofstream(d + "/packing.csv") << "id,x,y,angle,side\n0,0.1,0.1,0,0.01\n1,0.105,0.1,0.3,0.01\n";
  try {
    build_problem(Deck::load(deck));
    ADD_FAILURE() << "overlapping grains accepted";
  } catch (const DeckError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'grain[0]'"), std::string::npos) << m;
    EXPECT_NE(m.find("'grain[1]'"), std::string::npos) << m;
    EXPECT_NE(m.find("overlap"), std::string::npos) << m;
  }
}

TEST(Packing, ADeckPacksItsSpecimenOnceAndReusesIt) {
  const std::string d = crush_test::scratch_dir("pack_deck");
  std::ofstream(d + "/spec.yaml") << "length: 0.12\nwidth: 0.08\nporosity: 0.27\nseed: 2\n";
  const std::string deck = d + "/deck.yaml";
  std::ofstream(deck) << grain_deck(2, "packing_spec: spec.yaml");
  const Problem P1 = build_problem(Deck::load(deck));
  int caches = 0;
  std::string cache;
  for (const auto& e : std::filesystem::directory_iterator(d + "/.crush_cache")) ++caches, cache = e.path().string();
  ASSERT_EQ(caches, 1);
  const auto t = std::filesystem::last_write_time(cache + "/packing.csv");
  const Problem P2 = build_problem(Deck::load(deck));  // from the cache: the file is not rewritten
  EXPECT_EQ(std::filesystem::last_write_time(cache + "/packing.csv"), t);
  EXPECT_EQ(P1.mesh.num_bodies, P2.mesh.num_bodies);
  EXPECT_GT(P1.mesh.num_bodies, 10);
  std::ofstream(d + "/spec.yaml") << "length: 0.12\nwidth: 0.08\nporosity: 0.27\nseed: 3\n";  // another spec: another packing
  build_problem(Deck::load(deck));
  caches = 0;
  for (const auto& e : std::filesystem::directory_iterator(d + "/.crush_cache")) (void)e, ++caches;
  EXPECT_EQ(caches, 2);
}
