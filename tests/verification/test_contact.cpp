// Frictionless node-to-segment contact (kernels/contact/contact.hpp): the projection kernel, a symmetric
// impact against its exact answer, a flyer plate against the impedance match of the two Hugoniots,
// a corner-first drop, and a compaction of 10 x 10 grains between plates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "contact/contact.hpp"
#include "deck/deck.hpp"
#include "helpers.hpp"
#include "hydro/hydro.hpp"
#include "setup/overlap.hpp"
#include "setup/problem.hpp"

using namespace crush;
using crush_test::run_deck;
using crush_test::RunOut;

namespace {
double median_between(const std::vector<double>& t, const std::vector<double>& u, double t0, double t1) {
  std::vector<double> v;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1) v.push_back(u[i]);
  std::sort(v.begin(), v.end());
  return v.empty() ? std::nan("") : v[v.size() / 2];
}
double contact_number(const std::string& dir, const std::string& key) {  // summary.json's contact.<key>
  std::ifstream in(dir + "/summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const auto c = s.find("\"contact\"");
  const auto k = s.find("\"" + key + "\"", c);
  return std::stod(s.substr(s.find(':', k) + 1));
}
// A Kel-F flyer at 295 m/s onto PMMA at rest: the interface velocity and pressure where the two
// Hugoniots cross, rho_k (c_k + s_k (V - u)) (V - u) = rho_p (c_p + s_p u) u (bisection)
void kelf_on_pmma(double& u_m, double& p_m) {
  const double V = 0.0295, rk = 2.02, ck = 0.1772, sk = 1.763, rp = 1.182, cp = 0.218, sp = 2.088;
  auto f = [&](double u) { return rk * (ck + sk * (V - u)) * (V - u) - rp * (cp + sp * u) * u; };
  double lo = 0.0, hi = V;
  for (int i = 0; i < 200; ++i) (f(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  u_m = 0.5 * (lo + hi), p_m = rp * (cp + sp * u_m) * u_m;
}
std::string run_dir(const std::string& deck_rel) {  // where run_deck wrote (helpers.cpp's naming)
  std::string tag = deck_rel;
  for (auto& c : tag)
    if (c == '/' || c == '.') c = '_';
  return std::string(CRUSH_TEST_SCRATCH) + "/" + tag;
}
// where run_deck wrote a run with overrides (helpers.cpp tags the folder with each override's hash)
std::string run_dir(const std::string& deck_rel, const std::vector<std::string>& sets) {
  std::string dir = run_dir(deck_rel);
  for (const auto& o : sets) dir += "_" + std::to_string(std::hash<std::string>{}(o) % 100000);
  return dir;
}
}  // namespace

TEST(ContactProjection, SpanVertexAndSide) {
  // segment (0,0) -> (1,0): its body on the left (y > 0), outward normal -y
  SegmentProjection p = project_on_segment(0.3, -0.2, 0.0, 0.0, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(p.xi, 0.3);
  EXPECT_DOUBLE_EQ(p.ny, -1.0);
  EXPECT_DOUBLE_EQ(p.gap, 0.2);  // outside, 0.2 away
  p = project_on_segment(0.3, 0.1, 0.0, 0.0, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(p.gap, -0.1);  // inside: negative
  p = project_on_segment(1.0, 0.05, 0.0, 0.0, 1.0, 0.0);  // level with the end vertex, inside: still the span
  EXPECT_DOUBLE_EQ(p.gap, -0.05);
  p = project_on_segment(1.3, -0.4, 0.0, 0.0, 1.0, 0.0);  // beyond the end: the vertex, normal from it
  EXPECT_DOUBLE_EQ(p.xi, 1.0);
  EXPECT_NEAR(p.gap, 0.5, 1e-15);
  EXPECT_NEAR(p.nx, 0.6, 1e-15);
  EXPECT_NEAR(p.ny, -0.8, 1e-15);
  p = project_on_segment(1.2, 0.1, 0.0, 0.0, 1.0, 0.0);  // past the end and behind the line: outside a convex corner
  EXPECT_GT(p.gap, 0.0);
  EXPECT_TRUE(std::isfinite(p.nx) && std::isfinite(p.ny));
  p = project_on_segment(1.0, 0.0, 0.0, 0.0, 1.0, 0.0);  // on the vertex: no NaN normal
  EXPECT_TRUE(std::isfinite(p.nx) && std::isfinite(p.ny));
  EXPECT_DOUBLE_EQ(p.gap, 0.0);
}

TEST(ContactProjection, ReflexVertexInsideConvexVertexOutside) {
  // the segment (0,0) -> (1,0), body on the left (y > 0). At its end b = (1,0) the boundary goes on
  // to c. A right turn (c = (1,-1)): a reflex vertex, the body fills three quadrants around b
  const double px = 1.05, py = -0.1;  // past the end, in front of the segment's line, behind b -> c's
  SegmentProjection r = project_on_segment(px, py, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, -1.0);
  EXPECT_DOUBLE_EQ(r.xi, 1.0);
  EXPECT_NEAR(r.gap, -std::hypot(0.05, 0.1), 1e-15);  // inside, by its distance to the vertex
  EXPECT_NEAR(r.nx, -0.05 / std::hypot(0.05, 0.1), 1e-15);  // the way out: towards the vertex
  EXPECT_NEAR(r.ny, 0.1 / std::hypot(0.05, 0.1), 1e-15);
  // the wedge where neither segment's span reaches (the case a node slid into unpushed)
  r = project_on_segment(1.05, 0.05, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, -1.0);
  EXPECT_NEAR(r.gap, -std::hypot(0.05, 0.05), 1e-15);
  // the same point seen from b -> c (vertex at its start): the same answer
  r = project_on_segment(1.05, 0.05, 0.0, 0.0, 1.0, 0.0, 1.0, -1.0, 0.0, -1.0);
  EXPECT_DOUBLE_EQ(r.xi, 0.0);
  EXPECT_NEAR(r.gap, -std::hypot(0.05, 0.05), 1e-15);
  // the body's outside at a reflex vertex: in front of both lines
  r = project_on_segment(1.05, -0.1, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0);  // convex: c = (1, 1)
  EXPECT_NEAR(r.gap, std::hypot(0.05, 0.1), 1e-15);
  r = project_on_segment(1.05, 0.05, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0);  // convex, behind one line only
  EXPECT_GT(r.gap, 0.0);
  r = project_on_segment(1.2, -0.3, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 2.0, -0.5);  // reflex, in front of both
  EXPECT_NEAR(r.gap, std::hypot(0.2, 0.3), 1e-15);
  EXPECT_NEAR(r.nx, 0.2 / std::hypot(0.2, 0.3), 1e-15);
}

TEST(OverlapCheck, DepthIsTheDistanceToTheOtherBodysSurfaceNotToItsZone) {
  // body 0: 3 x 3 unit zones on [0,3]^2; body 1: one small zone whose corner node sits at
  // (1.5, 1.5), the middle of body 0: 0.5 from its zone's edges, 1.5 from body 0's surface
  std::vector<double> x, y;
  std::vector<int> zn, zb, nb;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) x.push_back(i), y.push_back(j), nb.push_back(0);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const int a = j * 4 + i;
      zn.insert(zn.end(), {a, a + 1, a + 5, a + 4});
      zb.push_back(0);
    }
  const int b0 = static_cast<int>(x.size());
  const double cx[4] = {1.4, 1.5, 1.5, 1.4}, cy[4] = {1.3, 1.3, 1.5, 1.5};
  for (int k = 0; k < 4; ++k) x.push_back(cx[k]), y.push_back(cy[k]), nb.push_back(1);
  zn.insert(zn.end(), {b0, b0 + 1, b0 + 2, b0 + 3});
  zb.push_back(1);
  const OverlapReport r = measure_overlap(x, y, zn, zb, nb, 1e-12);
  EXPECT_EQ(r.nodes_inside, 4);  // every node of the small body is inside body 0
  EXPECT_NEAR(r.max_depth, 1.5, 1e-12);  // the node at (1.5, 1.5) (the zone test alone said 0.5)
  EXPECT_EQ(r.worst_node, b0 + 2);
  // a node inside the body near its surface: its depth is the distance to that surface
  x[b0 + 3] = 2.9, y[b0 + 3] = 2.8, x[b0 + 2] = 2.95, y[b0 + 2] = 2.75;
  x[b0] = 3.5, y[b0] = 2.7, x[b0 + 1] = 3.6, y[b0 + 1] = 2.7;
  const OverlapReport s = measure_overlap(x, y, zn, zb, nb, 1e-12);
  EXPECT_EQ(s.nodes_inside, 2);
  EXPECT_NEAR(s.max_depth, 0.1, 1e-12);
}

TEST(OverlapCheck, WorkIsLinearWhateverTheZoneSizes) {
  // one coarse zone (100 x 100) beside a fine body of 60 x 60 zones of 0.01: with one bucket grid
  // sized by the largest zone, every fine zone shared a bucket and each node tested all of them
  // (~1.3e7 tests); binned by size class each point tests a few zones of each class
  std::vector<double> x, y;
  std::vector<int> zn, zb, nb;
  const double cx[4] = {0, 100, 100, 0}, cy[4] = {0, 0, 100, 100};
  for (int k = 0; k < 4; ++k) x.push_back(cx[k]), y.push_back(cy[k]), nb.push_back(0);
  zn.insert(zn.end(), {0, 1, 2, 3});
  zb.push_back(0);
  const int m = 60, f0 = static_cast<int>(x.size());
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) x.push_back(100.5 + 0.01 * i), y.push_back(50.0 + 0.01 * j), nb.push_back(1);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const int a = f0 + j * (m + 1) + i;
      zn.insert(zn.end(), {a, a + 1, a + m + 2, a + m + 1});
      zb.push_back(1);
    }
  const double items = static_cast<double>(x.size() + zb.size());
  OverlapReport r = measure_overlap(x, y, zn, zb, nb, 1e-12);
  EXPECT_EQ(r.nodes_inside, 0);
  EXPECT_EQ(r.centres_inside, 0);
  EXPECT_LT(static_cast<double>(r.zone_tests), 40.0 * items) << r.zone_tests << " tests for " << items << " nodes and zones";
  // and it still finds the fine body pushed 0.2 into the coarse one
  for (int k = f0; k < static_cast<int>(x.size()); ++k) x[k] -= 0.7;
  r = measure_overlap(x, y, zn, zb, nb, 1e-12);
  EXPECT_EQ(r.nodes_inside, 20 * (m + 1));  // the 20 columns at 99.8 <= x < 100
  EXPECT_NEAR(r.max_depth, 0.2, 1e-9);
  EXPECT_GT(r.centres_inside, 0);
}

