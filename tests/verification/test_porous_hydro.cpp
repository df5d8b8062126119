// Porous models in the hydro: steady compaction waves driven by a piston against an independent
// Rankine-Hugoniot solution of the same EOS (root-finding here, not the kernel's Newton solve),
// and conservation of total energy (compaction potential included) in a closed problem.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "verification/exact/porous_hugoniot.hpp"
#include "verification/exact/roots.hpp"
#include "helpers.hpp"
#include "sugar_constants.hpp"
#include "materials/material.hpp"

using namespace crush;
using namespace crush_test;

namespace {
// classical P-alpha: P_s(alpha_c(P1) / V1, e1) / alpha_c(P1) = P1, one equation in Us.
Jump palpha_hugoniot(double up) {
  const EosParams s = sugar_solid();
  const double a0 = 1 / 0.65, pe = 1e-6, psat = 3e-3;
  auto crush = [&](double p) { return p <= pe ? a0 : (p >= psat ? 1.0 : a0 - (a0 - 1) * (p - pe) / (psat - pe)); };
  const double rho0 = 0.65 * 1.5805, V0 = 1 / rho0;
  auto resid = [&](double us) {
    const double V1 = V0 * (1 - up / us), P1 = rho0 * us * up, e1 = 0.5 * P1 * (V0 - V1);
    const double a = crush(P1);
    return eos_eval(s, a / V1, e1).p / a - P1;
  };
  const double us = bisect(resid, 1.05 * up, 0.29);
  const double V1 = V0 * (1 - up / us), P1 = rho0 * us * up;
  return {us, P1, 1 / V1, 1 / crush(P1)};
}

void check_wave(const std::string& deck, double up, const Jump& J) {
  const double t2 = 0.6 / J.us, t1 = 0.5 * t2;
  double xf[2];
  for (int i = 0; i < 2; ++i) {
    const RunOut r = run_deck(deck, {"boundaries.0.u=" + std::to_string(up), "time.end=" + std::to_string(i ? t2 : t1)});
    ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
    xf[i] = falling_crossing(r.zones.cx, r.zones.p, 0.5 * J.p);  // the front
    if (i == 1) {  // the plateau between the piston and the front
      const double x0 = up * t2 + 0.1 * (xf[1] - up * t2), x1 = xf[1] - 0.15 * (xf[1] - up * t2);
      double p = 0, rho = 0, chi = 0;
      int n = 0;
      for (size_t z = 0; z < r.zones.p.size(); ++z)
        if (r.zones.cx[z] > x0 && r.zones.cx[z] < x1) p += r.zones.p[z], rho += r.zones.rho[z], chi += r.zones.chi[z], ++n;
      ASSERT_GT(n, 50);
      EXPECT_NEAR(p / n, J.p, 0.01 * J.p) << "up " << up;
      EXPECT_NEAR(rho / n, J.rho, 0.01 * J.rho) << "up " << up;
      EXPECT_NEAR(chi / n, J.chi, 0.01 * J.chi) << "up " << up;
    }
  }
  EXPECT_NEAR((xf[1] - xf[0]) / (t2 - t1), J.us, 0.01 * J.us) << "up " << up;
}
}  // namespace

TEST(MenikoffKober, HugoniotMatchesPhysicsNotes) {
  // ../shared/docs/physics.md, checked there with an independent script (0.10/0.20/0.30 km/s)
  const Jump a = mk_hugoniot(0.01), b = mk_hugoniot(0.02), c = mk_hugoniot(0.03);
  EXPECT_NEAR(a.p, 0.054e-2, 0.03 * 0.054e-2);
  EXPECT_NEAR(b.p, 0.142e-2, 0.03 * 0.142e-2);
  EXPECT_NEAR(c.p, 0.273e-2, 0.03 * 0.273e-2);
  EXPECT_NEAR(a.us, 0.052, 0.002);
  EXPECT_NEAR(b.us, 0.069, 0.002);
  EXPECT_NEAR(c.us, 0.089, 0.002);
  EXPECT_NEAR(a.chi, 0.80, 0.01);
  EXPECT_NEAR(c.chi, 0.97, 0.01);
}

class PorousPiston : public ::testing::TestWithParam<double> {};

TEST_P(PorousPiston, MenikoffKoberSteadyWave) { check_wave("verification/mk_piston.yaml", GetParam(), mk_hugoniot(GetParam())); }
TEST_P(PorousPiston, ClassicalPAlphaSteadyWave) {
  check_wave("verification/palpha_piston.yaml", GetParam(), palpha_hugoniot(GetParam()));
}
INSTANTIATE_TEST_SUITE_P(PistonSpeeds, PorousPiston, ::testing::Values(0.01, 0.02, 0.04));

TEST(MenikoffKober, ClosedProblemConservesTotalEnergy) {
  // a porous slab thrown at a wall inside a closed box: compaction, release, tension
  const RunOut r = run_deck("verification/mk_piston.yaml",
                            {"boundaries.0.type=symmetry", "regions.sugar.velocity=[-0.03, 0.0]", "time.end=6.0"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  double chimax = 0;
  for (double c : r.zones.chi) chimax = std::max(chimax, c);
  EXPECT_GT(chimax, 0.9);  // it did compact
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(MenikoffKober, InitialStateIsAtRestAndStaysThere) {
  // p = 0 at rho = chi_ref rho0: the solid sits at zero pressure (not at -66 bar, as taking the
  // paper's v_ref = 0.633 as the solid's volume would give), on the frozen branch
  const RunOut r = run_deck("verification/mk_piston.yaml", {"boundaries.0.type=symmetry", "time.end=2.0"});
  ASSERT_EQ(r.result.exit_code, 0);
  for (size_t z = 0; z < r.zones.p.size(); ++z) {
    EXPECT_NEAR(r.zones.p[z], 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(r.zones.chi[z], 0.65);
    EXPECT_LT(r.zones.cs_eq[z], 0.5 * r.zones.cs[z]);  // equilibrium slower than frozen (0.037 vs 0.304)
  }
  for (double u : r.node_u) EXPECT_NEAR(u, 0.0, 1e-15);
  // the paper's v_ref, given explicitly, changes only the compaction law, not the initial state
  const RunOut r2 = run_deck("verification/mk_piston.yaml",
                             {"boundaries.0.type=symmetry", "time.end=2.0", "materials.sugar.porous.menikoff_kober.v_ref=0.633"});
  for (double p : r2.zones.p) EXPECT_NEAR(p, 0.0, 1e-15);
}

TEST(MenikoffKober, NonConvergedSolveStopsTheRun) {
  const RunOut r = run_deck("verification/mk_piston.yaml", {"materials.sugar.porous.menikoff_kober.max_iterations=1",
                                                            "materials.sugar.porous.menikoff_kober.tolerance=1e-15"});
  EXPECT_EQ(r.result.exit_code, 3);
  EXPECT_EQ(r.result.status, "failed");
  EXPECT_NE(r.result.message.find("porous solve did not converge"), std::string::npos) << r.result.message;
  EXPECT_NE(r.result.message.find("zone "), std::string::npos);
  EXPECT_NE(r.result.message.find("material 'sugar'"), std::string::npos);
  EXPECT_NE(r.result.message.find("chi "), std::string::npos);
}
