// Rate-dependent compaction (kernels/materials/relaxation.hpp): the kernel's exact exponential update, and
// the steady compaction wave of the hydro against the structure the test integrates itself along
// the Rayleigh line (../shared/docs/physics.md section 8), the end state against the
// rate-independent Hugoniot, the tau -> 0 limit bit for bit, and energy closure.
#include <gtest/gtest.h>

#include <cmath>

#include "verification/exact/porous_hugoniot.hpp"
#include "verification/exact/roots.hpp"
#include "helpers.hpp"
#include "materials/material.hpp"
#include "sugar_constants.hpp"

using namespace crush;
using namespace crush_test;

namespace {

Material mk_material(double tau) {
  Material mat;
  mat.eos = sugar_solid();
  mat.porous = mk_piston_params();
  mat.porous.tau = tau;
  return mat;
}
Material palpha_material(double tau) {
  Material mat;
  mat.eos = sugar_solid();
  mat.porous.type = kPorousPAlpha;
  mat.porous.alpha0 = 1 / 0.65, mat.porous.p_e = 1e-6, mat.porous.p_sat = 3e-3;
  mat.porous.tau = tau;
  return mat;
}
// a compressed state: the porous sugar at 1.25 its initial density with a little heat
const double kRho = 1.25 * 0.65 * 1.5805, kE = 2.0e-4;

}  // namespace

TEST(Relaxation, KernelIsTheExactExponentialOfTheRateLaw) {
  for (const Material& base : {mk_material(0.0), palpha_material(0.0)}) {
    const MaterialResult eq = material_update(base, kRho, kE, 0.65, 1.0);
    ASSERT_GT(eq.chi, 0.7);  // it compacts at equilibrium
    const double tau = 0.01;
    Material m = base;
    m.porous.tau = tau;
    // dt = 0: nothing moves (zone_init), and the state is the frozen one at chi_old
    const MaterialResult r0 = material_update(m, kRho, kE, 0.65, 0.0);
    EXPECT_EQ(r0.chi, 0.65);
    EXPECT_NEAR(r0.chi_lag, 0.65 - eq.chi, 1e-15);
    EXPECT_GT(r0.p, eq.p);  // the lagging (frozen) state is stiffer
    // one step: chi_old + (1 - e^(-dt/tau)) (chi_eq - chi_old)
    for (double dt : {1e-5, 1e-3, 0.01, 0.05}) {
      const MaterialResult r = material_update(m, kRho, kE, 0.65, dt);
      const double expect = 0.65 + (1 - std::exp(-dt / tau)) * (eq.chi - 0.65);
      EXPECT_NEAR(r.chi, expect, 1e-14) << "dt " << dt;
      EXPECT_NEAR(r.chi_lag, r.chi - eq.chi, 1e-14);
      EXPECT_GE(r.p, eq.p * (1 - 1e-12));
      // the pressure is the porous EOS at the relaxed chi (MK: P = chi P_s(chi V, e - B(chi)))
      const double es = m.porous.type == kPorousMK ? kE - mk_B(m.porous, r.chi) : kE;
      EXPECT_NEAR(r.p, r.chi * eos_eval(m.eos, kRho / r.chi, es).p, 1e-12 * r.p);
      // frozen sound speed (dt, viscosity) is the solid's at this state; equilibrium is slower
      // (P-alpha: equal above P_sat, where the crush curve is flat)
      EXPECT_NEAR(r.cs2, eos_eval(m.eos, kRho / r.chi, es).cs2, 1e-9 * r.cs2);
      if (m.porous.type == kPorousMK) EXPECT_LT(r.cs2_eq, 0.5 * r.cs2); else EXPECT_LE(r.cs2_eq, r.cs2);
    }
    // dt >> tau: the equilibrium model bit for bit
    const MaterialResult rinf = material_update(m, kRho, kE, 0.65, 1e3 * tau);
    EXPECT_EQ(rinf.p, eq.p);
    EXPECT_EQ(rinf.chi, eq.chi);
    EXPECT_EQ(rinf.cs2, eq.cs2);
    EXPECT_EQ(rinf.cs2_path, eq.cs2_path);
    EXPECT_EQ(rinf.cs2_eq, eq.cs2_eq);
    EXPECT_EQ(rinf.chi_lag, 0.0);
    EXPECT_EQ(rinf.iters, eq.iters);
  }
}

