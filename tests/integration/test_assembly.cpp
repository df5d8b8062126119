// The restructured cycle's new parts: surfaces derived from connectivity, the mesh assembler (many
// placed bodies), the node-force seam (contributors, split vs fused node phase) and the open dt vote.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "deck/deck.hpp"
#include "helpers.hpp"
#include "hydro/integrator.hpp"
#include "kernel_probes.hpp"
#include "setup/problem.hpp"
#include "mesh/surface.hpp"

using namespace crush;

namespace {
template <class V>
std::vector<typename V::non_const_value_type> host(const V& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  return std::vector<typename V::non_const_value_type>(h.data(), h.data() + h.size());
}

// Per body: segment count, signed area enclosed by its segments (shoelace), and the smallest
// outward-normal . (midpoint - body centroid) over its segments (> 0 for a convex body whose
// normals point out).
struct BodySurface {
  int segments = 0;
  double enclosed = 0.0, min_outward = 1e300, area = 0.0, cx = 0.0, cy = 0.0, mass = 0.0;
};
std::vector<BodySurface> body_surfaces(const Problem& P) {
  const auto x = host(P.mesh.node_x), y = host(P.mesh.node_y), nm = host(P.mesh.node_mass);
  const auto nb = host(P.mesh.node_body), zb = host(P.mesh.zone_body);
  const auto za = host(P.zs.zone_area);
  const auto n0 = host(P.surface.seg_node0), n1 = host(P.surface.seg_node1), sb = host(P.surface.seg_body);
  std::vector<BodySurface> b(P.mesh.num_bodies);
  for (size_t z = 0; z < za.size(); ++z) b[zb[z]].area += za[z];
  for (size_t n = 0; n < x.size(); ++n) b[nb[n]].cx += nm[n] * x[n], b[nb[n]].cy += nm[n] * y[n], b[nb[n]].mass += nm[n];
  for (auto& s : b) s.cx /= s.mass, s.cy /= s.mass;
  for (size_t g = 0; g < n0.size(); ++g) {
    BodySurface& s = b[sb[g]];
    const double ax = x[n0[g]], ay = y[n0[g]], bx = x[n1[g]], by = y[n1[g]];
    ++s.segments;
    s.enclosed += 0.5 * (ax * by - bx * ay);
    const double tx = bx - ax, ty = by - ay, len = std::hypot(tx, ty);
    const double nx = ty / len, ny = -tx / len;  // the tangent turned by -90 degrees
    s.min_outward = std::min(s.min_outward, nx * (0.5 * (ax + bx) - s.cx) + ny * (0.5 * (ay + by) - s.cy));
  }
  return b;
}

// 100 squares of 3 x 3 zones (1 mm), on a 10 x 10 grid 2 mm apart, each turned by its own angle.
std::string hundred_squares_deck(double p) {
  std::string s = R"(title: hundred_squares
mesh:
  assembly:
    pieces:
      - name: grain
        region: grains
        rectangle: {length: 0.1, height: 0.1, nx: 3, ny: 3}
        placements:
)";
  for (int i = 0; i < 100; ++i) {
    char b[160];
    std::snprintf(b, sizeof b, "          - {x: %.3f, y: %.3f, angle: %.2f}\n", 0.2 * (i % 10), 0.2 * (i / 10),
                  3.7 * i - 180.0);
    s += b;
  }
  s += R"(materials:
  air: {eos: {ideal_gas: {gamma: 1.4}}}
regions:
  grains: {material: air, rho: 1.0, p: )" + std::to_string(p) + R"(}
time: {end: 1.0}
)";
  return s;
}
}  // namespace

TEST(Surface, TwoBodyStripIsClosedAndOutward) {
  const std::string deck = R"(mesh:
  blocks:
    height: 1.0
    ny: 3
    stack:
      - {name: a, region: gas, length: 1.0, nx: 4, body: 0}
      - {name: b, region: gas, length: 2.0, nx: 5, body: 1}
materials:
  air: {eos: {ideal_gas: {gamma: 1.4}}}
regions:
  gas: {material: air, rho: 1.0, p: 1.0}
time: {end: 1.0}
)";
  const Problem P = build_problem(Deck::from_string(deck, "strip"));
  EXPECT_EQ(surface_defects(P.surface), "");
  const auto b = body_surfaces(P);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].segments, 2 * (4 + 3));
  EXPECT_EQ(b[1].segments, 2 * (5 + 3));
  for (const auto& s : b) {
    EXPECT_NEAR(s.enclosed, s.area, 1e-14);  // counter-clockwise: encloses the body, positively
    EXPECT_GT(s.min_outward, 0.0);
  }
  // the named parts: ymin of the strip has nx segments per body, the internal interface none
  EXPECT_EQ(P.surface_parts.at("ymin").size(), 9u);
  EXPECT_EQ(P.surface_parts.at("a.xmax").size(), 3u);  // body a's right side is on its surface
  EXPECT_EQ(P.surface.num_boundary_nodes, 2 * (4 + 3) + 2 * (5 + 3));
}

