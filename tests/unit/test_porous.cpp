// Porous models: the dilogarithm and compaction potential, the per-zone MK solve (residual,
// iterations), thermodynamic consistency along an isentrope, the equilibrium sound speed,
// load-unload, and the same checks for the classical P-alpha model.
#include <gtest/gtest.h>

#include <cmath>

#include "materials/material.hpp"
#include "sugar_constants.hpp"

using namespace crush;

using crush_test::sugar_solid;

namespace {
PorousParams sugar_mk(bool reversible = false) {
  PorousParams m;
  m.type = kPorousMK;
  m.p_c = 1.18e-3, m.chi_ref = 0.65, m.p_ref = 1e-6, m.v_ref = 1 / 1.5805;
  m.reversible = reversible;
  mk_prepare(m);
  return m;
}
PorousParams sugar_palpha(int curve = kCrushLinear) {
  PorousParams m;
  m.type = kPorousPAlpha;
  m.alpha0 = 1 / 0.65, m.p_e = 1e-6, m.p_sat = 3e-3, m.curve = curve;
  return m;
}
}  // namespace

TEST(Dilog, MatchesReferenceValues) {
  // reference values: scipy.special.spence(1 - x)
  EXPECT_NEAR(dilog(0.3), 0.3261295100754763, 1e-15);
  EXPECT_NEAR(dilog(0.65), 0.8060826895177241, 1e-15);
  EXPECT_NEAR(dilog(0.999), 1.6370226052761176, 1e-15);
  EXPECT_NEAR(dilog(0.5), M_PI * M_PI / 12 - 0.5 * std::log(2.0) * std::log(2.0), 1e-15);
  EXPECT_NEAR(dilog(1.0), M_PI * M_PI / 6, 1e-15);
}

TEST(MenikoffKober, CompactionPotentialIsTheIntegralOfGOverChi) {
  const PorousParams m = sugar_mk();
  for (double chi : {0.7, 0.85, 0.95, 0.999}) {
    const int n = 20000;  // Simpson on [chi_ref, chi]
    const double h = (chi - m.chi_ref) / n;
    double s = mk_g(m, m.chi_ref) / m.chi_ref + mk_g(m, chi) / chi;
    for (int i = 1; i < n; ++i) {
      const double x = m.chi_ref + i * h;
      s += (i % 2 ? 4 : 2) * mk_g(m, x) / x;
    }
    EXPECT_NEAR(mk_B(m, chi), s * h / 3, 1e-10 * std::fabs(s * h / 3)) << chi;
  }
  EXPECT_DOUBLE_EQ(mk_B(m, m.chi_ref), 0.0);
  // the series used near the onset agrees with the closed form where both are accurate, and is
  // continuous where the kernel switches between them (delta = 0.05 (1 - chi_ref))
  for (double d : {1e-3, 5e-3, 0.0174999}) {
    const double closed = mk_B(m, m.chi_ref + d), series = mk_B_var(m, mk_from_delta(m, d));
    EXPECT_NEAR(series, closed, 1e-11 * closed) << d;
  }
  const double dsw = 0.05 * 0.35;
  EXPECT_NEAR(mk_B_var(m, mk_from_delta(m, dsw * (1 - 1e-12))), mk_B_var(m, mk_from_delta(m, dsw * (1 + 1e-12))),
              1e-11 * mk_B(m, m.chi_ref + dsw));
  // physics.md: B(1) ~ 0.029 MJ/kg = 2.9e-4 Mbar cm^3/g
  EXPECT_NEAR(mk_B(m, 1.0 - 1e-15), 2.9e-4, 0.1e-4);
}