// the kernel tests' bodies: one solid, every body in contact with every other, one step's deck
const std::string kOneSolidInContact = R"(materials:
  m: {eos: {mie_gruneisen: {rho0: 2.0, c0: 0.2, s: 1.5, gamma0: 1.0}}}
regions:
  r: {material: m, rho: 2.0, p: 0.0}
contact: {}
time: {end: 1.0}
)";

TEST(ContactKernel, RecoverySpeedTakesAnOverlapOutAtThatSpeedNeverBeyondTouching) {
  // Two blocks at rest, the second's face moved into the first by d0, one step with no force but the
  // contact's: the pair's target is min(g0 + recovery_speed dt, 0), so the overlap left after the
  // step is d0 - recovery_speed dt (0: kept as it was, never grown), and never a gap (a node is not
  // pushed apart from what it overlapped). Seen from both bodies (the symmetric two-pass, relaxation
  // 0.5), the Jacobi sweeps meet the target exactly; momentum stays zero.
  const std::string deck = std::string(R"(title: recovery
mesh:
  blocks:
    height: 0.01
    ny: 4
    stack:
      - {name: a, region: r, length: 0.01, nx: 2, body: 0}
      - {name: b, region: r, length: 0.01, nx: 2, body: 1}
)") + kOneSolidInContact;
  const double d0 = 1.0e-4, dt = 1.0e-3;
  for (const double ratio : {0.0, 0.25, 0.5, 2.0}) {  // recovery_speed dt / d0
    Problem P = build_problem(Deck::from_string(deck, "recovery"));
    ContactParams cp = P.contact;
    cp.recovery_speed = ratio * d0 / dt;
    auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_x);
    const std::vector<int> fa = P.node_sets.at("a.xmax"), fb = P.node_sets.at("b.xmin");
    ASSERT_EQ(fa.size(), 5u);
    ASSERT_EQ(fb.size(), 5u);
    for (int n : fb) hx(n) -= d0;
    Kokkos::deep_copy(P.mesh.node_x, hx);
    Contact c(P.mesh, P.surface, cp);
    Kokkos::deep_copy(P.mesh.node_fx, 0.0);
    Kokkos::deep_copy(P.mesh.node_fy, 0.0);
    c.apply(P.mesh, P.zs, dt);
    advance_nodes(P.mesh, dt);
    c.after_advance(P.mesh, dt);
    Kokkos::deep_copy(hx, P.mesh.node_x);
    auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_u);
    auto hm = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_mass);
    const double want = -d0 * (1.0 - std::min(ratio, 1.0));
    // the face's inner nodes (a corner node of b lies on the line of a's bottom or top face, where
    // its nearest segment is that face at gap 0: a corner level with a face is ambiguous)
    for (size_t j = 1; j + 1 < fa.size(); ++j)
      EXPECT_NEAR(hx(fb[j]) - hx(fa[j]), want, 1e-9 * d0) << "recovery dt / d0 = " << ratio << ", row " << j;
    double mom = 0.0, scale = 0.0;
    for (size_t n = 0; n < hu.extent(0); ++n) mom += hm(n) * hu(n), scale += hm(n) * std::fabs(hu(n));
    EXPECT_LE(std::fabs(mom), 1e-14 * scale + 1e-300) << ratio;
    if (ratio > 0.0) EXPECT_GT(scale, 0.0);
  }
}

