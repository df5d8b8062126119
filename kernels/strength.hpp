// crush: deviatoric strength -- hypoelastic stress with an objective (Jaumann) rate and radial
// return onto the von Mises surface, as pure device functions over one zone.
//  plane strain: s_xx, s_yy, s_xy are stored, s_zz = -(s_xx + s_yy);
//  rotation: the Jaumann spin is applied as an exactly orthogonal Cayley (Hughes-Winget) rotation,
//            so a rigid rotation leaves the stress invariants unchanged to round-off;
//  return:   s = s* Y/sigma_eq when sigma_eq = sqrt(3/2 s*:s*) > Y, with
//            d eps_p = (sigma_eq - Y)/(3G + H) (H = 0 for elastic-perfectly plastic).
// The yield models sit behind yield_stress(): constant (EPP), linear hardening, and the paper's
// sigmoidal Y(P) = a + b/(1 + exp(-(P - c)/d)) with P the zone's bulk (porous) pressure.
#pragma once
#include "geometry.hpp"

namespace crush {

enum YieldType : int { kYieldNone = 0, kYieldConstant = 1, kYieldLinear = 2, kYieldPressure = 3 };

struct StrengthParams {
  int type = kYieldNone;  // kYieldNone: no strength (a fluid)
  Real G = 0.0;           // shear modulus
  Real y0 = 0.0;          // constant / initial yield stress
  Real h = 0.0;           // linear hardening modulus dY/d eps_p
  Real y_max = 1.0e300;   // cap on the hardened yield stress
  Real a = 0.0, b = 0.0, c = 0.0, d = 1.0;  // Y(P) = a + b / (1 + exp(-(P - c)/d))
};

struct DevStress {
  Real xx = 0.0, yy = 0.0, xy = 0.0;
};

KOKKOS_INLINE_FUNCTION Real yield_stress(const StrengthParams& m, Real p, Real eps_p) {
  switch (m.type) {
    case kYieldConstant: return m.y0;
    case kYieldLinear: {
      const Real y = m.y0 + m.h * eps_p;
      return y < m.y_max ? y : m.y_max;
    }
    case kYieldPressure: {
      const Real y = m.a + m.b / (1.0 + kmath::exp(-(p - m.c) / m.d));
      return y > 0.0 ? y : 0.0;
    }
    default: return 0.0;
  }
}
KOKKOS_INLINE_FUNCTION Real hardening_modulus(const StrengthParams& m, Real eps_p) {
  return (m.type == kYieldLinear && m.y0 + m.h * eps_p < m.y_max) ? m.h : 0.0;
}

// von Mises equivalent stress sqrt(3/2 s:s), plane strain
KOKKOS_INLINE_FUNCTION Real von_mises(const DevStress& s) {
  const Real zz = -(s.xx + s.yy);
  return kmath::sqrt(1.5 * (s.xx * s.xx + s.yy * s.yy + zz * zz + 2.0 * s.xy * s.xy));
}

// Velocity gradient of a quad from its node velocities (area-weighted, consistent with dA/dt).
struct VelGrad {
  Real dudx, dudy, dvdx, dvdy;
};
KOKKOS_INLINE_FUNCTION VelGrad quad_velocity_gradient(const Quad& q, const Real u[4], const Real v[4]) {
  Real gx[4], gy[4];
  quad_area_gradient(q, gx, gy);
  const Real inv = 1.0 / quad_area(q);
  VelGrad g{0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 4; ++k) {
    g.dudx += u[k] * gx[k];
    g.dudy += u[k] * gy[k];
    g.dvdx += v[k] * gx[k];
    g.dvdy += v[k] * gy[k];
  }
  g.dudx *= inv, g.dudy *= inv, g.dvdx *= inv, g.dvdy *= inv;
  return g;
}

// Rotate s by the spin omega = 1/2 (dv/dx - du/dy) over dt (Cayley: cos = (1-a^2)/(1+a^2),
// sin = 2a/(1+a^2), a = omega dt / 2), s <- R s R^T.
KOKKOS_INLINE_FUNCTION DevStress jaumann_rotate(const DevStress& s, Real omega, Real dt) {
  const Real a = 0.5 * omega * dt;
  const Real inv = 1.0 / (1.0 + a * a);
  const Real c = (1.0 - a * a) * inv, sn = 2.0 * a * inv;
  // R = [[c, -sn], [sn, c]]
  const Real c2 = c * c, s2 = sn * sn, cs = c * sn;
  DevStress r;
  r.xx = c2 * s.xx - 2.0 * cs * s.xy + s2 * s.yy;
  r.yy = s2 * s.xx + 2.0 * cs * s.xy + c2 * s.yy;
  r.xy = cs * (s.xx - s.yy) + (c2 - s2) * s.xy;
  return r;
}

struct ReturnResult {
  DevStress s;
  Real deps_p = 0.0;  // equivalent plastic strain increment
  Real y = 0.0;       // yield stress after the increment
  int plastic = 0;
};

// Radial return of a trial deviatoric stress at bulk pressure p and plastic strain eps_p.
KOKKOS_INLINE_FUNCTION ReturnResult radial_return(const StrengthParams& m, const DevStress& trial, Real p,
                                                  Real eps_p) {
  ReturnResult r;
  r.s = trial;
  const Real y = yield_stress(m, p, eps_p);
  r.y = y;
  const Real seq = von_mises(trial);
  if (seq > y) {
    const Real h = hardening_modulus(m, eps_p);
    r.deps_p = (seq - y) / (3.0 * m.G + h);
    Real ynew = yield_stress(m, p, eps_p + r.deps_p);
    if (m.type == kYieldLinear && ynew >= m.y_max) {  // hardened up to the cap within this step
      ynew = m.y_max;
      r.deps_p = (seq - ynew) / (3.0 * m.G);
    }
    const Real f = seq > 0.0 ? ynew / seq : 0.0;
    r.s.xx *= f, r.s.yy *= f, r.s.xy *= f;
    r.y = ynew;
    r.plastic = 1;
  }
  return r;
}

// One zone's stress update over dt: rotate, elastic trial with the deviatoric strain rate, return.
KOKKOS_INLINE_FUNCTION ReturnResult strength_update(const StrengthParams& m, const DevStress& s0, const VelGrad& g,
                                                    Real dt, Real p, Real eps_p) {
  const Real omega = 0.5 * (g.dvdx - g.dudy);
  DevStress t = jaumann_rotate(s0, omega, dt);
  const Real third = (g.dudx + g.dvdy) / 3.0;
  const Real twoG = 2.0 * m.G * dt;
  t.xx += twoG * (g.dudx - third);
  t.yy += twoG * (g.dvdy - third);
  t.xy += twoG * 0.5 * (g.dudy + g.dvdx);
  return radial_return(m, t, p, eps_p);
}

}  // namespace crush
