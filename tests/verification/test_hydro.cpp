// Hydro kernels at launch level: mesh representation (many bodies, CSR), boundary conditions,
// conservation of mass, momentum and total energy, and hourglass control.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "deck/deck.hpp"
#include "hydro/integrator.hpp"
#include "setup/problem.hpp"

using namespace crush;

namespace {
std::string box_deck(const std::string& extra_bounds, int nx = 8, int ny = 4, const std::string& stack = "") {
  std::string s = R"(mesh:
  blocks:
    height: 1.0
    ny: )" + std::to_string(ny) + R"(
    stack:
)" + (stack.empty() ? "      - {name: a, region: gas, length: 2.0, nx: " + std::to_string(nx) + "}\n" : stack) +
                  R"(materials:
  air: {eos: {ideal_gas: {gamma: 1.4}}}
regions:
  gas: {material: air, rho: 1.0, p: 1.0}
time: {end: 1.0}
)";
  return s + extra_bounds;
}
const char* kWalls = R"(boundaries:
  - {nodes: xmin, type: symmetry}
  - {nodes: xmax, type: symmetry}
  - {nodes: ymin, type: symmetry}
  - {nodes: ymax, type: symmetry}
)";

template <class V>
std::vector<typename V::non_const_value_type> host(const V& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  return std::vector<typename V::non_const_value_type>(h.data(), h.data() + h.size());
}
void set_host(const View1<double>& v, const std::vector<double>& h) {
  auto m = Kokkos::create_mirror_view(v);
  for (size_t i = 0; i < h.size(); ++i) m(i) = h[i];
  Kokkos::deep_copy(v, m);
}
double run_cycles(Problem& P, int n, double dt) {
  for (int i = 0; i < n; ++i) {
    const DtVote c = hydro_cycle(P.mesh, P.zs, P.hp, dt);
    if (c.dt < 0) return -1;
  }
  return 0;
}
double momentum_x(const Problem& P) {
  const auto u = host(P.mesh.node_u), m = host(P.mesh.node_mass);
  double s = 0;
  for (size_t i = 0; i < u.size(); ++i) s += m[i] * u[i];
  return s;
}
}  // namespace

TEST(Mesh, SeparateBodiesShareNoNodes) {
  const std::string stack =
      "      - {name: a, region: gas, length: 1.0, nx: 4, body: 0}\n"
      "      - {name: b, region: gas, length: 1.0, nx: 4, body: 1}\n"
      "      - {name: c, region: gas, length: 1.0, nx: 4, body: 1}\n";
  Problem P = build_problem(Deck::from_string(box_deck("", 0, 3, stack), "two_bodies"));
  EXPECT_EQ(P.mesh.num_bodies, 2);
  EXPECT_EQ(P.mesh.num_nodes, (5 + 9) * 4);  // body 1's blocks share their interface column
  const auto zn = host(P.mesh.zone_nodes);
  const auto zb = host(P.mesh.zone_body), nb = host(P.mesh.node_body);
  for (int z = 0; z < P.mesh.num_zones; ++z)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(nb[zn[4 * z + k]], zb[z]);
  // the two bodies' interface node sets are distinct nodes at the same place
  const auto& a = P.node_sets.at("a.xmax");
  const auto& b = P.node_sets.at("b.xmin");
  ASSERT_EQ(a.size(), b.size());
  const auto x = host(P.mesh.node_x);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NE(a[i], b[i]);
    EXPECT_DOUBLE_EQ(x[a[i]], x[b[i]]);
  }
  // node masses add up to each body's mass
  const auto nm = host(P.mesh.node_mass);
  double m0 = 0, m1 = 0;
  for (int n = 0; n < P.mesh.num_nodes; ++n) (nb[n] == 0 ? m0 : m1) += nm[n];
  EXPECT_NEAR(m0, 1.0, 1e-14);
  EXPECT_NEAR(m1, 2.0, 1e-14);
}