// Two blocks whose faces do not match (3 zones against 11 along the interface), the second closing
// on the first at a speed that grows along the face, with no force but the contact's, one step: each
// slave node pushes on a segment whose nodes other pairs push too, so the pairs form a chain along
// the face (information crosses one pair a Jacobi sweep). Returns the deepest overlap the sweeps
// leave (the contact's own measure, on the predicted positions), as a fraction of the approach.
double face_chain_overlap_left(int solver, int iterations) {
  const std::string deck = std::string(R"(title: face chain
mesh:
  assembly:
    pieces:
      - {name: a, region: r, rectangle: {length: 0.002, height: 0.02, nx: 1, ny: 3}, placements: [{x: 0.001, y: 0.01}]}
      - {name: b, region: r, rectangle: {length: 0.002, height: 0.015, nx: 1, ny: 11}, placements: [{x: 0.003, y: 0.01}]}
)") + kOneSolidInContact;
  const double v = 1.0e-3, dt = 1.0e-3;
  Problem P = build_problem(Deck::from_string(deck, "face chain"));
  ContactParams cp = P.contact;
  cp.solver = solver, cp.iterations = iterations;
  auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_u);
  auto hy = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_y);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_body);
  for (size_t n = 0; n < hu.extent(0); ++n) hu(n) = hb(n) == 1 ? -v * (1.0 + 4.0 * hy(n) / 0.02) : 0.0;
  Kokkos::deep_copy(P.mesh.node_u, hu);
  Contact c(P.mesh, P.surface, cp);
  Kokkos::deep_copy(P.mesh.node_fx, 0.0);
  Kokkos::deep_copy(P.mesh.node_fy, 0.0);
  c.apply(P.mesh, P.zs, dt);
  EXPECT_GT(c.stats().active, 10) << "the face's pairs should push";
  return c.stats().max_penetration / (dt * v);
}

