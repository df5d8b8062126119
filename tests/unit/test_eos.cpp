// EOS kernels: values, derivatives against finite differences, sound speed against the
// isentrope, and the Hugoniot reference curve of the Mie-Grueneisen form.
#include <gtest/gtest.h>

#include "materials/eos.hpp"

using namespace crush;

namespace {
EosParams pmma() {
  EosParams m;
  m.type = kEosMieGruneisen;
  m.rho0 = 1.182, m.c0 = 0.218, m.s = 2.088, m.gamma0 = 0.85;
  return m;
}
void check_derivatives(const EosParams& m, double rho, double e) {
  const EosResult r = eos_eval(m, rho, e);
  const double hr = 1e-7 * rho, he = 1e-7 * (std::fabs(e) + 1e-3);
  const double dpdr = (eos_eval(m, rho + hr, e).p - eos_eval(m, rho - hr, e).p) / (2 * hr);
  const double dpde = (eos_eval(m, rho, e + he).p - eos_eval(m, rho, e - he).p) / (2 * he);
  EXPECT_NEAR(r.dpdrho, dpdr, 1e-6 * (std::fabs(dpdr) + 1e-6)) << "rho " << rho << " e " << e;
  EXPECT_NEAR(r.dpde, dpde, 1e-6 * (std::fabs(dpde) + 1e-6));
  EXPECT_NEAR(r.cs2, r.dpdrho + r.p / (rho * rho) * r.dpde, 1e-12 * std::fabs(r.cs2) + 1e-14);
}
// dp/drho along the isentrope de = p/rho^2 drho (central difference, second order)
double isentrope_slope(const EosParams& m, double rho, double e) {
  const double h = 1e-5 * rho;
  auto step = [&](double dr) {  // RK2 along de/drho = p/rho^2
    const double p0 = eos_eval(m, rho, e).p;
    const double em = e + 0.5 * dr * p0 / (rho * rho);
    const double pm = eos_eval(m, rho + 0.5 * dr, em).p;
    return eos_eval(m, rho + dr, e + dr * pm / ((rho + 0.5 * dr) * (rho + 0.5 * dr))).p;
  };
  return (step(h) - step(-h)) / (2 * h);
}
}  // namespace

TEST(IdealGas, PressureSoundSpeedDerivatives) {
  EosParams g;
  g.gamma = 1.4;
  const EosResult r = eos_eval(g, 2.0, 3.0);
  EXPECT_DOUBLE_EQ(r.p, 0.4 * 2.0 * 3.0);
  EXPECT_NEAR(r.cs2, 1.4 * r.p / 2.0, 1e-14);
  check_derivatives(g, 2.0, 3.0);
  EXPECT_NEAR(isentrope_slope(g, 2.0, 3.0), r.cs2, 1e-7 * r.cs2);
}

TEST(MieGruneisen, ZeroAtReferenceAndOnHugoniot) {
  const EosParams m = pmma();
  EXPECT_NEAR(eos_eval(m, m.rho0, 0.0).p, 0.0, 1e-15);
  // on the reference Hugoniot (e = E_H) the pressure is P_H = rho0 c0^2 eta / (1 - s eta)^2,
  // and the jump conditions give Us = c0 + s up
  for (double up : {0.005, 0.01, 0.03}) {
    const double us = m.c0 + m.s * up, eta = up / us, rho = m.rho0 / (1 - eta);
    const double ph = m.rho0 * us * up, eh = 0.5 * up * up;
    EXPECT_NEAR(eos_eval(m, rho, eh).p, ph, 1e-12 * ph);
  }
}

TEST(MieGruneisen, DerivativesAndSoundSpeed) {
  const EosParams m = pmma();
  for (double rho : {1.0, 1.182, 1.3, 1.5})
    for (double e : {0.0, 1e-3, 1e-2}) {
      check_derivatives(m, rho, e);
      const EosResult r = eos_eval(m, rho, e);
      // (not at rho0 itself: the reference curve's second derivative jumps there by design)
      if (rho != m.rho0) EXPECT_NEAR(isentrope_slope(m, rho, e), r.cs2, 1e-6 * r.cs2);
    }
  EXPECT_NEAR(std::sqrt(eos_eval(m, m.rho0, 0.0).cs2), m.c0, 1e-14);
}

TEST(MieGruneisen, SmoothThroughZeroStrainAndGuardsCompressionLimit) {
  const EosParams m = pmma();
  const double a = eos_eval(m, m.rho0 * (1 + 1e-9), 0.0).dpdrho, b = eos_eval(m, m.rho0 * (1 - 1e-9), 0.0).dpdrho;
  EXPECT_NEAR(a, b, 1e-6 * a);
  EXPECT_EQ(eos_eval(m, 1.3, 0.0).status, kEosOk);
  const double rho_lim = m.rho0 * m.s / (m.s - 1);  // 1 - s eta = 0
  EXPECT_EQ(eos_eval(m, 0.9999 * rho_lim, 0.0).status, kEosOutOfRange);
}

TEST(Eos, EnergyFromPressureInvertsPressure) {
  EosParams g;
  g.gamma = 5.0 / 3.0;
  EXPECT_NEAR(eos_eval(g, 1.3, eos_energy_from_pressure(g, 1.3, 0.7)).p, 0.7, 1e-14);
  const EosParams m = pmma();
  EXPECT_NEAR(eos_eval(m, 1.25, eos_energy_from_pressure(m, 1.25, 0.01)).p, 0.01, 1e-14);
}