TEST(Surface, PolarPieSkipsTheCentreTrianglesZeroEdges) {
  const std::string deck = R"(mesh:
  polar: {radius: 1.0, nr: 3, ntheta: 4, angle: 90, region: gas}
materials:
  air: {eos: {ideal_gas: {gamma: 1.4}}}
regions:
  gas: {material: air, rho: 1.0, p: 1.0}
time: {end: 1.0}
)";
  const Problem P = build_problem(Deck::from_string(deck, "pie"));
  EXPECT_EQ(surface_defects(P.surface), "");
  const auto b = body_surfaces(P);
  EXPECT_EQ(b[0].segments, 4 + 2 * 3);  // the arc and the two radii; no zero-length centre edge
  EXPECT_NEAR(b[0].enclosed, b[0].area, 1e-14);
  EXPECT_EQ(P.surface_parts.at("outer").size(), 4u);
}

TEST(Assembly, HundredPlacedSquaresRenumberedClosedAndRunning) {
  Problem P = build_problem(Deck::from_string(hundred_squares_deck(1.0e-3), "hundred"));
  const int nb = 100, zpb = 9, npb = 16;
  ASSERT_EQ(P.mesh.num_bodies, nb);
  ASSERT_EQ(P.mesh.num_zones, nb * zpb);
  ASSERT_EQ(P.mesh.num_nodes, nb * npb);  // no node shared between copies
  // bodies contiguous, in placement order; every zone's nodes are of its own body
  const auto zb = host(P.mesh.zone_body), nbody = host(P.mesh.node_body), zn = host(P.mesh.zone_nodes);
  for (int z = 0; z < P.mesh.num_zones; ++z) {
    ASSERT_EQ(zb[z], z / zpb);
    for (int k = 0; k < 4; ++k) ASSERT_EQ(nbody[zn[4 * z + k]], zb[z]);
  }
  for (int n = 0; n < P.mesh.num_nodes; ++n) ASSERT_EQ(nbody[n], n / npb);
  // the generator's order inside each copy: consecutive node ids along a row (the SIMD gather's fast path)
  for (int z = 0; z < P.mesh.num_zones; ++z) ASSERT_EQ(zn[4 * z + 1], zn[4 * z] + 1);
  // node sets per copy
  EXPECT_EQ(P.node_sets.at("grain[37].xmin").size(), 4u);
  EXPECT_EQ(P.node_sets.at("grain[37].xmin").front(), 37 * npb);
  // each copy: closed, outward, 12 segments, area 0.01 whatever its angle, centred on its placement
  EXPECT_EQ(surface_defects(P.surface), "");
  const auto b0 = body_surfaces(P);
  for (int i = 0; i < nb; ++i) {
    EXPECT_EQ(b0[i].segments, 12);
    EXPECT_NEAR(b0[i].area, 0.01, 1e-15);
    EXPECT_NEAR(b0[i].enclosed, b0[i].area, 1e-15);
    EXPECT_GT(b0[i].min_outward, 0.0);
    EXPECT_NEAR(b0[i].cx, 0.2 * (i % 10), 1e-15);
    EXPECT_NEAR(b0[i].cy, 0.2 * (i / 10), 1e-15);
  }
  // a few cycles: the pressurised squares expand freely; a turned square must expand exactly like
  // an unturned one (the scheme is invariant under rotation to round-off), stay centred, keep zero
  // momentum, and conserve energy
  const DtVote v0 = zone_init(P.mesh, P.zs, P.hp);
  ASSERT_GT(v0.dt, 0.0);
  const double e0 = total_kinetic_energy(P.mesh) + total_internal_energy(P.zs);
  HydroCycle cycle;
  double dt = 0.1 * v0.dt;
  for (int c = 0; c < 30; ++c) {
    const DtVote v = cycle.step(P.mesh, P.zs, P.hp, dt);
    ASSERT_FALSE(v.failed()) << "cycle " << c;
    dt = std::min(v.dt, 1.2 * dt);
  }
  const auto b1 = body_surfaces(P);
  const auto u = host(P.mesh.node_u), v = host(P.mesh.node_v), m = host(P.mesh.node_mass);
  const double grown = b1[0].area / b0[0].area - 1.0;
  EXPECT_GT(grown, 1e-4);  // it did expand
  for (int i = 0; i < nb; ++i) {
    EXPECT_NEAR(b1[i].area / b0[i].area - 1.0, grown, 1e-10 * grown) << "body " << i;
    EXPECT_NEAR(b1[i].cx, b0[i].cx, 1e-13);
    EXPECT_NEAR(b1[i].cy, b0[i].cy, 1e-13);
    double px = 0, py = 0, ps = 0;
    for (int n = i * npb; n < (i + 1) * npb; ++n) px += m[n] * u[n], py += m[n] * v[n], ps += m[n] * std::hypot(u[n], v[n]);
    EXPECT_LT(std::hypot(px, py), 1e-12 * ps) << "body " << i;
  }
  const double e1 = total_kinetic_energy(P.mesh) + total_internal_energy(P.zs);
  EXPECT_NEAR(e1, e0, 1e-13 * e0);
}