TEST(ContactKernel, AcceleratedSweepsCloseAChainOfContactsInFewerSweepsThanJacobi) {
  // measured (2026-12-24), overlap left / approach, Jacobi vs accelerated: 2 sweeps 0.62 / 0.21,
  // 4 sweeps 0.11 / 0.011, 12 sweeps 0.0081 / 0.0079, 100 sweeps 0.0081 / 0.00051, 1000 sweeps
  // 5e-4 / 0 (a slow mode both share up to ~50 sweeps, which the momentum then takes out)
  const double jac4 = face_chain_overlap_left(kSweepJacobi, 4), acc4 = face_chain_overlap_left(kSweepAccelerated, 4);
  EXPECT_GT(jac4, 0.05) << "4 Jacobi sweeps should not close the face: the test would not tell";
  EXPECT_LT(acc4, 0.25 * jac4) << "accelerated " << acc4 << " vs Jacobi " << jac4;
  EXPECT_LT(face_chain_overlap_left(kSweepAccelerated, 12), 0.02);
  // the same constraint: given enough sweeps each closes every pair (the accelerated to round-off)
  const double jac1000 = face_chain_overlap_left(kSweepJacobi, 1000);
  const double acc1000 = face_chain_overlap_left(kSweepAccelerated, 1000);
  EXPECT_LT(jac1000, 1e-3);
  EXPECT_LT(acc1000, 1e-9);
  EXPECT_LT(acc1000, 0.01 * jac1000);
}

// Two Kel-F blocks at +-0.005 cm/us, with the contact keys `sets`: while in contact the interface
// is at rest at rho0 Us up; then they separate with reversed velocities. Returns the run directory.
std::string symmetric_impact(const std::vector<std::string>& sets) {
  const double rho0 = 2.02, c0 = 0.1772, s = 0.0, up = 0.005, us = c0 + s * up, ph = rho0 * us * up;
  std::vector<std::string> mid_sets = sets;
  mid_sets.push_back("time.end=1.0");
  const RunOut mid = run_deck("verification/contact_symmetric.yaml", mid_sets);
  EXPECT_EQ(mid.result.exit_code, 0) << mid.result.message;
  int n = 0;
  double pm = 0, um = 0;
  for (size_t z = 0; z < mid.zones.cx.size(); ++z) {
    const double x = mid.zones.cx[z];
    if (std::fabs(x) > 0.005 && std::fabs(x) < 0.1) {  // the shocked zones, bar the two at the interface
      EXPECT_NEAR(mid.zones.p[z], ph, 0.06 * ph) << "zone at x = " << x;  // ringing: no linear Q here
      pm += mid.zones.p[z], um += mid.zones.u[z], ++n;
    }
  }
  EXPECT_GT(n, 30);
  if (n == 0) return "";
  EXPECT_NEAR(pm / n, ph, 0.005 * ph);
  EXPECT_NEAR(um / n, 0.0, 0.002 * up);
  const RunOut end = run_deck("verification/contact_symmetric.yaml", sets);
  EXPECT_EQ(end.result.exit_code, 0) << end.result.message;
  // separated: the left block's right face (node column 40) behind the right block's left face (41)
  const int ncol = 82;
  for (int j = 0; j < 2; ++j) EXPECT_GT(end.node_x[j * ncol + 41] - end.node_x[j * ncol + 40], 1e-4);
  // velocities reversed (the back faces, after the release has crossed), momentum zero throughout
  EXPECT_NEAR(median_between(end.gauges.t, end.gauges.u[0], 1.5, 2.8), -up, 0.005 * up);
  EXPECT_NEAR(median_between(end.gauges.t, end.gauges.u[1], 1.5, 2.8), up, 0.005 * up);
  double pl = 0, pr = 0, ps = 0;  // every zone has the same mass: momentum is the sum of zone velocities
  for (size_t z = 0; z < end.zones.cx.size(); ++z) {
    (end.zones.cx[z] < 0 ? pl : pr) += end.zones.u[z];
    ps += std::fabs(end.zones.u[z]);
  }
  // each block moves back at its impact speed, less what the quadratic viscosity and the impact's
  // node-level (inelastic) collision dissipated: 2.6% (with the linear viscosity of the sugar decks,
  // q1 = 0.3, it would be 7%)
  EXPECT_NEAR(pl / 40.0, -up, 0.03 * up);
  EXPECT_NEAR(pr / 40.0, up, 0.03 * up);
  EXPECT_LT(std::fabs(pl + pr), 1e-12 * ps);  // symmetric: no net momentum
  // the energy budget closes with the contact's work, which only dissipates
  EXPECT_LT(std::fabs(end.result.energy_rel_change), 1e-12);
  const std::string dir = run_dir("verification/contact_symmetric.yaml", sets);
  EXPECT_LE(contact_number(dir, "work"), 0.0);
  return dir;
}