TEST(Mesh, NodeCornerCsrCoversEveryCornerOnce) {
  Problem P = build_problem(Deck::from_string(box_deck(kWalls), "box"));
  const auto off = host(P.mesh.node_corner_offset), list = host(P.mesh.node_corner_list);
  const auto zn = host(P.mesh.zone_nodes);
  std::vector<int> seen(4 * P.mesh.num_zones, 0);
  for (int n = 0; n < P.mesh.num_nodes; ++n)
    for (int j = off[n]; j < off[n + 1]; ++j) {
      EXPECT_EQ(zn[list[j]], n);  // corner c = 4 z + k sits at node zone_nodes(z, k)
      if (j > off[n]) EXPECT_LT(list[j - 1], list[j]);
      ++seen[list[j]];
    }
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(Hydro, UniformStateAtRestStaysAtRest) {
  Problem P = build_problem(Deck::from_string(box_deck(kWalls), "box"));
  zone_init(P.mesh, P.zs, P.hp);
  ASSERT_EQ(run_cycles(P, 20, 1e-3), 0);
  for (double u : host(P.mesh.node_u)) EXPECT_NEAR(u, 0.0, 1e-15);
  for (double p : host(P.zs.zone_p)) EXPECT_NEAR(p, 1.0, 1e-14);
}

TEST(Hydro, ClosedBoxConservesEnergyToRoundOff) {
  Problem P = build_problem(Deck::from_string(box_deck(kWalls, 16, 8), "box"));
  std::mt19937 g(7);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  auto u = host(P.mesh.node_u), v = host(P.mesh.node_v);
  const auto bc = host(P.mesh.node_bc);
  for (size_t n = 0; n < u.size(); ++n)
    if (bc[n] == kBcFree) u[n] = d(g), v[n] = d(g);
  set_host(P.mesh.node_u, u);
  set_host(P.mesh.node_v, v);
  zone_init(P.mesh, P.zs, P.hp);
  const double e0 = total_kinetic_energy(P.mesh) + total_internal_energy(P.zs);
  ASSERT_EQ(run_cycles(P, 200, 2e-3), 0);
  const double e1 = total_kinetic_energy(P.mesh) + total_internal_energy(P.zs);
  EXPECT_NEAR((e1 - e0) / e0, 0.0, 1e-13);
  EXPECT_GT(total_kinetic_energy(P.mesh), 0.0);
}

TEST(Hydro, FreeBodyConservesMomentum) {
  Problem P = build_problem(Deck::from_string(box_deck("", 10, 5), "free"));
  std::mt19937 g(8);
  std::uniform_real_distribution<double> d(-0.2, 0.2);
  auto u = host(P.mesh.node_u);
  for (auto& x : u) x = 0.1 + d(g);
  set_host(P.mesh.node_u, u);
  zone_init(P.mesh, P.zs, P.hp);
  const double p0 = momentum_x(P);
  ASSERT_EQ(run_cycles(P, 100, 1e-3), 0);
  EXPECT_NEAR(momentum_x(P), p0, 1e-14 * std::fabs(p0) + 1e-15);
}

TEST(Hydro, BoundaryConditionsHold) {
  Problem P = build_problem(Deck::from_string(
      box_deck("boundaries:\n  - {nodes: xmin, type: velocity, u: 0.05}\n  - {nodes: ymin, type: symmetry}\n"),
      "bc"));
  zone_init(P.mesh, P.zs, P.hp);
  ASSERT_EQ(run_cycles(P, 50, 1e-3), 0);
  const auto u = host(P.mesh.node_u), v = host(P.mesh.node_v), y = host(P.mesh.node_y);
  for (int n : P.node_sets.at("xmin")) EXPECT_DOUBLE_EQ(u[n], 0.05);
  for (int n : P.node_sets.at("ymin")) {
    EXPECT_DOUBLE_EQ(v[n], 0.0);
    EXPECT_DOUBLE_EQ(y[n], 0.0);
  }
  // the free top surface expands upward
  const auto bc = host(P.mesh.node_bc);
  for (int n : P.node_sets.at("ymax"))
    if (bc[n] == kBcFree) EXPECT_GT(v[n], 0.0);
}

TEST(Hydro, SubzonalPressuresStopHourglassGrowth) {
  // an hourglass velocity pattern on one zone with the others pinned: with sub-zonal pressures
  // the mode is resisted (its energy moves into internal energy and back); without them it is not
  auto hourglass_ke = [](double alpha) {
    std::string deck = box_deck("hydro: {hourglass: " + std::to_string(alpha) + ", hourglass_cs_min: 1.0, q1: 0, q2: 0}\n", 1, 1);
    deck.replace(deck.find("p: 1.0"), 6, "p: 1.0e-9");
    Problem P = build_problem(Deck::from_string(deck, "hg"));
    // nodes (0,0) (2,0) (0,1) (2,1); counter-clockwise the pattern is +, -, +, -: the x hourglass
    std::vector<double> u = {0.05, -0.05, -0.05, 0.05};
    std::vector<double> v(4, 0.0);
    set_host(P.mesh.node_u, u);
    set_host(P.mesh.node_v, v);
    zone_init(P.mesh, P.zs, P.hp);
    const double ke0 = total_kinetic_energy(P.mesh);
    double kemin = ke0;
    for (int i = 0; i < 3000; ++i) {
      hydro_cycle(P.mesh, P.zs, P.hp, 2e-3);
      kemin = std::min(kemin, total_kinetic_energy(P.mesh));
    }
    return kemin / ke0;
  };
  EXPECT_LT(hourglass_ke(0.5), 0.5);    // resisted: the mode is turned around
  EXPECT_GT(hourglass_ke(0.0), 0.95);   // unresisted: it keeps its kinetic energy
}
