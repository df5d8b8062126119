// Strength: radial return (on the surface to round-off, closed-form plastic strain), objectivity
// under rigid rotation, pressure-dependent yield along a uniaxial compression, and the
// elastic-plastic piston against the two-wave Rankine-Hugoniot solution computed here.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "materials/eos.hpp"
#include "verification/exact/roots.hpp"
#include "helpers.hpp"
#include "materials/strength.hpp"

using namespace crush;
using namespace crush_test;

namespace {
StrengthParams epp(double G, double Y) {
  StrengthParams m;
  m.type = kYieldConstant, m.G = G, m.y0 = Y;
  return m;
}
DevStress random_dev(std::mt19937& g, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  DevStress s;
  s.xx = d(g), s.yy = d(g), s.xy = d(g);
  return plane_strain_zz(s);
}
}  // namespace

TEST(ReturnMapping, OnTheSurfaceAndNoFlowInside) {
  std::mt19937 g(11);
  const StrengthParams m = epp(0.1, 1e-3);
  for (int i = 0; i < 200; ++i) {
    const DevStress t = random_dev(g, 3e-3);
    const ReturnResult r = radial_return(m, t, 0.0, 0.0);
    const double seq = von_mises(t);
    if (seq > m.y0) {
      EXPECT_TRUE(r.plastic);
      EXPECT_NEAR(von_mises(r.s), m.y0, 1e-15 * m.y0);
      EXPECT_NEAR(r.deps_p, (seq - m.y0) / (3 * m.G), 1e-15);  // EPP closed form
      EXPECT_NEAR(r.s.xx / t.xx, m.y0 / seq, 1e-13);             // radial: same direction
    } else {
      EXPECT_FALSE(r.plastic);
      EXPECT_EQ(r.deps_p, 0.0);
      EXPECT_EQ(r.s.xx, t.xx);
      EXPECT_EQ(r.s.xy, t.xy);
    }
  }
}

TEST(ReturnMapping, LinearHardeningClosedForm) {
  StrengthParams m;
  m.type = kYieldLinear, m.G = 0.1, m.y0 = 4e-3, m.h = 0.05;
  std::mt19937 g(12);
  for (int i = 0; i < 100; ++i) {
    const DevStress t = random_dev(g, 1e-2);
    const double eps0 = 0.01 * i / 100.0, y = m.y0 + m.h * eps0, seq = von_mises(t);
    const ReturnResult r = radial_return(m, t, 0.0, eps0);
    if (seq <= y) continue;
    EXPECT_NEAR(r.deps_p, (seq - y) / (3 * m.G + m.h), 1e-15);
    EXPECT_NEAR(von_mises(r.s), m.y0 + m.h * (eps0 + r.deps_p), 1e-15);  // on the hardened surface
  }
}

TEST(Objectivity, RigidRotationKeepsInvariants) {
  const StrengthParams m = epp(0.1, 1.0);
  DevStress s;
  s.xx = 2e-3, s.yy = -0.5e-3, s.xy = 0.7e-3;
  s = plane_strain_zz(s);
  const double tr0 = s.xx + s.yy, det0 = s.xx * s.yy - s.xy * s.xy, vm0 = von_mises(s);
  const double omega = 0.3, dt = 0.01;
  const VelGrad rot{0.0, -omega, omega, 0.0};  // u = -omega y, v = omega x
  for (int i = 0; i < 10000; ++i) s = strength_update(m, s, rot, dt, 0.0, 0.0).s;
  // exactly orthogonal per step: what remains after 10^4 steps is round-off accumulation (~N eps)
  EXPECT_NEAR(s.xx + s.yy, tr0, 2e-12 * std::fabs(tr0));
  EXPECT_NEAR(s.xx * s.yy - s.xy * s.xy, det0, 2e-12 * std::fabs(det0));
  EXPECT_NEAR(von_mises(s), vm0, 2e-12 * vm0);
  // and it did rotate: by omega t = 30 rad (to second order in omega dt)
  DevStress s0;
  s0.xx = 2e-3, s0.yy = -0.5e-3, s0.xy = 0.7e-3;
  const double th = omega * dt * 10000, c = std::cos(th), sn = std::sin(th);
  const double xx = c * c * s0.xx - 2 * c * sn * s0.xy + sn * sn * s0.yy;
  EXPECT_NEAR(s.xx, xx, 2e-3 * std::fabs(s0.xx) + 1e-5);
}

TEST(PressureDependentYield, DeviatorEqualsYofPWhilePlastic) {
  EosParams eos;
  eos.type = kEosMieGruneisen, eos.rho0 = 1.5805, eos.c0 = 0.304, eos.s = 2.0, eos.gamma0 = 1.04;
  StrengthParams m;
  m.type = kYieldPressure, m.G = 0.1, m.a = 0.0, m.b = 0.132, m.c = 1.9e-3, m.d = 1e-4;
  DevStress s;
  double rho = eos.rho0, eps = 0.0;
  const double rate = -0.05, dt = 0.002;  // uniaxial compression d_xx = rate
  int plastic = 0;
  for (int i = 0; i < 500; ++i) {
    rho /= (1 + rate * dt);
    const double p = eos_eval(eos, rho, 0.0).p;
    const ReturnResult r = strength_update(m, s, VelGrad{rate, 0.0, 0.0, 0.0}, dt, p, eps);
    s = r.s;
    eps += r.deps_p;
    const double y = m.a + m.b / (1 + std::exp(-(p - m.c) / m.d));
    if (r.plastic) {
      ++plastic;
      EXPECT_NEAR(von_mises(s), y, 1e-14 * y + 1e-18) << "p " << p;
    } else {
      EXPECT_LE(von_mises(s), y * (1 + 1e-14));
    }
  }
  EXPECT_GT(plastic, 50);
}