TEST(ContactProblems, SymmetricImpactStressThenSeparationWithReversedVelocities) {
  const std::string dir = symmetric_impact({});
  EXPECT_LT(contact_number(dir, "max_penetration_cm"), 1e-9);  // a constraint: no overlap
}

TEST(ContactProblems, PenaltySymmetricImpactKeepsTheStressTheReboundAndDissipates) {
  // the penalty: the same bounds (its springs ring no more than the constraint's node-level
  // collision; the contact work is a loss), and an overlap below a fifth of the 50 um zone
  const std::string dir = symmetric_impact({"contact.method=penalty"});
  EXPECT_GT(contact_number(dir, "max_penetration_cm"), 0.0);  // a spring, not a constraint
  EXPECT_LT(contact_number(dir, "max_penetration_cm"), 0.2 * 0.005);
}

TEST(ContactProblems, FlyerPlateGivesTheImpedanceMatchThenSeparates) {
  double u_m, p_m;
  kelf_on_pmma(u_m, p_m);
  const RunOut mid = run_deck("verification/contact_impact.yaml", {"time.end=0.6"});
  ASSERT_EQ(mid.result.exit_code, 0) << mid.result.message;
  int n = 0;
  for (size_t z = 0; z < mid.zones.cx.size(); ++z) {
    const double x = mid.zones.cx[z];
    if (x > 0.02 && x < 0.08) {  // shocked PMMA, away from the interface zones
      EXPECT_NEAR(mid.zones.p[z], p_m, 0.01 * p_m) << "x " << x;
      ++n;
    }
  }
  EXPECT_GT(n, 20);
  const RunOut r = run_deck("verification/contact_impact.yaml");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  EXPECT_NEAR(median_between(r.gauges.t, r.gauges.u[0], 0.2, 1.5), u_m, 0.005 * u_m);  // the PMMA face
  // the flyer's back-face release returns at ~2 us: the interface goes into tension and the flyer
  // separates; at the end its front face (column 100) trails the plate's face (column 101)
  const int ncol = 302;
  for (int j = 0; j < 3; ++j) EXPECT_GT(r.node_x[j * ncol + 101] - r.node_x[j * ncol + 100], 1e-4) << "row " << j;
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
  const std::string dir = run_dir("verification/contact_impact.yaml");
  EXPECT_LE(contact_number(dir, "work"), 0.0);
  EXPECT_LT(contact_number(dir, "max_penetration_cm"), 1e-9);
}

