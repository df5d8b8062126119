// crush: solid/gas equations of state as pure device functions behind one interface.
// Every model returns p, c^2, dp/drho|e and dp/de|rho (the porous models need the derivatives).
// Models are dispatched by a switch on EosParams::type: no virtual functions on the device.
#pragma once
#include "core/simd.hpp"

namespace crush {

enum EosType : int { kEosIdealGas = 0, kEosMieGruneisen = 1 };

// Status bits a kernel can raise (see kernels/cycle_status.hpp for how they surface).
enum EosStatus : int { kEosOk = 0, kEosOutOfRange = 1 };

struct EosParams {
  int type = kEosIdealGas;
  // ideal gas
  Real gamma = 1.4;
  // Mie-Grueneisen on a linear Us-up Hugoniot, rho*Gamma = rho0*Gamma0
  Real rho0 = 1.0, c0 = 0.0, s = 0.0, gamma0 = 0.0;
};

template <class T>
struct EosResultT {
  T p{};       // pressure
  T cs2{};     // squared (isentropic) sound speed
  T dpdrho{};  // dp/drho at fixed e
  T dpde{};    // dp/de at fixed rho
  IntT<T> status{};  // kEosOk (0) or kEosOutOfRange, per zone
};
using EosResult = EosResultT<Real>;

// Every model is a template on the value type: one zone (Real), or a host SIMD pack of zones
// (simd.hpp) that gives each lane the bits of the one-zone call.
template <class T>
KOKKOS_INLINE_FUNCTION EosResultT<T> ideal_gas_eval(const EosParams& m, T rho, T e) {
  EosResultT<T> r;
  const Real gm1 = m.gamma - 1.0;
  r.p = gm1 * rho * e;
  r.dpdrho = gm1 * e;
  r.dpde = gm1 * rho;
  r.cs2 = m.gamma * r.p / rho;
  r.cs2 = choose(r.cs2 < 0.0, 0.0, r.cs2);
  return r;
}

// Mie-Grueneisen: eta = 1 - rho0/rho, P_H = rho0 c0^2 eta / (1 - s eta)^2 (eta > 0),
// rho0 c0^2 eta in tension; E_H = P_H eta / (2 rho0); P = P_H + rho0 Gamma0 (e - E_H).
// The core takes eta directly so callers that know it more accurately can pass it.
template <class T>
KOKKOS_INLINE_FUNCTION EosResultT<T> mie_gruneisen_core(const EosParams& m, T eta, T rho, T e) {
  EosResultT<T> r;
  const Real rc2 = m.rho0 * m.c0 * m.c0;
  const auto comp = eta > 0.0;
  T den = 1.0 - m.s * eta;
  const auto bad = mand(comp, den < 1.0e-3);  // beyond the Hugoniot's validity: report, keep finite
  r.status = choose(bad, kEosOutOfRange, r.status);
  den = choose(bad, 1.0e-3, den);
  const T inv = 1.0 / den;
  const T ph = choose(comp, rc2 * eta * inv * inv, rc2 * eta);  // P_H and dP_H/deta
  const T dph = choose(comp, rc2 * (1.0 + m.s * eta) * inv * inv * inv, fill<T>(rc2));
  const T eh = 0.5 * ph * eta / m.rho0;
  const T deh = 0.5 * (ph + eta * dph) / m.rho0;
  const Real rg = m.rho0 * m.gamma0;
  const T detadrho = m.rho0 / (rho * rho);
  r.p = ph + rg * (e - eh);
  r.dpdrho = (dph - rg * deh) * detadrho;
  r.dpde = fill<T>(rg);
  r.cs2 = r.dpdrho + r.p / (rho * rho) * r.dpde;
  const Real floor = 1.0e-6 * m.c0 * m.c0;  // keep dt finite in tension
  r.cs2 = choose(r.cs2 < floor, floor, r.cs2);
  return r;
}

// Mie-Grueneisen pressure and its strain derivative at fixed e, division-light (one divide):
// E_H = c0^2 eta^2 / (2 (1 - s eta)^2), so no 1/rho0 is needed. For the porous solves, which call
// it several times per zone and step.
template <class T>
struct MgPressureT {
  T p, dpdeta, dpde;
  IntT<T> status;
};
template <class T>
KOKKOS_INLINE_FUNCTION MgPressureT<T> mie_gruneisen_p_eta(const EosParams& m, T eta, T e) {
  MgPressureT<T> r;
  const Real c2 = m.c0 * m.c0, rc2 = m.rho0 * c2, rg = m.rho0 * m.gamma0;
  const auto comp = eta > 0.0;
  T den = 1.0 - m.s * eta;
  const auto bad = mand(comp, den < 1.0e-3);
  r.status = choose(bad, kEosOutOfRange, kEosOk);
  den = choose(bad, 1.0e-3, den);
  const T inv = 1.0 / den, inv2 = inv * inv;
  const T ph = choose(comp, rc2 * eta * inv2, rc2 * eta);
  const T dph = choose(comp, rc2 * (1.0 + m.s * eta) * inv2 * inv, fill<T>(rc2));
  const T eh = choose(comp, 0.5 * c2 * eta * eta * inv2, 0.5 * c2 * eta * eta);
  const T deh = choose(comp, c2 * eta * inv2 * inv, c2 * eta);
  r.p = ph + rg * (e - eh);
  r.dpdeta = dph - rg * deh;
  r.dpde = fill<T>(rg);
  return r;
}

template <class T>
KOKKOS_INLINE_FUNCTION EosResultT<T> mie_gruneisen_eval(const EosParams& m, T rho, T e) {
  return mie_gruneisen_core(m, 1.0 - m.rho0 / rho, rho, e);
}

// a * b = hi + lo exactly (Dekker's product; no FMA needed, so identical on every backend)
template <class T>
KOKKOS_INLINE_FUNCTION void two_product(T a, T b, T& hi, T& lo) {
  hi = a * b;
  constexpr Real split = 134217729.0;  // 2^27 + 1
  const T ca = split * a, cb = split * b;
  const T ah = ca - (ca - a), al = a - ah;
  const T bh = cb - (cb - b), bl = b - bh;
  lo = ((ah * bh - hi) + ah * bl + al * bh) + al * bl;
}

// 1 - a b c to nearly full relative precision even when a b c ~ 1.
template <class T>
KOKKOS_INLINE_FUNCTION T one_minus_product3(T a, T b, T c) {
  T p1, e1, p2, e2;
  two_product(a, b, p1, e1);
  two_product(p1, c, p2, e2);
  return (1.0 - p2) - (e2 + e1 * c);
}

template <class T>
KOKKOS_INLINE_FUNCTION EosResultT<T> eos_eval(const EosParams& m, T rho, T e) {
  switch (m.type) {
    case kEosMieGruneisen: return mie_gruneisen_eval(m, rho, e);
    case kEosIdealGas: return ideal_gas_eval(m, rho, e);
    default: {  // a type no model handles: out of range, never another model's answer
      EosResultT<T> r;
      r.dpde = fill<T>(1.0);  // finite: a caller dividing by it gets a value, the status says it is wrong
      r.status = choose(fill_mask<T>(true), kEosOutOfRange, kEosOk);
      return r;
    }
  }
}

// Is p linear in e at fixed rho? (Both models here are: p = f(rho) + g(rho) e.)
KOKKOS_INLINE_FUNCTION bool eos_linear_in_e(const EosParams& m) {
  return m.type == kEosIdealGas || m.type == kEosMieGruneisen;
}

// Specific internal energy that gives pressure p at density rho (used to set initial states):
// Newton on e from e = 0. For an EOS linear in e the first step is exact and the only one (the
// bits of (p - p(rho, 0)) / dp/de); any other EOS iterates to a relative 1e-14 (at most 50 steps).
KOKKOS_INLINE_FUNCTION Real eos_energy_from_pressure(const EosParams& m, Real rho, Real p) {
  Real e = 0.0;
  for (int it = 0; it < 50; ++it) {
    const EosResult r = eos_eval(m, rho, e);
    const Real de = (p - r.p) / r.dpde;
    e = it == 0 ? de : e + de;
    if (eos_linear_in_e(m) || !(kmath::fabs(de) > 1.0e-14 * kmath::fabs(e))) break;
  }
  return e;
}

}  // namespace crush
