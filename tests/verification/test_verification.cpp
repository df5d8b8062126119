// Verification problems against analytic solutions computed here (not stored numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "verification/exact/lagrange1d.hpp"
#include "verification/exact/riemann.hpp"
#include "verification/exact/sedov.hpp"
#include "helpers.hpp"

using namespace crush_test;

namespace {
// position where a zone field, sampled along increasing x, first falls through `level`
double crossing(const std::vector<double>& x, const std::vector<double>& f, double level) {
  std::vector<size_t> idx(x.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
  for (size_t i = idx.size() - 1; i > 0; --i) {  // from the undisturbed side
    const size_t a = idx[i - 1], b = idx[i];
    if ((f[a] - level) * (f[b] - level) <= 0 && f[a] != f[b])
      return x[a] + (level - f[a]) * (x[b] - x[a]) / (f[b] - f[a]);
  }
  return -1;
}
double mean_where(const std::vector<double>& x, const std::vector<double>& f, double lo, double hi) {
  double s = 0;
  int n = 0;
  for (size_t i = 0; i < x.size(); ++i)
    if (x[i] >= lo && x[i] <= hi) s += f[i], ++n;
  return n ? s / n : NAN;
}
}  // namespace

TEST(Sod, ConvergesAndMatchesExactPlateau) {
  const ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  ASSERT_NEAR(ex.p_star(), 0.30313, 1e-5);  // the solver itself, against the textbook value
  std::vector<double> err;
  for (int n : {100, 200, 400}) {
    const std::string nx = std::to_string(n / 2);
    const RunOut r = run_deck("verification/sod.yaml",
                              {"mesh.blocks.stack.left.nx=" + nx, "mesh.blocks.stack.right.nx=" + nx});
    ASSERT_EQ(r.result.exit_code, 0);
    double e = 0;
    for (size_t z = 0; z < r.zones.rho.size(); ++z)
      e += std::fabs(r.zones.rho[z] - ex.sample((r.zones.cx[z] - 0.5) / 0.2).rho) / n;
    err.push_back(e);
    // plateau pressure between the rarefaction tail (x ~ 0.49) and the shock (x ~ 0.85)
    const double pp = mean_where(r.zones.cx, r.zones.p, 0.55, 0.80);
    EXPECT_NEAR(pp, ex.p_star(), 0.01 * ex.p_star()) << n << " zones";
    EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
  }
  const double o1 = std::log2(err[0] / err[1]), o2 = std::log2(err[1] / err[2]);
  RecordProperty("L1_errors", std::to_string(err[0]) + " " + std::to_string(err[1]) + " " + std::to_string(err[2]));
  EXPECT_GE(o1, 0.8) << "L1 " << err[0] << " " << err[1];
  EXPECT_GE(o2, 0.8) << "L1 " << err[1] << " " << err[2];
  EXPECT_LT(err[2], 0.01);
}

TEST(Noh, PlanarPostShockDensityAndShockPosition) {
  const RunOut r = run_deck("verification/noh_planar.yaml");
  ASSERT_EQ(r.result.exit_code, 0);
  // away from the wall-heating zones next to x = 0 and from the shock front
  EXPECT_NEAR(mean_where(r.zones.cx, r.zones.rho, 0.03, 0.17), 4.0, 0.02 * 4.0);
  for (size_t z = 0; z < r.zones.rho.size(); ++z)
    if (r.zones.cx[z] > 0.03 && r.zones.cx[z] < 0.17) EXPECT_NEAR(r.zones.rho[z], 4.0, 0.05 * 4.0);
  EXPECT_NEAR(crossing(r.zones.cx, r.zones.rho, 2.5), 0.2, 0.01);  // one zone
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(Noh, CylindricalOnPolarMesh) {
  const RunOut r = run_deck("verification/noh_cylindrical.yaml");
  ASSERT_EQ(r.result.exit_code, 0);
  std::vector<double> rad(r.zones.cx.size());
  for (size_t z = 0; z < rad.size(); ++z) rad[z] = std::hypot(r.zones.cx[z], r.zones.cy[z]);
  // post-shock density 16 on 0.05 < r < 0.17: the mean within 3% (edge viscosity with its limiter,
  // the documented choice for convergent problems; the tensor form is 5% short), each zone within 6%
  EXPECT_NEAR(mean_where(rad, r.zones.rho, 0.05, 0.17), 16.0, 0.03 * 16.0);
  for (size_t z = 0; z < rad.size(); ++z)
    if (rad[z] > 0.05 && rad[z] < 0.17) EXPECT_NEAR(r.zones.rho[z], 16.0, 0.06 * 16.0) << "r " << rad[z];
  // pre-shock compression 1 + t/r is exact
  // (the gas now at r came from r + t: look at r in [0.3, 0.32], from inside the mesh)
  EXPECT_NEAR(mean_where(rad, r.zones.rho, 0.30, 0.32), 1.0 + 0.6 / 0.31, 0.01 * 2.94);
  EXPECT_NEAR(crossing(rad, r.zones.rho, 9.0), 0.2, 0.01);
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
  // every zone within 3% (15.52) is out of reach of a shock viscosity on 100 radial zones: an
  // independent 1D cylindrical Lagrangian code with the same q2 1.0, q1 0 (exact/lagrange1d.hpp)
  // leaves 14.2-15.3 between r 0.05 and 0.17 (the smeared shock's first-order deficit in converging
  // flow; 200 zones 15.1-15.6). crush's shells (edge viscosity and limiter) lie at or above it at
  // every radius (measured 15.2-15.7: the limiter keeps the pre-shock flow cold)
  const Lagrange1D d = noh_1d(1, 100, 0.6, 5.0 / 3.0, 0.0, 1.0);
  for (double x : {0.05, 0.07, 0.1, 0.13, 0.15, 0.17}) {
    const double ref = profile_at(d.rc, d.rho, x), got = mean_where(rad, r.zones.rho, x - 0.005, x + 0.005);
    EXPECT_GT(got, ref - 0.05) << x;
    EXPECT_LT(ref, 0.97 * 16.0) << x;  // the premise: on 100 zones the 1D scheme itself is short of 3%
  }
}

TEST(EdgeViscosity, SugarContinuumRunsToTheEndAndMatchesTheTensorForm) {
  // hydro.viscosity: edge stopped this deck with a NaN in the Kel-F at t = 0.35 us (0/0 ahead of
  // the wave); now it runs, with the limiter, and gives the tensor form's wave arrivals
  const RunOut t = run_deck("sugar_continuum.yaml", {"time.end=8", "output.snapshot_times=[]"});
  const RunOut e = run_deck("sugar_continuum.yaml", {"time.end=8", "output.snapshot_times=[]", "hydro.viscosity=edge"});
  ASSERT_EQ(t.result.exit_code, 0);
  ASSERT_EQ(e.result.exit_code, 0) << e.result.message;
  EXPECT_LT(std::fabs(e.result.energy_rel_change), 1e-12);
  for (size_t g = 0; g < t.gauge_names.size(); ++g) {
    auto arrival = [&](const RunOut& r) {
      for (size_t i = 0; i < r.gauges.t.size(); ++i)
        if (r.gauges.u[g][i] > 0.012) return r.gauges.t[i];  // 120 m/s, half the input plateau
      return -1.0;
    };
    EXPECT_NEAR(arrival(e), arrival(t), 0.05) << t.gauge_names[g];
  }
}

TEST(Sedov, CylindricalShockRadius) {
  const double alpha = sedov_alpha(1.4, 2);
  EXPECT_NEAR(alpha, 0.9840, 2e-4);  // the integrator itself, against Kamm & Timmes (2007)
  const RunOut r = run_deck("verification/sedov.yaml");
  ASSERT_EQ(r.result.exit_code, 0);
  const double R = std::pow(1.0 * 1.0 / alpha, 0.25);  // E = 1 (full cylinder), rho = 1, t = 1
  // numerical shock radius: where the density falls through half the peak jump, per ray bin
  std::vector<double> rad(r.zones.cx.size());
  for (size_t z = 0; z < rad.size(); ++z) rad[z] = std::hypot(r.zones.cx[z], r.zones.cy[z]);
  const double peak = *std::max_element(r.zones.rho.begin(), r.zones.rho.end());
  const double rs = crossing(rad, r.zones.rho, 0.5 * (peak + 1.0));
  EXPECT_NEAR(rs, R, 0.02 * R);
  EXPECT_GT(peak, 4.0);  // strong-shock limit is 6; 60 zones smear it
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(Saltzman, SkewedMeshPistonRunsAndMatchesJumps) {
  const RunOut r = run_deck("verification/saltzman.yaml");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  EXPECT_EQ(r.result.status, "completed");
  EXPECT_NEAR(crossing(r.zones.cx, r.zones.rho, 2.5), 0.8, 0.02);
  EXPECT_NEAR(mean_where(r.zones.cx, r.zones.rho, 0.62, 0.75), 4.0, 0.08 * 4.0);
  // the piston's work is all accounted for
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
  // the mesh stays in its rows: the deck's 101 x 11 nodes are numbered row by row (y = j h / ny
  // initially); the walls' rows stay exactly on their walls and no interior node leaves its row's
  // band (a tangled or hourglassing Saltzman mesh is what this problem exists to catch)
  const int ncol = 101, ny = 10;
  const double h = 0.1, dy = h / ny;
  ASSERT_EQ(r.node_y.size(), static_cast<size_t>(ncol * (ny + 1)));
  double worst = 0.0;
  for (size_t n = 0; n < r.node_y.size(); ++n) {
    const int j = static_cast<int>(n) / ncol;
    if (j == 0) EXPECT_EQ(r.node_y[n], 0.0) << "node " << n;
    else if (j == ny) EXPECT_NEAR(r.node_y[n], h, 1e-15) << "node " << n;
    worst = std::max(worst, std::fabs(r.node_y[n] - j * dy) / dy);
  }
  EXPECT_LT(worst, 0.5) << "a node left its row band by " << worst << " row spacings";
}

class MieGruneisenPiston : public ::testing::TestWithParam<std::tuple<std::string, double, double, double>> {};

TEST_P(MieGruneisenPiston, SteadyShockSpeedAndPressure) {
  const auto [deck, rho0, c0, s] = GetParam();
  const double up = 0.01, us = c0 + s * up, ph = rho0 * us * up;
  double xs[2];
  const double ts[2] = {1.0, 2.0};
  for (int i = 0; i < 2; ++i) {
    const RunOut r = run_deck(deck, {"time.end=" + std::to_string(ts[i])});
    ASSERT_EQ(r.result.exit_code, 0);
    xs[i] = crossing(r.zones.cx, r.zones.p, 0.5 * ph);
    if (i == 1) {
      const double pp = mean_where(r.zones.cx, r.zones.p, 0.1, xs[1] - 0.1);
      EXPECT_NEAR(pp, ph, 0.005 * ph);
      EXPECT_NEAR(mean_where(r.zones.cx, r.zones.u, 0.1, xs[1] - 0.1), up, 0.005 * up);
    }
  }
  EXPECT_NEAR((xs[1] - xs[0]) / (ts[1] - ts[0]), us, 0.005 * us);
}

INSTANTIATE_TEST_SUITE_P(
    Solids, MieGruneisenPiston,
    ::testing::Values(std::make_tuple(std::string("verification/mg_piston_pmma.yaml"), 1.182, 0.218, 2.088),
                      std::make_tuple(std::string("verification/mg_piston_kelf.yaml"), 2.02, 0.1772, 1.763)));