TEST(ContactProblems, PenaltyGivesTheSameImpedanceMatchInOnePass) {
  // contact.method: penalty (one pass, a damped spring no stiffer than the master zone): the same
  // Kel-F/PMMA impedance match as the kinematic method, to the same tolerances; a spring overlaps
  // (by about (v / c) of a zone at the impact), but stays below the deck's overlap tolerance;
  // energy closes with the springs' work; momentum to round-off
  double u_m, p_m;
  kelf_on_pmma(u_m, p_m);
  const RunOut mid = run_deck("verification/contact_impact.yaml", {"time.end=0.6", "contact.method=penalty"});
  ASSERT_EQ(mid.result.exit_code, 0) << mid.result.message;
  int n = 0;
  for (size_t z = 0; z < mid.zones.cx.size(); ++z) {
    const double x = mid.zones.cx[z];
    if (x > 0.02 && x < 0.08) {
      EXPECT_NEAR(mid.zones.p[z], p_m, 0.01 * p_m) << "x " << x;
      ++n;
    }
  }
  EXPECT_GT(n, 20);
  const RunOut r = run_deck("verification/contact_impact.yaml", {"contact.method=penalty"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  EXPECT_NEAR(median_between(r.gauges.t, r.gauges.u[0], 0.2, 1.5), u_m, 0.005 * u_m);
  const int ncol = 302;
  for (int j = 0; j < 3; ++j) EXPECT_GT(r.node_x[j * ncol + 101] - r.node_x[j * ncol + 100], 1e-4) << "row " << j;
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
  const std::string dir = run_dir("verification/contact_impact.yaml", {"contact.method=penalty"});
  // the half-step spring with its implicit damping only dissipates (measured -0.13% of the flyer's
  // kinetic energy here; the spring on the start gap gave back +3.3%: docs/contact.md)
  const double ke0 = 0.5 * 2.02 * 0.2 * 0.004 * 0.0295 * 0.0295;  // the flyer's, per cm of depth
  EXPECT_LE(contact_number(dir, "work"), 0.0);
  EXPECT_GT(contact_number(dir, "work"), -0.01 * ke0);
  EXPECT_GT(contact_number(dir, "max_penetration_cm"), 0.0);  // a spring, not a constraint
  EXPECT_LT(contact_number(dir, "max_penetration_cm"), 0.25 * 0.002);  // a quarter of the 20 um zone
}

// The Kel-F/PMMA impact to 1.5 us with one contact key set: the impedance match, no overlap and an
// exact energy balance, as every setting must keep; the run directory for its contact numbers.
std::string impact_with(const std::vector<std::string>& keys) {
  double u_m, p_m;
  kelf_on_pmma(u_m, p_m);
  std::vector<std::string> sets = {"time.end=1.5"};
  sets.insert(sets.end(), keys.begin(), keys.end());
  const RunOut r = run_deck("verification/contact_impact.yaml", sets);
  EXPECT_EQ(r.result.exit_code, 0) << r.result.message;
  EXPECT_NEAR(median_between(r.gauges.t, r.gauges.u[0], 0.2, 1.5), u_m, 0.005 * u_m);
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
  const std::string dir = run_dir("verification/contact_impact.yaml", sets);
  EXPECT_LT(contact_number(dir, "max_penetration_cm"), 1e-9);
  return dir;
}

TEST(ContactProblems, SweepToleranceStopsEarlyWithTheSameImpedanceMatch) {
  // contact.sweep_tolerance > 0: the Jacobi sweeps stop once every pair is at its target; a planar
  // impact seen from both sides converges in one or two sweeps, not the 12 of iterations
  const std::string dir = impact_with({"contact.sweep_tolerance=1e-3"});
  EXPECT_LT(contact_number(dir, "sweeps_mean"), 4.0);
  EXPECT_GE(contact_number(dir, "sweeps_mean"), 1.0);
}

TEST(ContactProblems, ReboundToleranceStopsOnlyTheReboundEarlyWithTheSameImpedanceMatch) {
  // contact.rebound_tolerance > 0: the rebound's sweeps stop once no bouncing pair's residual
  // normal velocity would move its gap by more than that in a step; the impulse sweeps keep theirs
  const std::string dir = impact_with({"contact.rebound_tolerance=1e-3"});
  EXPECT_LT(contact_number(dir, "rebound_sweeps_mean"), 6.0);
  EXPECT_GE(contact_number(dir, "rebound_sweeps_mean"), 1.0);
  EXPECT_EQ(contact_number(dir, "sweeps_mean"), static_cast<double>(ContactParams{}.iterations));
  EXPECT_LE(contact_number(dir, "work"), 0.0);  // the rebound only dissipates
}

TEST(ContactProblems, JacobiSweepsGiveTheSameImpedanceMatch) {
  // the other solver (the default before the accelerated one), at its 12 sweeps
  const std::string dir = impact_with({"contact.solver=jacobi", "contact.iterations=12", "contact.rebound_tolerance=0"});
  EXPECT_LE(contact_number(dir, "work"), 0.0);
}

TEST(ContactProblems, AcceleratedSweepsCompactTheGrainsWithTwoThirdsOfTheSweeps) {
  // 8 + 8 accelerated sweeps (the default) against 12 + 12 Jacobi (the default before): the same energy budget, a
  // dissipating contact, and an overlap no deeper (measured 2026-12-24: 0.76 um against 0.84 um)
  const std::vector<std::string> sets = {"contact.solver=accelerated", "contact.iterations=8"};
  const RunOut r = run_deck("verification/contact_grains.yaml", sets);
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
  const std::string dir = run_dir("verification/contact_grains.yaml", sets);
  EXPECT_LE(contact_number(dir, "work"), 0.0);
  EXPECT_EQ(contact_number(dir, "sweeps_mean"), 8.0);
  // (its own folder: the default run's belongs to the test above, which may run beside this one)
  const std::vector<std::string> jsets = {"contact.solver=jacobi", "contact.iterations=12", "contact.rebound_tolerance=0"};
  const RunOut rj = run_deck("verification/contact_grains.yaml", jsets);
  const std::string jac = run_dir("verification/contact_grains.yaml", jsets);
  ASSERT_EQ(rj.result.exit_code, 0);
  EXPECT_LE(contact_number(dir, "max_penetration_cm"), contact_number(jac, "max_penetration_cm"));
}

TEST(ContactProblems, GrainsCompactedBetweenPlatesFasterThanTheSnowplowBound) {
  const RunOut r = run_deck("verification/contact_grains.yaml");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);  // piston work + contact work close the budget
  const std::string dir = run_dir("verification/contact_grains.yaml");
  EXPECT_LE(contact_number(dir, "work"), 0.0);
  // the deepest overlap left anywhere, over the run, against the 25 um zones
  EXPECT_LT(contact_number(dir, "max_penetration_cm"), 0.05 * 0.0025);
  // compaction front: the grains that move at more than half the piston speed, at t = 3 us, reach
  // beyond the snowplow distance u_p t / n (n = 1 - 100 * 0.01^2 / 0.125^2 = 0.36)
  const double up = 0.01, t = 3.0, n = 1.0 - 100 * 1e-4 / (0.125 * 0.125);
  double front = 0.0;
  for (int g = 0; g < 100; ++g) {
    double u = 0, x0 = 0.00625 + 0.0125 * (g % 10);  // the grain's initial column (placements file)
    for (int z = 16 * g; z < 16 * g + 16; ++z) u += r.zones.u[z] / 16.0;
    if (u > 0.5 * up) front = std::max(front, x0);
  }
  EXPECT_GT(front, up * t / n) << "front at " << front << " cm";
}

namespace {
const char* kKelfPmma = R"(materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
  pmma:
    eos: {mie_gruneisen: {rho0: 1.182, c0: 0.218, s: 2.088, gamma0: 0.85}}
)";
// total momentum and angular momentum (about the origin) of the nodes
void momenta(const RunOut& r, const std::vector<double>& m, double& px, double& py, double& lz) {
  px = py = lz = 0.0;
  for (size_t n = 0; n < m.size(); ++n) {
    px += m[n] * r.node_u[n], py += m[n] * r.node_v[n];
    lz += m[n] * (r.node_x[n] * r.node_v[n] - r.node_y[n] * r.node_u[n]);
  }
}
std::vector<double> node_masses(const std::string& deck_text) {
  const Problem P = build_problem(Deck::from_string(deck_text, "masses"));
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.mesh.node_mass);
  return std::vector<double>(h.data(), h.data() + h.extent(0));
}
}  // namespace