TEST(Relaxation, MkRelaxationDissipatesAndBoundsTheLag) {
  // the driving force F = P_s V_s - g(chi) stays >= 0 along the relaxation (chi never overshoots
  // the root) and the entropy production F dchi / chi >= 0; chi never decreases (irreversible)
  const Material m = mk_material(0.01);
  const MaterialResult eq = material_update(mk_material(0.0), kRho, kE, 0.65, 1.0);
  double chi = 0.65;
  for (int k = 0; k < 40; ++k) {
    const MaterialResult r = material_update(m, kRho, kE, chi, 0.002);
    EXPECT_GE(r.chi, chi);
    EXPECT_LE(r.chi, eq.chi + 1e-15);
    const double vs = r.chi / kRho, ps = r.p / r.chi;
    EXPECT_GE(ps * vs - mk_g(m.porous, r.chi), -1e-12 * mk_g(m.porous, r.chi));
    chi = r.chi;
  }
  EXPECT_NEAR(chi, eq.chi, 1e-3 * (eq.chi - 0.65));  // 8 tau: e^-8 of the gap left
}

namespace {

// The steady structure (physics.md section 8). Ahead: V0, the elastic precursor's P0 = chi_ref
// P_ref, e0 = 0; mass flux m = rho0 Us. At solid fraction chi the state lies on the Rayleigh line
// P - P0 = m^2 (V0 - V) and the energy integral e = (P + P0)(V0 - V)/2, with P the MK frozen
// pressure at chi; behind the front (s = distance behind a reference point),
//   dchi/ds = (chi_eq(V, e) - chi) / (tau (Us - u)),  Us - u = Us V / V0.
struct Profile {
  double us, tau, V0, P0;
  EosParams s = sugar_solid();
  PorousParams m = mk_piston_params();
  // V on the Rayleigh line at chi
  double volume(double chi, double& e) const {
    const double mm = (us / V0) * (us / V0);
    auto R = [&](double V) {
      const double P = P0 + mm * (V0 - V), ee = 0.5 * (P + P0) * (V0 - V);
      return chi * eos_eval(s, 1 / (chi * V), ee - mk_B(m, chi)).p - P;
    };
    const double V = bisect(R, 0.9 / (s.rho0 * chi), V0);
    e = 0.5 * (2 * P0 + mm * (V0 - V)) * (V0 - V);
    return V;
  }
  double chi_eq(double chi, double V, double e) const {  // root of F on [chi, 1)
    auto F = [&](double c) { return eos_eval(s, 1 / (c * V), e - mk_B(m, c)).p * c * V - mk_g(m, c); };
    if (F(chi) <= 0) return chi;
    return bisect(F, chi, 1 - 1e-12);
  }
  double dsdchi(double chi) const {
    double e;
    const double V = volume(chi, e);
    return tau * us * (V / V0) / (chi_eq(chi, V, e) - chi);
  }
  double u(double chi) const {
    double e;
    return us * (1 - volume(chi, e) / V0);
  }
  // distance from the point at solid fraction a to the one at b (Simpson)
  double distance(double a, double b, int n = 400) const {
    const double h = (b - a) / n;
    double sum = dsdchi(a) + dsdchi(b);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * dsdchi(a + i * h);
    return sum * h / 3;
  }
};

double interp(const std::vector<double>& x, const std::vector<double>& f, double at) {
  for (size_t z = 1; z < x.size(); ++z)
    if (x[z] >= at) return f[z - 1] + (at - x[z - 1]) * (f[z] - f[z - 1]) / (x[z] - x[z - 1]);
  return f.back();
}

}  // namespace

class RelaxedPiston : public ::testing::TestWithParam<double> {};