TEST(Assembly, PlacementsFileAndItsErrors) {
  const std::string dir = crush_test::scratch_dir("placements_file");
  {
    std::ofstream f(dir + "/grains.csv");
    f << "x, y, angle\n0.0, 0.0, 0\n0.3, 0.0, 45   # a comment\n\n0.6, 0.1\n";
  }
  const std::string deck = R"(mesh:
  assembly:
    pieces:
      - name: plate
        region: gas
        rectangle: {length: 1.0, height: 0.1, nx: 10, ny: 1}
        placements: [{x: 0.3, y: -0.3}]
      - name: grain
        region: gas
        rectangle: {length: 0.1, height: 0.1, nx: 2, ny: 2}
        placements_file: grains.csv
materials:
  air: {eos: {ideal_gas: {gamma: 1.4}}}
regions:
  gas: {material: air, rho: 1.0, p: 1.0}
boundaries:
  - {nodes: plate.ymin, type: symmetry}
time: {end: 1.0}
)";
  {
    std::ofstream f(dir + "/deck.yaml");
    f << deck;
  }
  const Problem P = build_problem(Deck::load(dir + "/deck.yaml"));
  EXPECT_EQ(P.mesh.num_bodies, 4);
  EXPECT_EQ(P.mesh.num_zones, 10 + 3 * 4);
  EXPECT_TRUE(P.node_sets.count("grain[2].ymax"));
  const auto b = body_surfaces(P);
  EXPECT_NEAR(b[2].cx, 0.3, 1e-15);  // copy 1 of the grain, from the file's third line
  EXPECT_NEAR(b[3].cy, 0.1, 1e-15);
  // a symmetry plane on the placed plate's lower side: its exact normal came through the assembler
  EXPECT_NEAR(P.node_set_normal.at("plate.ymin").second, -1.0, 1e-15);
  {
    std::ofstream f(dir + "/grains.csv");
    f << "0.0, 0.0\n0.3, zero\n";
  }
  try {
    build_problem(Deck::load(dir + "/deck.yaml"));
    ADD_FAILURE() << "a bad placement line was accepted";
  } catch (const DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("grains.csv:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("placements_file"), std::string::npos) << e.what();
  }
}

TEST(NodePhase, SplitAndFusedNodePhasesAreBitIdentical) {
  const std::string deck = R"(mesh:
  blocks:
    height: 1.0
    ny: 20
    stack:
      - {name: gas, region: gas, length: 1.0, nx: 20}
materials:
  gas: {eos: {ideal_gas: {gamma: 1.4}}}
regions:
  gas: {material: gas, rho: 1.0, e: 1.0e-6}
initial:
  energy_deposits: [{x: 0.0, y: 0.0, energy: 0.25}]
boundaries:
  - {nodes: xmin, type: symmetry}
  - {nodes: ymin, type: symmetry}
time: {end: 1.0}
)";
  std::vector<double> x[2];
  for (int split = 0; split < 2; ++split) {
    Problem P = build_problem(Deck::from_string(deck, "sedov_small"));
    HydroCycle cycle;
    cycle.set_always_split(split == 1);
    double dt = 0.1 * zone_init(P.mesh, P.zs, P.hp).dt;
    for (int c = 0; c < 60; ++c) dt = std::min(cycle.step(P.mesh, P.zs, P.hp, dt).dt, 1.2 * dt);
    x[split] = host(P.mesh.node_x);
  }
  for (size_t n = 0; n < x[0].size(); ++n) ASSERT_EQ(x[0][n], x[1][n]) << "node " << n;
}