TEST(ContactProblems, NonMatchingMeshesTransmitAUniformStress) {
  // the flyer plate again, but the flyer has 2 zones across the strip and the plate 3: no node of
  // one side faces a node of the other (a patch test: a one-pass scheme leaves it non-uniform)
  const std::string deck = std::string(R"(title: nonmatching
mesh:
  assembly:
    pieces:
      - name: flyer
        region: flyer
        rectangle: {length: 0.2, height: 0.004, nx: 100, ny: 2}
        placements: [{x: -0.1, y: 0.002}]
      - name: plate
        region: plate
        rectangle: {length: 0.4, height: 0.004, nx: 200, ny: 3}
        placements: [{x: 0.2, y: 0.002}]
)") + kKelfPmma + R"(regions:
  flyer: {material: kelf, rho: 2.02, p: 0.0, velocity: [0.0295, 0.0]}
  plate: {material: pmma, rho: 1.182, p: 0.0}
boundaries:
  - {nodes: flyer.ymin, type: symmetry}
  - {nodes: flyer.ymax, type: symmetry}
  - {nodes: plate.ymin, type: symmetry}
  - {nodes: plate.ymax, type: symmetry}
contact: {}
hydro: {q1: 0.3, q2: 1.0}
time: {end: 0.6}
)";
  double u_m, p_m;
  kelf_on_pmma(u_m, p_m);
  const RunOut r = crush_test::run_deck_text(deck, "contact_nonmatching");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  // plate zones: after the flyer's 200, row-major 3 rows of 200; columns 10..40 are shocked
  const int z0 = 200;
  double worst = 0.0;
  for (int c = 10; c < 40; ++c) {
    double mean = 0.0;
    for (int j = 0; j < 3; ++j) mean += r.zones.p[z0 + j * 200 + c] / 3.0;
    EXPECT_NEAR(mean, p_m, 0.01 * p_m) << "column " << c;
    for (int j = 0; j < 3; ++j) worst = std::max(worst, std::fabs(r.zones.p[z0 + j * 200 + c] - mean) / p_m);
  }
  EXPECT_LT(worst, 0.002) << "stress across the strip not uniform";
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(ContactProblems, CornerFirstDropAndCornerToCornerKeepMomentumAndNoOverlap) {
  // a square turned 45 degrees falls corner first onto a free plate; two turned squares meet corner
  // to corner. Free bodies only: momentum is conserved exactly, angular momentum to the scheme's
  // accuracy; no NaN normal, no overlap left
  const std::string head = R"(title: corners
mesh:
  assembly:
    pieces:
)";
  const std::string tail = std::string(kKelfPmma) + R"(regions:
  a: {material: kelf, rho: 2.02, p: 0.0, velocity: [0.0, -0.01]}
  b: {material: pmma, rho: 1.182, p: 0.0}
  c: {material: kelf, rho: 2.02, p: 0.0, velocity: [0.01, 0.002]}
  d: {material: kelf, rho: 2.02, p: 0.0, velocity: [-0.01, 0.0]}
contact: {}
hydro: {q1: 0.0, q2: 0.0}
time: {end: 1.0}
)";
  const std::string drop = head + R"(      - {name: square, region: a, rectangle: {length: 0.01, height: 0.01, nx: 4, ny: 4}, placements: [{x: 0.001, y: 0.0076, angle: 45}]}
      - {name: plate, region: b, rectangle: {length: 0.06, height: 0.01, nx: 12, ny: 2}, placements: [{x: 0.0, y: -0.005}]}
      - {name: spare, region: c, rectangle: {length: 0.002, height: 0.002, nx: 1, ny: 1}, placements: [{x: 0.5, y: 0.5}]}
      - {name: spare2, region: d, rectangle: {length: 0.002, height: 0.002, nx: 1, ny: 1}, placements: [{x: -0.5, y: 0.5}]}
)" + tail;
  const std::string corners = head + R"(      - {name: left, region: c, rectangle: {length: 0.01, height: 0.01, nx: 4, ny: 4}, placements: [{x: -0.0075, y: 0.0, angle: 45}]}
      - {name: right, region: d, rectangle: {length: 0.01, height: 0.01, nx: 4, ny: 4}, placements: [{x: 0.0075, y: 0.0002, angle: 45}]}
      - {name: spare, region: a, rectangle: {length: 0.002, height: 0.002, nx: 1, ny: 1}, placements: [{x: 0.5, y: 0.5}]}
      - {name: spare2, region: b, rectangle: {length: 0.002, height: 0.002, nx: 1, ny: 1}, placements: [{x: -0.5, y: 0.5}]}
)" + tail;
  int k = 0;
  for (const std::string& d : {drop, corners}) {
    const std::vector<double> m = node_masses(d);
    double px0, py0, lz0;
    const RunOut r0 = crush_test::run_deck_text(d, "contact_corners" + std::to_string(k), {"time.end=1e-9"});
    momenta(r0, m, px0, py0, lz0);
    const RunOut r = crush_test::run_deck_text(d, "contact_corners" + std::to_string(k));
    ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
    for (double x : r.node_x) ASSERT_TRUE(std::isfinite(x));
    double px, py, lz, ps = 0;
    momenta(r, m, px, py, lz);
    for (size_t n = 0; n < m.size(); ++n) ps += m[n] * std::hypot(r.node_u[n], r.node_v[n]);
    EXPECT_NEAR(px, px0, 1e-12 * ps) << "case " << k;
    EXPECT_NEAR(py, py0, 1e-12 * ps) << "case " << k;
    // angular momentum: the pair forces' lever arms are exact at the predicted end positions, the
    // scheme charges torques at the half step: a first-order error, here within 0.5% of m v L (no
    // artificial viscosity in these decks: the tensor Q itself is not torque-free at an impact,
    // and with it the same runs drift by 10-20% of the squares' angular momentum)
    EXPECT_NEAR(lz, lz0, 5e-3 * ps * 0.01) << "case " << k;
    EXPECT_LT(contact_number(std::string(CRUSH_TEST_SCRATCH) + "/contact_corners" + std::to_string(k), "max_penetration_cm"),
              0.01 * 0.0025)
        << "case " << k;
    EXPECT_GT(contact_number(std::string(CRUSH_TEST_SCRATCH) + "/contact_corners" + std::to_string(k), "max_active_pairs"), 0)
        << "case " << k << ": the bodies never touched";
    EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
    ++k;
  }
}