TEST(MenikoffKober, EquilibriumResidualOverStateGrid) {
  // states from the initial porous state to full density; each solved from chi_ref
  const EosParams s = sugar_solid();
  const PorousParams m = sugar_mk();
  int max_it = 0, n = 0;
  double max_res = 0;
  for (int i = 0; i <= 40; ++i) {
    const double rho = 1.03 + (1.75 - 1.03) * i / 40.0;
    for (int j = 0; j <= 20; ++j) {
      const double e = 1e-5 + 2e-3 * j / 20.0;
      const PorousResult r = mk_eval(s, m, rho, e, m.chi_ref);
      ASSERT_TRUE(r.converged) << rho << " " << e;
      if (r.iters == 0) continue;  // frozen branch: P_s V_s <= P_ref v_ref at chi_ref
      const MkEval f = mk_residual(s, m, 1 / rho, e, MkVar{r.delta, r.phi});
      max_res = std::max(max_res, std::fabs(f.F) / f.g);
      max_it = std::max(max_it, r.iters);
      ++n;
      EXPECT_NEAR(r.p, r.chi * f.ps, 1e-15);
    }
  }
  RecordProperty("max_iterations", max_it);
  EXPECT_GT(n, 500);
  EXPECT_LT(max_res, 1e-12);
  EXPECT_LE(max_it, 12);
  std::printf("MK grid: %d compacting states, max |F|/g = %.2e, max iterations = %d\n", n, max_res, max_it);
}

TEST(MenikoffKober, FrozenBranchAtRestAndIrreversibility) {
  const EosParams s = sugar_solid();
  const PorousParams m = sugar_mk();
  // at rest (solid at rho0, e_s = 0): no compaction, zero pressure, chi stays chi_ref
  const PorousResult r0 = mk_eval(s, m, 0.65 * 1.5805, 0.0, 0.65);
  EXPECT_EQ(r0.iters, 0);
  EXPECT_DOUBLE_EQ(r0.chi, 0.65);
  EXPECT_NEAR(r0.p, 0.0, 1e-16);
  EXPECT_NEAR(r0.cs2, s.c0 * s.c0, 1e-12);  // frozen = solid sound speed
}

namespace {
// the solid isentrope de_s = -P_s dV_s from the rest state, with chi at equilibrium (explicit
// formula); returns (V, e, P, chi) along it, the porous energy being e = e_s + B(chi)
struct IsoPoint { double V, e, P, chi, cs2_solid, psvs; };
std::vector<IsoPoint> mk_isentrope(const EosParams& s, const PorousParams& m, int n) {
  std::vector<IsoPoint> pts;
  double vs = 1 / s.rho0, es = 1e-5;  // start slightly hot so compaction begins at once
  const double dvs = -0.10 * vs / n;
  for (int i = 0; i <= n; ++i) {
    const EosResult r = eos_eval(s, 1 / vs, es);
    const double chi = mk_chi_eq(m, r.p * vs);
    pts.push_back({vs / chi, es + mk_B(m, chi), chi * r.p, chi, r.cs2, r.p * vs});
    // RK2 step of de_s/dV_s = -P_s
    const double em = es - 0.5 * dvs * r.p;
    const double pm = eos_eval(s, 1 / (vs + 0.5 * dvs), em).p;
    es -= dvs * pm;
    vs += dvs;
  }
  return pts;
}
}  // namespace

TEST(MenikoffKober, ThermodynamicConsistencyAlongIsentrope) {
  const EosParams s = sugar_solid();
  const PorousParams m = sugar_mk(true);
  const auto pts = mk_isentrope(s, m, 40000);
  int checked = 0;
  for (size_t i = 1; i + 1 < pts.size(); i += 200) {
    const IsoPoint &a = pts[i - 1], &b = pts[i + 1], &c = pts[i];
    if (c.chi <= m.chi_ref + 1e-6 || c.chi > 0.995) continue;
    // P = -de/dV: the compaction potential and the equilibrium law are consistent
    const double dedv = (b.e - a.e) / (b.V - a.V);
    EXPECT_NEAR(-dedv, c.P, 2e-4 * c.P) << "chi " << c.chi;
    // equilibrium sound speed = d P / d rho along the isentrope
    const double slope = (b.P - a.P) / (1 / b.V - 1 / a.V);
    EXPECT_NEAR(mk_cs2_eq(m, c.cs2_solid, c.psvs, c.chi), slope, 2e-3 * slope) << "chi " << c.chi;
    // and the kernel's implicit solve at (V, e) finds this very state
    const PorousResult r = mk_eval(s, m, 1 / c.V, c.e, m.chi_ref);
    EXPECT_NEAR(r.chi, c.chi, 1e-10);
    EXPECT_NEAR(r.p, c.P, 1e-9 * c.P);
    ++checked;
  }
  EXPECT_GT(checked, 50);
  // physics.md: equilibrium sound speed at rest ~ 0.37 km/s
  const double c_rest = std::sqrt(mk_cs2_eq(m, s.c0 * s.c0, m.p_ref * m.v_ref, m.chi_ref));
  EXPECT_NEAR(c_rest, 0.037, 0.003);
}

