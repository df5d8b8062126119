// The mesoscale case's pieces: mesh.layers (plates, a packed layer, side walls, one width), node-set
// and line-averaged gauges, the pre-arrival fluctuation metric. The whole case over its first 3 us
// is tests/integration/check_meso.sh (Mesoscale.DeterminismRestartConservation).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "deck/deck.hpp"
#include "helpers.hpp"
#include "io/metrics.hpp"
#include "setup/problem.hpp"

using namespace crush;

namespace {
// face (0.05 cm, 5 um zones) | two grains from a packing file | backing, 0.03 cm wide, with walls
std::string layers_deck(const std::string& csv) {
  return R"(title: layers
mesh:
  layers:
    width: 0.03
    gap: 1.0e-4
    stack:
      - {name: face, region: plate, length: 0.05, zone: 0.005}
      - {name: sugar, region: grains, zones_per_side: 2, packing_file: )" + csv + R"(, packing_length: 0.03}
      - {name: backing, region: plate, length: 0.04, zone: 0.005}
    side_walls: {region: plate, thickness: 0.01, zone: 0.005, overhang: 0.02}
materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
  sugar:
    eos: {mie_gruneisen: {rho0: 1.58, c0: 0.304, s: 2.0, gamma0: 1.04}}
    strength: {shear_modulus: 0.1, yield: {constant: {Y0: 1.1e-3}}}
regions:
  plate: {material: kelf, rho: 2.02, p: 0.0, velocity: [0.01, 0.0]}
  grains: {material: sugar, rho: 1.58, p: 0.0}
contact:
  pairs: [{a: sugar, b: face}, {a: sugar, b: backing}, {a: sugar, b: sugar}]
boundaries:
  - {nodes: walls, type: fixed}
gauges:
  - {name: centre, nodes: face.xmax}
  - {name: line, nodes: face.xmax, average: line}
  - {name: low, nodes: face.xmax, y: 0.0}
time: {end: 0.01}
)";
}
std::string grains_csv() {
  const std::string f = crush_test::scratch_dir("layers") + "/grains.csv";
  std::ofstream(f) << "id,x,y,angle,side,coordination\n0,0.008,0.008,0.1,0.0106,1\n1,0.02,0.02,0.3,0.0106,1\n";
  return f;
}
}  // namespace

TEST(Layers, StackPlatesGrainsAndWallsWithOneWidth) {
  const Problem P = build_problem(Deck::from_string(layers_deck(grains_csv())));
  // face, 2 grains, backing, 2 walls
  EXPECT_EQ(P.mesh.num_bodies, 6);
  EXPECT_EQ(P.body_names.at("sugar").size(), 2u);
  EXPECT_EQ(P.body_names.at("face"), std::vector<int>{0});
  EXPECT_EQ(P.body_names.at("backing"), std::vector<int>{3});
  // 0.05 x 0.03 in 5 um zones -> 10 x 6; grains 2 x 2; backing 8 x 6; walls (0.03 + 0.04) / 0.005 = 14 x 2
  EXPECT_EQ(P.mesh.num_zones, 60 + 2 * 4 + 48 + 2 * 28);
  // ymin / ymax: the plates' nodes on y = 0 / y = width (7 face + 9 backing columns... each 11 + 9)
  EXPECT_EQ(P.node_sets.at("ymin").size(), 11u + 9u);
  EXPECT_EQ(P.node_sets.at("walls").size(), 2u * 3u * 15u);
  auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_x);
  auto hy = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_y);
  // the grains sit on the layer's floor: face end + gap + the file's x
  double gx = 0;
  for (int n : P.node_sets.at("sugar[0].xmin")) gx += hx(n) / 3.0;
  double fx = 0;
  for (int n : P.node_sets.at("face.xmax")) fx = std::max(fx, hx(n));
  EXPECT_NEAR(fx, 0.05, 1e-15);
  // sugar[0]'s xmin edge centre: x = 0.05 + 1e-4 + 0.008 - (side/2) cos(0.1) (turned by 0.1 rad)
  EXPECT_NEAR(gx, 0.05 + 1e-4 + 0.008 - 0.0053 * std::cos(0.1), 1e-12);
  // the backing starts one gap after the packing box (0.03 long)
  double bx = 1e9;
  for (int n : P.node_sets.at("backing.xmin")) bx = std::min(bx, hx(n));
  EXPECT_NEAR(bx, 0.05 + 1e-4 + 0.03 + 1e-4, 1e-14);
  // the walls are one gap outside the width and reach `overhang` past the packed layer
  double wlo = 1e9, whi = -1e9, wx0 = 1e9;
  for (int n : P.node_sets.at("walls")) wlo = std::min(wlo, hy(n)), whi = std::max(whi, hy(n)), wx0 = std::min(wx0, hx(n));
  EXPECT_NEAR(wlo, -1e-4 - 0.01, 1e-14);
  EXPECT_NEAR(whi, 0.03 + 1e-4 + 0.01, 1e-14);
  EXPECT_NEAR(wx0, 0.05 + 1e-4 - 0.02, 1e-14);
}