namespace {
struct TwoWave { double ue, up1, sig1, ul, up2; };
// Elastic precursor to the Hugoniot elastic limit (log strain ln(1-eta) = -Y/(2G) in uniaxial
// strain), then a plastic shock to the piston speed with s_xx = -2/3 Y; Lagrangian jump conditions.
TwoWave two_wave(double up) {
  EosParams e;
  e.type = kEosMieGruneisen, e.rho0 = 2.79, e.c0 = 0.533, e.s = 1.34, e.gamma0 = 2.0;
  const double G = 0.286, Y = 0.0026, r0 = e.rho0;
  const double eta1 = 1 - std::exp(-Y / (2 * G));
  double sig1 = 0, e1 = 0;
  for (int i = 0; i < 20; ++i) {
    sig1 = eos_eval(e, r0 / (1 - eta1), e1).p + 2.0 / 3.0 * Y;
    e1 = 0.5 * sig1 * eta1 / r0;
  }
  const double ue = std::sqrt(sig1 / (r0 * eta1)), up1 = ue * eta1;
  auto resid = [&](double eta2) {
    const double ul = (up - up1) / (eta2 - eta1), sig2 = sig1 + r0 * ul * (up - up1);
    const double e2 = e1 + 0.5 * (sig1 + sig2) * (eta2 - eta1) / r0;
    return eos_eval(e, r0 / (1 - eta2), e2).p + 2.0 / 3.0 * Y - sig2;
  };
  const double eta2 = bisect(resid, eta1 * 1.0001, 0.1);
  return {ue, up1, sig1, (up - up1) / (eta2 - eta1), up};
}
// Lagrangian position (zone index) where the zone velocity falls through `level`, rightmost
double front(const RunOut& r, double level, double dx) {
  for (size_t z = r.zones.u.size() - 1; z > 0; --z)
    if (r.zones.u[z - 1] >= level && r.zones.u[z] < level)
      return dx * (z - 0.5 + (r.zones.u[z - 1] - level) / (r.zones.u[z - 1] - r.zones.u[z]));
  return -1;
}
}  // namespace

TEST(ElasticPlasticPiston, TwoWaveStructure) {
  const TwoWave w = two_wave(0.01);
  const double dx = 2.0 / 800;
  double xe[2], xp[2];
  const double ts[2] = {1.0, 2.0};
  for (int i = 0; i < 2; ++i) {
    const RunOut r = run_deck("verification/ep_piston.yaml", {"time.end=" + std::to_string(ts[i])});
    ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
    xe[i] = front(r, 0.5 * w.up1, dx);
    xp[i] = front(r, 0.5 * (w.up1 + w.up2), dx);
    if (i == 1) {  // the HEL plateau between the two fronts
      double u = 0, sig = 0;
      int n = 0;
      for (size_t z = 0; z < r.zones.u.size(); ++z) {
        const double X = dx * (z + 0.5);
        if (X > xp[1] + 0.05 && X < xe[1] - 0.05) u += r.zones.u[z], sig -= r.zones.sigma_xx[z], ++n;
      }
      ASSERT_GT(n, 20);
      EXPECT_NEAR(u / n, w.up1, 0.02 * w.up1);
      EXPECT_NEAR(sig / n, w.sig1, 0.02 * w.sig1);
      EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
    }
  }
  EXPECT_NEAR((xe[1] - xe[0]) / (ts[1] - ts[0]), w.ue, 0.02 * w.ue);
  EXPECT_NEAR((xp[1] - xp[0]) / (ts[1] - ts[0]), w.ul, 0.02 * w.ul);
  EXPECT_GT(w.ue, 1.15 * w.ul);  // the waves do separate
}

TEST(ElasticPlasticPiston, PlasticWorkIsInternalEnergyAndTotalEnergyIsConserved) {
  // a bar thrown at a wall in a closed box: impact, plastic flow, ringing
  const RunOut r = run_deck("verification/ep_piston.yaml",
                            {"boundaries.0.type=symmetry", "regions.bar.velocity=[-0.02, 0.0]", "time.end=4.0"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
  double wp = 0, ie = 0, eps = 0;
  const double mz = 2.79 * (2.0 / 800) * 0.0025;  // zone mass
  for (size_t z = 0; z < r.zones.wp.size(); ++z) wp += mz * r.zones.wp[z], ie += mz * r.zones.e[z], eps += r.zones.eps_p[z];
  EXPECT_GT(eps, 0.0);
  EXPECT_GT(wp, 0.0);
  EXPECT_LT(wp, ie);  // the plastic work is part of the internal energy gained
}