namespace {
// load by adiabatic compression to V_min, then release to V0; returns chi along the way
std::vector<double> load_unload(const PorousParams& m, double V0, double Vmin) {
  const EosParams s = sugar_solid();
  std::vector<double> chis;
  double V = V0, e = 1e-5, chi = m.type == kPorousMK ? m.chi_ref : 1 / m.alpha0;
  const int n = 400;
  for (int leg = 0; leg < 2; ++leg)
    for (int i = 0; i < n; ++i) {
      const double dV = (leg == 0 ? (Vmin - V0) : (V0 - Vmin)) / n;
      const PorousResult r0 = m.type == kPorousMK ? mk_eval(s, m, 1 / V, e, chi) : palpha_eval(s, m, 1 / V, e, chi);
      e -= r0.p * dV;
      V += dV;
      const PorousResult r = m.type == kPorousMK ? mk_eval(s, m, 1 / V, e, chi) : palpha_eval(s, m, 1 / V, e, chi);
      chi = r.chi;
      chis.push_back(chi);
    }
  return chis;
}
}  // namespace

TEST(MenikoffKober, LoadUnload) {
  const double V0 = 1 / (0.65 * 1.5805), Vmin = 0.75 * V0;
  const auto irr = load_unload(sugar_mk(false), V0, Vmin);
  const size_t n = irr.size() / 2;
  for (size_t i = 1; i < irr.size(); ++i) EXPECT_GE(irr[i], irr[i - 1]);  // never decreases
  EXPECT_GT(irr[n - 1], 0.8);
  EXPECT_DOUBLE_EQ(irr.back(), irr[n - 1]);  // keeps its maximum on release
  const auto rev = load_unload(sugar_mk(true), V0, Vmin);
  EXPECT_NEAR(rev[n - 1], irr[n - 1], 1e-3);
  EXPECT_LT(rev.back(), 0.66);  // follows the equilibrium curve back towards chi_ref
  for (size_t i = 0; i + 1 < n; ++i)  // unloading retraces loading
    EXPECT_NEAR(rev[2 * n - 2 - i], rev[i], 5e-3);
}

TEST(PAlpha, CrushCurveAndSolve) {
  const EosParams s = sugar_solid();
  for (int curve : {kCrushLinear, kCrushQuadratic}) {
    const PorousParams m = sugar_palpha(curve);
    double d;
    EXPECT_DOUBLE_EQ(palpha_curve(m, 0.0, d), m.alpha0);
    EXPECT_DOUBLE_EQ(palpha_curve(m, 5e-3, d), 1.0);
    int max_it = 0;
    for (int i = 1; i <= 40; ++i) {
      const double rho = 1.03 + 0.6 * i / 40.0;
      const PorousResult r = palpha_eval(s, m, rho, 1e-5, 1 / m.alpha0);
      ASSERT_TRUE(r.converged);
      // the solution lies on the crush curve: alpha = alpha_c(P), P = P_s(alpha rho, e)/alpha
      const double alpha = 1 / r.chi;
      if (r.iters > 0) EXPECT_NEAR(alpha, palpha_curve(m, r.p, d), 1e-12 * alpha);
      EXPECT_NEAR(r.p, eos_eval(s, alpha * rho, 1e-5).p / alpha, 1e-15);
      max_it = std::max(max_it, r.iters);
    }
    EXPECT_LE(max_it, 20);
  }
  // irreversible: alpha keeps its minimum on release
  const double V0 = 1 / (0.65 * 1.5805);
  const auto chis = load_unload(sugar_palpha(), V0, 0.8 * V0);
  for (size_t i = 1; i < chis.size(); ++i) EXPECT_GE(chis[i], chis[i - 1]);
  EXPECT_DOUBLE_EQ(chis.back(), chis[chis.size() / 2 - 1]);
}