TEST(Layers, LineGaugeWeighsTheWholeSetPointGaugeTakesItsCentre) {
  const Problem P = build_problem(Deck::from_string(layers_deck(grains_csv())));
  ASSERT_EQ(P.gauges.size(), 3u);
  auto hy = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_y);
  const Gauge& c = P.gauges[0];
  EXPECT_FALSE(c.line);
  EXPECT_NEAR(hy(c.node), 0.015, 1e-15);  // 7 nodes over 0.03: the middle one is the centre
  EXPECT_NEAR(hy(P.gauges[2].node), 0.0, 1e-15);
  const Gauge& l = P.gauges[1];
  ASSERT_TRUE(l.line);
  ASSERT_EQ(l.nodes.size(), 7u);
  double sum = 0, ymean = 0;
  for (size_t i = 0; i < l.nodes.size(); ++i) sum += l.w[i], ymean += l.w[i] * hy(l.nodes[i]);
  EXPECT_NEAR(sum, 1.0, 1e-15);
  EXPECT_NEAR(ymean, 0.015, 1e-15);  // the trapezoid mean of y over [0, 0.03]
  EXPECT_NEAR(l.w.front(), 0.5 * l.w[1], 1e-15);  // trapezoid: half weights at the ends
  EXPECT_NEAR(l.w[1], 1.0 / 6.0, 1e-15);
}

TEST(Layers, LineGaugeAveragesAVelocityProfile) {
  // the plates move at 0.01 cm/us; the recorded line and point gauges at t = 0 are exactly that
  const auto out = crush_test::run_deck_text(layers_deck(grains_csv()), "layers_run");
  ASSERT_EQ(out.result.exit_code, 0) << out.result.message;
  ASSERT_EQ(out.gauge_names.size(), 3u);
  for (int g = 0; g < 3; ++g) EXPECT_DOUBLE_EQ(out.gauges.u[g][0], 0.01);
  // later the face pushes the grains: the line gauge is the weighted mean of the face's edge nodes
  // (checked against the final node velocities, recorded at the same instant)
  const Problem P = build_problem(Deck::from_string(layers_deck(grains_csv())));
  double mean = 0;
  for (size_t i = 0; i < P.gauges[1].nodes.size(); ++i) mean += P.gauges[1].w[i] * out.node_u[P.gauges[1].nodes[i]];
  EXPECT_NEAR(out.gauges.u[1].back(), mean, 1e-15);
}

TEST(Metrics, PreArrivalRmsOfAQuietAndANoisyGauge) {
  // a gauge at rest, then noise of amplitude a (sinusoid: rms a / sqrt 2) from 1 to 5 us, then the
  // wave at 6 us: the window [0, arrival - 0.5] = [0, 5.5] holds 4 us of noise in 5.5 us
  AnalysisParams ap;
  std::vector<double> t, u;
  const double a = 1e-4;
  for (int i = 0; i <= 9000; ++i) {
    const double ti = i * 1e-3;
    t.push_back(ti);
    double v = (ti > 1.0 && ti < 5.0) ? a * std::sin(2 * M_PI * 7.0 * ti) : 0.0;
    if (ti >= 6.0) v = 0.015;
    u.push_back(v);
  }
  const GaugeMetrics m = gauge_metrics(t, u, ap);
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(m.arrival, 6.0, 1e-3);
  EXPECT_NEAR(m.pre_rms, a / std::sqrt(2.0) * std::sqrt(4.0 / 5.5), 0.01 * a);
  EXPECT_NEAR(m.pre_max, a, 1e-3 * a);
  // the same without the noise: zero
  for (auto& v : u) v = v > 0.01 ? v : 0.0;
  EXPECT_EQ(gauge_metrics(t, u, ap).pre_rms, 0.0);
}
