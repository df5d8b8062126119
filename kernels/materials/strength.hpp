// crush: deviatoric strength -- hypoelastic stress with an objective (Jaumann) rate and radial
// return onto the von Mises surface, as pure device functions over one zone.
//  the deviator has an explicit out-of-plane component zz; in planar (plane strain) geometry it is
//  the trace-free closure zz = -(xx + yy) (plane_strain_zz), set wherever a deviator is formed;
//  in RZ it is the hoop component, evolved from its own rate u_r / r (strength_update_rz);
//  rotation: the Jaumann spin is applied as an exactly orthogonal Cayley (Hughes-Winget) rotation,
//            so a rigid rotation leaves the stress invariants unchanged to round-off;
//  return:   s = s* Y/sigma_eq when sigma_eq = sqrt(3/2 s*:s*) > Y, with
//            d eps_p = (sigma_eq - Y)/(3G + H) (H = 0 for elastic-perfectly plastic).
// The yield models sit behind yield_stress(): constant (EPP), linear hardening, and the paper's
// sigmoidal Y(P) = a + b/(1 + exp(-(P - c)/d)) with P the zone's bulk (porous) pressure.
#pragma once
#include "core/elementary.hpp"
#include "mesh/geometry.hpp"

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

// Every function below is a template on the value type: one zone (Real), or a host SIMD pack of
// zones of one material (simd.hpp), each lane with the bits of the one-zone call.
template <class T>
struct DevStressT {
  T xx{}, yy{}, xy{}, zz{};
};
using DevStress = DevStressT<Real>;

// Plane strain: the out-of-plane deviator closes the trace, zz = -(xx + yy).
template <class T>
KOKKOS_INLINE_FUNCTION DevStressT<T> plane_strain_zz(DevStressT<T> s) {
  s.zz = -(s.xx + s.yy);
  return s;
}

template <class T>
KOKKOS_INLINE_FUNCTION T yield_stress(const StrengthParams& m, T p, T eps_p) {
  switch (m.type) {
    case kYieldConstant: return fill<T>(m.y0);
    case kYieldLinear: {
      const T y = m.y0 + m.h * eps_p;
      return choose(y < m.y_max, y, m.y_max);
    }
    case kYieldPressure: {
      const Real inv_d = 1.0 / m.d;  // (a product, not a vector divide)
      const T y = m.a + m.b / (1.0 + vexp((m.c - p) * inv_d));
      return choose(y > 0.0, y, 0.0);
    }
    default: return fill<T>(0.0);
  }
}
template <class T>
KOKKOS_INLINE_FUNCTION T hardening_modulus(const StrengthParams& m, T eps_p) {
  if (m.type != kYieldLinear) return fill<T>(0.0);
  return choose(m.y0 + m.h * eps_p < m.y_max, fill<T>(m.h), 0.0);
}

// von Mises equivalent stress sqrt(3/2 s:s) of the four components
template <class T>
KOKKOS_INLINE_FUNCTION T von_mises(const DevStressT<T>& s) {
  return vsqrt(1.5 * (s.xx * s.xx + s.yy * s.yy + s.zz * s.zz + 2.0 * s.xy * s.xy));
}