TEST_P(RelaxedPiston, SteadyWaveMatchesTheRayleighLineStructure) {
  const double tau = GetParam(), up = 0.02, dx = 1.0e-3;  // mk_piston.yaml: 1000 zones on 1 cm
  const Jump J = mk_hugoniot(up);
  Profile pr{J.us, tau, 1 / (0.65 * 1.5805), 0.65 * 1e-6};
  const double c0 = 0.65, c1 = J.chi, dc = c1 - c0;
  const double levels[] = {0.1, 0.25, 0.5, 0.75, 0.9};
  double s_ode[5];
  for (int i = 0; i < 5; ++i) s_ode[i] = pr.distance(c0 + 0.5 * dc, c0 + levels[i] * dc);
  const double width = s_ode[4] - s_ode[0];
  ASSERT_GE(width / dx, 10.0) << "the wave must be resolved by >= 10 zones";
  // long enough for the profile to become steady (many widths behind the start)
  const double t_end = 0.55 / J.us;
  const RunOut r = run_deck("verification/mk_piston.yaml",
                            {"materials.sugar.porous.menikoff_kober.relaxation_time=" + std::to_string(tau),
                             "time.end=" + std::to_string(t_end)});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const auto& x = r.zones.cx;
  const double x50 = falling_crossing(x, r.zones.chi, c0 + 0.5 * dc);
  double s_run[5];
  for (int i = 0; i < 5; ++i) s_run[i] = x50 - falling_crossing(x, r.zones.chi, c0 + levels[i] * dc);
  const double width_run = s_run[4] - s_run[0];
  std::printf("tau %g: width 10-90%% ODE %.5f cm (%.0f zones), crush %.5f cm\n", tau, width, width / dx, width_run);
  EXPECT_NEAR(width_run, width, 0.05 * width);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(s_run[i], s_ode[i], 0.05 * width) << "level " << levels[i];
    // particle velocity at the same solid fraction
    const double u_run = interp(x, r.zones.u, x50 - s_run[i]);
    EXPECT_NEAR(u_run, pr.u(c0 + levels[i] * dc), 0.02 * up) << "level " << levels[i];
  }
  // the front runs at the rate-independent Hugoniot's speed, and the end state is its state
  const double x0 = up * t_end + 0.1 * (x50 - up * t_end), x1 = x50 - 3 * width;
  ASSERT_GT(x1 - x0, 0.05);
  double p = 0, rho = 0, chi = 0, u = 0;
  int n = 0;
  for (size_t z = 0; z < x.size(); ++z)
    if (x[z] > x0 && x[z] < x1) p += r.zones.p[z], rho += r.zones.rho[z], chi += r.zones.chi[z], u += r.zones.u[z], ++n;
  std::printf("  end state: p %.6e (Hugoniot %.6e), rho %.6f (%.6f), chi %.6f (%.6f), u %.6f (%.6f)\n", p / n, J.p,
              rho / n, J.rho, chi / n, J.chi, u / n, up);
  EXPECT_NEAR(p / n, J.p, 0.005 * J.p);
  EXPECT_NEAR(rho / n, J.rho, 0.005 * J.rho);
  EXPECT_NEAR(chi / n, J.chi, 0.005 * J.chi);
  EXPECT_NEAR(u / n, up, 0.005 * up);
}
INSTANTIATE_TEST_SUITE_P(Tau, RelaxedPiston, ::testing::Values(0.002, 0.01));

TEST(Relaxation, ClosedProblemConservesTotalEnergy) {
  // a relaxing porous slab thrown at a wall in a closed box: compaction, release, tension. The
  // relaxation moves chi at fixed e, so the compatible hydro's energy balance closes as without it.
  for (const std::string key : {"menikoff_kober", "p_alpha"}) {
    const std::string deck = key == "p_alpha" ? "verification/palpha_piston.yaml" : "verification/mk_piston.yaml";
    const RunOut r = run_deck(deck, {"boundaries.0.type=symmetry", "regions.sugar.velocity=[-0.03, 0.0]", "time.end=6.0",
                                     "materials.sugar.porous." + key + ".relaxation_time=0.01"});
    ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
    double chimax = 0, lagmin = 0;
    for (double c : r.zones.chi) chimax = std::max(chimax, c);
    for (double l : r.zones.chi_lag) lagmin = std::min(lagmin, l);
    EXPECT_GT(chimax, 0.85) << key;  // it did compact
    EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12) << key;
  }
}

TEST(Relaxation, TauFarBelowDtIsStableAndTendsToEquilibrium) {
  // dt ~ 1.4e-3 us here. tau = 1e-7 us: w = 1 exactly, the equilibrium run bit for bit; tau = dt/5:
  // stable (no dt vote needed) and within 1% of the equilibrium wave; tau = 20 dt is resolved.
  const std::string key = "materials.sugar.porous.menikoff_kober.relaxation_time=";
  const RunOut r0 = run_deck("verification/mk_piston.yaml", {"time.end=4.0"});
  const RunOut r1 = run_deck("verification/mk_piston.yaml", {"time.end=4.0", key + "1e-7"});
  const RunOut r2 = run_deck("verification/mk_piston.yaml", {"time.end=4.0", key + "2.5e-4"});
  ASSERT_EQ(r0.result.exit_code, 0);
  ASSERT_EQ(r1.result.exit_code, 0);
  ASSERT_EQ(r2.result.exit_code, 0) << r2.result.message;
  EXPECT_EQ(r1.zones.p, r0.zones.p);
  EXPECT_EQ(r1.zones.chi, r0.zones.chi);
  EXPECT_EQ(r1.node_u, r0.node_u);
  const Jump J = mk_hugoniot(0.02);
  const double level = 0.65 + 0.5 * (J.chi - 0.65);
  const double x0 = falling_crossing(r0.zones.cx, r0.zones.chi, level), x2 = falling_crossing(r2.zones.cx, r2.zones.chi, level);
  EXPECT_NEAR(x2, x0, 0.01 * x0);
  double lag = 0;
  for (double l : r2.zones.chi_lag) lag = std::min(lag, l);
  EXPECT_LT(lag, 0.0);           // it does relax (w < 1) ...
  EXPECT_GT(lag, -0.05 * (J.chi - 0.65));  // ... and stays close to equilibrium
}