TEST(ContactProblems, FrictionlessSlidingKeepsTangentialVelocityAndEnergyOver1e4Steps) {
  // a block pressed between a wall and a plate (its density 1% above rho0: a contact pressure of
  // ~6 bar) slides 3.4 mm along the plate, over 34 of its nodes, in 10^4 steps
  const std::string deck = R"(title: sliding
mesh:
  assembly:
    pieces:
      - name: plate
        region: plate
        rectangle: {length: 0.6, height: 0.02, nx: 60, ny: 2}
        placements: [{x: 0.0, y: -0.01}]
      - name: block
        region: block
        rectangle: {length: 0.1, height: 0.02, nx: 7, ny: 2}
        placements: [{x: -0.2, y: 0.0100}]
materials:
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
regions:
  plate: {material: kelf, rho: 2.02, p: 0.0}
  block: {material: kelf, rho: 2.0202, p: 0.0, velocity: [0.001, 0.0]}
boundaries:
  - {nodes: plate.ymin, type: symmetry}
  - {nodes: block.ymax, type: symmetry}
contact: {}
hydro: {q1: 0.3, q2: 1.0}
time: {end: 1.0e9, max_cycles: 10000}
)";
  const RunOut r = crush_test::run_deck_text(deck, "contact_sliding");
  ASSERT_EQ(r.result.status, "max_cycles") << r.result.message;
  EXPECT_EQ(r.result.cycles, 10000);
  double ub = 0, xb = 0;
  int nb = 0;
  for (size_t z = 0; z < r.zones.u.size(); ++z)
    if (z >= 120) ub += r.zones.u[z], xb += r.zones.cx[z], ++nb;  // the block's 14 zones (after the plate's)
  EXPECT_EQ(nb, 14);
  EXPECT_NEAR(ub / nb, 0.001, 1e-12);  // frictionless: nothing acts along the interface
  EXPECT_GT(xb / nb, -0.2 + 0.3);       // and it did slide
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
  const std::string dir = std::string(CRUSH_TEST_SCRATCH) + "/contact_sliding";
  EXPECT_GT(contact_number(dir, "max_active_pairs"), 0);
  EXPECT_LE(contact_number(dir, "work"), 1e-30);
  EXPECT_LT(contact_number(dir, "max_penetration_cm"), 1e-6);
}