// Velocity gradient of a quad from its node velocities (area-weighted, consistent with dA/dt).
template <class T>
struct VelGradT {
  T dudx, dudy, dvdx, dvdy;
};
using VelGrad = VelGradT<Real>;
template <class T>
KOKKOS_INLINE_FUNCTION VelGradT<T> quad_velocity_gradient(const QuadT<T>& q, const T u[4], const T v[4]) {
  T gx[4], gy[4];
  quad_area_gradient(q, gx, gy);
  const T inv = 1.0 / quad_area(q);
  VelGradT<T> g{fill<T>(0.0), fill<T>(0.0), fill<T>(0.0), fill<T>(0.0)};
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
template <class T>
KOKKOS_INLINE_FUNCTION DevStressT<T> jaumann_rotate(const DevStressT<T>& s, T omega, Real dt) {
  const T a = 0.5 * omega * dt;
  const T inv = 1.0 / (1.0 + a * a);
  const T c = (1.0 - a * a) * inv, sn = 2.0 * a * inv;
  // R = [[c, -sn], [sn, c]]
  const T c2 = c * c, s2 = sn * sn, cs = c * sn;
  DevStressT<T> r;
  r.xx = c2 * s.xx - 2.0 * cs * s.xy + s2 * s.yy;
  r.yy = s2 * s.xx + 2.0 * cs * s.xy + c2 * s.yy;
  r.xy = cs * (s.xx - s.yy) + (c2 - s2) * s.xy;
  r.zz = s.zz;  // the in-plane spin leaves the out-of-plane component alone
  return r;
}

template <class T>
struct ReturnResultT {
  DevStressT<T> s;
  T deps_p{};         // equivalent plastic strain increment
  T y{};              // yield stress after the increment
  IntT<T> plastic{};  // 1 where the step yielded
};
using ReturnResult = ReturnResultT<Real>;

// Radial return of a trial deviatoric stress at bulk pressure p and plastic strain eps_p.
template <class T>
KOKKOS_INLINE_FUNCTION ReturnResultT<T> radial_return(const StrengthParams& m, const DevStressT<T>& trial, T p,
                                                      T eps_p) {
  ReturnResultT<T> r;
  r.s = trial;
  const T y = yield_stress(m, p, eps_p);
  r.y = y;
  const T seq = von_mises(trial);
  const auto yields = seq > y;
  if (!any_of(yields)) return r;
  const T h = hardening_modulus(m, eps_p);
  T deps = (seq - y) / (3.0 * m.G + h);
  // only the hardening model's yield stress depends on eps_p: the others are y again
  T ynew = m.type == kYieldLinear ? yield_stress(m, p, eps_p + deps) : y;
  if (m.type == kYieldLinear) {  // hardened up to the cap within this step
    const auto cap = ynew >= m.y_max;
    ynew = choose(cap, m.y_max, ynew);
    deps = choose(cap, (seq - ynew) / (3.0 * m.G), deps);
  }
  const T f = choose(seq > 0.0, ynew / seq, 0.0);
  r.s.xx = choose(yields, trial.xx * f, trial.xx);
  r.s.yy = choose(yields, trial.yy * f, trial.yy);
  r.s.xy = choose(yields, trial.xy * f, trial.xy);
  r.s.zz = choose(yields, trial.zz * f, trial.zz);
  r.y = choose(yields, ynew, y);
  r.deps_p = choose(yields, deps, 0.0);
  r.plastic = choose(yields, 1, 0);
  return r;
}

// One zone's stress update over dt: rotate, elastic trial with the deviatoric strain rate, return.
// Planar: the trial's zz is the plane-strain closure (the rate form 2G(0 - tr/3) dt, closed exactly).
template <class T>
KOKKOS_INLINE_FUNCTION ReturnResultT<T> strength_update(const StrengthParams& m, const DevStressT<T>& s0,
                                                        const VelGradT<T>& g, Real dt, T p, T eps_p) {
  const T omega = 0.5 * (g.dvdx - g.dudy);
  DevStressT<T> t = jaumann_rotate(s0, omega, dt);
  const T third = (g.dudx + g.dvdy) * (1.0 / 3.0);
  const Real twoG = 2.0 * m.G * dt;
  t.xx += twoG * (g.dudx - third);
  t.yy += twoG * (g.dvdy - third);
  t.xy += twoG * 0.5 * (g.dudy + g.dvdx);
  return radial_return(m, plane_strain_zz(t), p, eps_p);
}

// RZ (x = z, y = r): the hoop strain rate u_r / r of a zone, as its volume rate less its area
// rate, (dV/dt)/V - (dA/dt)/A: consistent with the density change, no division by r.
template <class T>
KOKKOS_INLINE_FUNCTION T rz_hoop_rate(const QuadT<T>& q, const T u[4], const T v[4]) {
  T ax[4], ay[4], vx[4], vy[4];
  quad_area_gradient(q, ax, ay);
  quad_rz_volume_gradient(q, vx, vy);
  T da = fill<T>(0.0), dv = fill<T>(0.0);
  for (int k = 0; k < 4; ++k) {
    da += ax[k] * u[k] + ay[k] * v[k];
    dv += vx[k] * u[k] + vy[k] * v[k];
  }
  return dv / quad_rz_volume(q) - da / quad_area(q);
}

// The deviatoric rate of one step in RZ: the in-plane part as in plane strain, and the hoop
// component zz from its own rate; the 3D trace (dudx + dvdy + hoop) is removed from each.
template <class T>
KOKKOS_INLINE_FUNCTION void add_rz_deviatoric_rate(DevStressT<T>& t, const VelGradT<T>& g, T hoop, Real two_g_dt) {
  const T third = (g.dudx + g.dvdy + hoop) * (1.0 / 3.0);
  t.xx += two_g_dt * (g.dudx - third);
  t.yy += two_g_dt * (g.dvdy - third);
  t.xy += two_g_dt * 0.5 * (g.dudy + g.dvdx);
  t.zz += two_g_dt * (hoop - third);
}

// One zone's stress update over dt in RZ: rotate (the in-plane spin leaves the hoop component
// alone), elastic trial on all four components, radial return.
template <class T>
KOKKOS_INLINE_FUNCTION ReturnResultT<T> strength_update_rz(const StrengthParams& m, const DevStressT<T>& s0,
                                                           const VelGradT<T>& g, T hoop, Real dt, T p, T eps_p) {
  const T omega = 0.5 * (g.dvdx - g.dudy);
  DevStressT<T> t = jaumann_rotate(s0, omega, dt);
  add_rz_deviatoric_rate(t, g, hoop, 2.0 * m.G * dt);
  return radial_return(m, t, p, eps_p);
}

}  // namespace crush