TEST(NodePhase, ContributorForceAndDtVoteReachTheCycle) {
  // a free body at rest with no pressure: only the contributor's uniform body force acts, so every
  // node accelerates at g exactly (u = g t), and the contributor's dt vote wins when it is lower
  const std::string deck = R"(mesh:
  blocks:
    height: 1.0
    ny: 4
    stack:
      - {name: a, region: solid, length: 2.0, nx: 6}
materials:
  s: {eos: {mie_gruneisen: {rho0: 2.0, c0: 0.3, s: 1.5, gamma0: 1.0}}}
regions:
  solid: {material: s, rho: 2.0, p: 0.0}
time: {end: 1.0}
)";
  Problem P = build_problem(Deck::from_string(deck, "free_body"));
  const double g = -1.0e-3, cap = 1.0e-4;
  HydroCycle cycle;
  cycle.add(crush_test::make_body_force(g, cap));
  ASSERT_TRUE(cycle.contributors()[0]->adds_forces());
  zone_init(P.mesh, P.zs, P.hp);
  const double dt = 2.0e-5;
  DtVote v;
  for (int c = 0; c < 50; ++c) v = cycle.step(P.mesh, P.zs, P.hp, dt);
  const auto u = host(P.mesh.node_u), vv = host(P.mesh.node_v);
  for (size_t n = 0; n < u.size(); ++n) {
    EXPECT_NEAR(u[n], 0.0, 1e-12 * std::fabs(g * 50 * dt));  // round-off: a rigid body does not deform
    EXPECT_NEAR(vv[n], g * 50 * dt, 1e-12 * std::fabs(g * 50 * dt));
  }
  EXPECT_EQ(v.dt, cap);
  EXPECT_STREQ(dt_cause_name(v.cause), "test_body_force");
  EXPECT_EQ(v.id, -1);
}

TEST(DtVote, MinimumBreaksTiesOnGlobalIdThenCause) {
  const int c = register_dt_cause("test_tie");
  EXPECT_EQ(register_dt_cause("test_tie"), c);  // one index per name
  EXPECT_GE(c, static_cast<int>(kNumBuiltinDtLimits));
  EXPECT_STREQ(dt_cause_name(kDtCfl), "cfl");
  EXPECT_STREQ(dt_cause_name(kDtInit), "initial");
  const Gid big = Gid(5) * 1000000000;  // beyond 32 bits
  const DtVote a{1.0, kDtCfl, big + 7}, b{1.0, kDtVolume, big + 3}, d{1.0, c, big + 3}, f{-3.0, 3, 12};
  EXPECT_EQ(dt_vote_min({a, b, d}).id, big + 3);
  EXPECT_EQ(dt_vote_min({a, b, d}).cause, kDtVolume);  // same dt and id: the smaller cause
  EXPECT_EQ(dt_vote_min({d, b, a}).cause, kDtVolume);  // whatever the order of the votes
  EXPECT_TRUE(dt_vote_min({a, f, b}).failed());        // a failure beats every dt
}

TEST(DtVote, ZoneVotesCarryA64BitGlobalId) {
  const std::string deck = R"(mesh:
  blocks:
    height: 1.0
    ny: 2
    stack:
      - {name: a, region: gas, length: 1.0, nx: 3}
      - {name: b, region: gas2, length: 1.0, nx: 3}
materials:
  air: {eos: {ideal_gas: {gamma: 1.4}}}
regions:
  gas: {material: air, rho: 1.0, p: 1.0}
  gas2: {material: air, rho: 1.0, p: 4.0}
time: {end: 1.0}
)";
  Problem P = build_problem(Deck::from_string(deck, "gid"));
  const DtVote local = zone_init(P.mesh, P.zs, P.hp);
  ASSERT_GE(local.id, 3);  // a zone of the hotter block b limits
  P.mesh.zone_gid_offset = Gid(3) * 1000000000;  // as on a rank whose zones start at 3e9
  const DtVote global = zone_init(P.mesh, P.zs, P.hp);
  EXPECT_EQ(global.id, local.id + P.mesh.zone_gid_offset);
  EXPECT_EQ(global.dt, local.dt);
}
