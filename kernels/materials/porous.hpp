// crush: porous models wrapped around any solid EOS, as per-zone device functions.
//
// Menikoff-Kober (MK, AIP Conf. Proc. 505, 129, 2000; the paper's Eq. 2 and supp. B.2):
//   solid fraction chi (alpha = 1/chi), V_s = chi V, e = e_s + B(chi), P = chi P_s(V_s, e - B(chi)),
//   equilibrium P_s V_s = g(chi) = P_ref v_ref - P_c v_ref ln((1-chi)/(1-chi_ref)),
//   B(chi) = int_{chi_ref}^{chi} g(x)/x dx
//          = (P_ref v_ref + P_c v_ref ln(1-chi_ref)) ln(chi/chi_ref) + P_c v_ref (Li2(chi) - Li2(chi_ref)).
//   Each evaluation solves F(chi) = P_s(chi V, e - B(chi)) chi V - g(chi) = 0 by a bracketed,
//   safeguarded Newton iteration on [chi_lo, 1) with analytic derivatives and a fixed cap.
//   Irreversible (default): chi_lo = chi_old, chi never decreases; if F(chi_old) <= 0 the zone
//   stays on the frozen branch (solid EOS at fixed chi). Reversible: chi_lo = chi_ref.
//
// Classical P-alpha (Herrmann 1969, Carroll-Holt pressure; supp. B.1): P = P_s(alpha rho, e)/alpha,
//   alpha = alpha_c(P) on loading, piecewise linear (Eq. S1) or Herrmann's quadratic, alpha never
//   increases; no stored energy: all compaction work heats the material.
#pragma once
#include "core/dilog.hpp"
#include "core/elementary.hpp"
#include "materials/eos.hpp"

namespace crush {

enum PorousType : int { kPorousNone = 0, kPorousMK = 1, kPorousPAlpha = 2 };
enum CrushCurve : int { kCrushLinear = 0, kCrushQuadratic = 1 };

struct PorousParams {
  int type = kPorousNone;
  int reversible = 0;
  // MK
  Real p_c = 1.18e-3, chi_ref = 0.65, p_ref = 1.0e-6, v_ref = 0.0;
  // P-alpha
  Real alpha0 = 1.0, p_e = 0.0, p_sat = 1.0;
  int curve = kCrushLinear;
  // the solve
  Real tol = 1.0e-13;  // relative residual |F| / g (MK) or |G| (P-alpha)
  int max_iter = 60;
  // rate dependence (relaxation.hpp): relaxation time of the solid fraction, us; 0 = equilibrium
  Real tau = 0.0;
  // MK: Taylor coefficients of B(chi_ref + delta) = sum_n b_n delta^(n+1), set by mk_prepare
  static constexpr int kBSeries = 14;
  Real b_series[kBSeries] = {};
};

template <class T>
struct PorousResultT {
  T p{};
  T chi = fill<T>(1.0);  // new solid fraction
  T delta{};             // MK: chi - chi_ref and 1 - chi; the smaller of the two is exact
  T phi{};
  T cs2{};               // frozen sound speed^2 (solid at fixed chi): for dt and viscosity
  T cs2_path{};          // dp/drho along the loading path: equilibrium while compacting
  T cs2_eq{};            // equilibrium sound speed^2 (output)
  T chi_lag{};           // chi - chi_eq (relaxation; 0 at equilibrium)
  IntT<T> iters{};
  IntT<T> converged = choose(fill_mask<T>(true), 1, 0);
  IntT<T> compacting{};  // 1 if chi moved this evaluation
  IntT<T> status{};      // kEosOk
};
using PorousResult = PorousResultT<Real>;

// ---------------------------------------------------------------- Menikoff-Kober ----------
// The unknown is carried as the pair (delta, phi) = (chi - chi_ref, 1 - chi), delta + phi =
// 1 - chi_ref, with the smaller of the two exact: near the onset of compaction F changes by more
// than 1e-12 g per ulp of chi, and near full density likewise per ulp of 1 - chi, so one double
// for chi cannot resolve the root to the residual the solve promises. With the pair it can.
template <class T>
struct MkVarT {
  T d, f;  // delta = chi - chi_ref, phi = 1 - chi
};
using MkVar = MkVarT<Real>;
// Every MK function below is a template on the value type (one zone, or a host SIMD pack of
// zones, simd.hpp): branches are masks, libm calls are made only on the lanes that take them.
template <class T>
KOKKOS_INLINE_FUNCTION MkVarT<T> mk_select(MaskT<T> m, const MkVarT<T>& a, const MkVarT<T>& b) {
  return {choose(m, a.d, b.d), choose(m, a.f, b.f)};
}
template <class T>
KOKKOS_INLINE_FUNCTION MkVarT<T> mk_from_delta(const PorousParams& m, T d) {
  return {d, (1.0 - m.chi_ref) - d};
}
template <class T>
KOKKOS_INLINE_FUNCTION MkVarT<T> mk_from_phi(const PorousParams& m, T f) {
  return {(1.0 - m.chi_ref) - f, f};
}
// a stored solid fraction (>= chi_ref) as the pair, the more precise variable from chi itself
template <class T>
KOKKOS_INLINE_FUNCTION MkVarT<T> mk_from_chi(const PorousParams& m, T chi) {
  return mk_select(chi < 0.5 * (1.0 + m.chi_ref), mk_from_delta(m, chi - m.chi_ref), mk_from_phi(m, 1.0 - chi));
}
template <class T>
KOKKOS_INLINE_FUNCTION T mk_chi(const PorousParams& m, const MkVarT<T>& x) {
  return choose(x.d <= x.f, m.chi_ref + x.d, 1.0 - x.f);
}
// order and distance of two points, each measured in its more precise variable
template <class T>
KOKKOS_INLINE_FUNCTION MaskT<T> mk_less(const MkVarT<T>& a, const MkVarT<T>& b) {
  const auto both_phi = mand(a.d > a.f, b.d > b.f);
  return choose(both_phi, a.f > b.f, a.d < b.d);
}
template <class T>
KOKKOS_INLINE_FUNCTION MaskT<T> mk_tight(const MkVarT<T>& a, const MkVarT<T>& b) {  // a < b within round-off
  const auto in_delta = b.d - a.d <= 4.0e-16 * b.d, in_phi = a.f - b.f <= 4.0e-16 * a.f;
  return choose(b.d <= b.f, in_delta, mand(a.d > a.f, in_phi));
}
// Near full density F is nearly linear in ln(1 - chi) (g ~ -ln phi): there the bisection is
// geometric in phi and the Newton step is taken in ln phi.
template <class T>
KOKKOS_INLINE_FUNCTION MkVarT<T> mk_mid(const PorousParams& m, const MkVarT<T>& a, const MkVarT<T>& b) {
  return mk_select(a.d > a.f, mk_from_phi(m, vsqrt(a.f * b.f)), mk_from_delta(m, 0.5 * (a.d + b.d)));
}
// (active: the lanes whose result is used)
template <class T>
KOKKOS_INLINE_FUNCTION MkVarT<T> mk_step(const PorousParams& m, const MkVarT<T>& x, T dchi, MaskT<T> active) {
  const auto lin = x.d <= x.f;
  const T shrink = vexp(mand(mnot(lin), active), -dchi / x.f);
  return mk_select(lin, mk_from_delta(m, x.d + dchi), mk_from_phi(m, x.f * shrink));
}

template <class T>
KOKKOS_INLINE_FUNCTION T mk_g_var(const PorousParams& m, const MkVarT<T>& x, MaskT<T> active) {
  const Real ic = 1.0 / (1.0 - m.chi_ref);  // (products, not vector divides)
  const T l = vlog1p_or_log(x.d <= x.f, -x.d * ic, x.f * ic, active);
  return m.p_ref * m.v_ref - m.p_c * m.v_ref * l;
}
KOKKOS_INLINE_FUNCTION Real mk_g(const PorousParams& m, Real chi) {
  return m.p_ref * m.v_ref - m.p_c * m.v_ref * kmath::log((1.0 - chi) / (1.0 - m.chi_ref));
}
KOKKOS_INLINE_FUNCTION Real mk_B(const PorousParams& m, Real chi) {
  const Real a = m.p_ref * m.v_ref + m.p_c * m.v_ref * kmath::log1p(-m.chi_ref);
  return a * kmath::log(chi / m.chi_ref) + m.p_c * m.v_ref * (dilog(chi) - dilog(m.chi_ref));
}
// B near the onset: the closed form loses ~1e-19 to cancellation (Li2(chi) - Li2(chi_ref)), as
// large as the whole residual tolerance there. For delta <= 0.05 (1 - chi_ref) the Taylor series
// of int_0^delta g(chi_ref + t)/(chi_ref + t) dt is used instead: exact to round-off of B, and a
// 14-term Horner polynomial is much cheaper than the dilogarithm.
// Host-side: fill b_series (called once per material at setup).
inline void mk_prepare(PorousParams& m) {
  const Real A = m.p_ref * m.v_ref, P = m.p_c * m.v_ref, c = 1.0 - m.chi_ref, x0 = m.chi_ref;
  Real a[PorousParams::kBSeries], h[PorousParams::kBSeries];
  a[0] = A;  // numerator g(chi_ref + t) = A + P sum_k (t/c)^k / k
  Real ck = 1.0;
  for (int k = 1; k < PorousParams::kBSeries; ++k) ck *= c, a[k] = P / (k * ck);
  h[0] = 1.0 / x0;  // 1/(chi_ref + t) = (1/x0) sum_j (-t/x0)^j
  for (int j = 1; j < PorousParams::kBSeries; ++j) h[j] = -h[j - 1] / x0;
  for (int n = 0; n < PorousParams::kBSeries; ++n) {
    Real Gn = 0.0;
    for (int k = 0; k <= n; ++k) Gn += a[k] * h[n - k];
    m.b_series[n] = Gn / (n + 1);
  }
}
template <class T>
KOKKOS_INLINE_FUNCTION T mk_B_var(const PorousParams& m, const MkVarT<T>& x, MaskT<T> active = fill_mask<T>(true)) {
  static_assert(PorousParams::kBSeries == 14, "Estrin scheme below is written for 14 terms");
  const Real* b = m.b_series;
  const T t = x.d, t2 = t * t, t4 = t2 * t2, t8 = t4 * t4;  // Estrin: short dependency chains
  const T r0 = (b[0] + b[1] * t) + (b[2] + b[3] * t) * t2;
  const T r1 = (b[4] + b[5] * t) + (b[6] + b[7] * t) * t2;
  const T r2 = (b[8] + b[9] * t) + (b[10] + b[11] * t) * t2;
  const T r3 = b[12] + b[13] * t;
  const T series = t * ((r0 + r1 * t4) + (r2 + r3 * t4) * t8);
  const auto far = mand(active, x.d > 0.05 * (1.0 - m.chi_ref));
  return choose(far, lane_map(far, x.d, [&](Real d) { return mk_B(m, m.chi_ref + d); }), series);
}

// explicit equilibrium fraction for a given solid P_s V_s (>= chi_ref)
KOKKOS_INLINE_FUNCTION Real mk_chi_eq(const PorousParams& m, Real psvs) {
  if (psvs <= m.p_ref * m.v_ref) return m.chi_ref;
  return 1.0 - (1.0 - m.chi_ref) * exp_arith(-(psvs - m.p_ref * m.v_ref) / (m.p_c * m.v_ref));
}

template <class T>
struct MkEvalT {
  T F{}, dF{}, ps{}, g{};
  T cs2{};  // solid sound speed^2 at this state (frozen porous sound speed)
  IntT<T> status{};
};
using MkEval = MkEvalT<Real>;
template <class T>
KOKKOS_INLINE_FUNCTION MkEvalT<T> mk_select(MaskT<T> m, const MkEvalT<T>& a, const MkEvalT<T>& b) {
  MkEvalT<T> r;
  r.F = choose(m, a.F, b.F), r.dF = choose(m, a.dF, b.dF), r.ps = choose(m, a.ps, b.ps), r.g = choose(m, a.g, b.g);
  r.cs2 = choose(m, a.cs2, b.cs2), r.status = choose(m, a.status, b.status);
  return r;
}
// F = P_s(chi V, e - B(chi)) chi V - g(chi) at x, and dF/dchi (active: the lanes whose result is used).
template <class T>
KOKKOS_INLINE_FUNCTION MkEvalT<T> mk_residual(const EosParams& solid, const PorousParams& m, T V, T e,
                                              const MkVarT<T>& x, MaskT<T> active = fill_mask<T>(true)) {
  MkEvalT<T> r;
  const T chi = mk_chi(m, x);
  const T vs = chi * V;
  const T es = e - mk_B_var(m, x, active);
  T dpsdvs, dpde;
  if (solid.type == kEosMieGruneisen) {  // eta = 1 - rho0 chi V without cancellation
    const T rho0 = fill<T>(solid.rho0);
    const T eta = choose(x.d <= x.f, one_minus_product3(rho0, fill<T>(m.chi_ref), V) - solid.rho0 * V * x.d,
                         one_minus_product3(rho0, fill<T>(1.0), V) + solid.rho0 * V * x.f);
    const MgPressureT<T> s = mie_gruneisen_p_eta(solid, eta, es);
    r.ps = s.p;
    dpsdvs = -solid.rho0 * s.dpdeta;  // d eta / d V_s = -rho0
    dpde = s.dpde;
    r.status = s.status;
    // c_s^2 = dP/drho_s + P/rho_s^2 dP/de = V_s^2 (rho0 dP/deta + P dP/de)
    r.cs2 = vs * vs * (solid.rho0 * s.dpdeta + s.p * s.dpde);
    const Real floor = 1.0e-6 * solid.c0 * solid.c0;
    r.cs2 = choose(r.cs2 < floor, floor, r.cs2);
  } else {
    const EosResultT<T> s = eos_eval(solid, 1.0 / vs, es);
    r.ps = s.p;
    dpsdvs = -s.dpdrho / (vs * vs);
    dpde = s.dpde;
    r.status = s.status;
    r.cs2 = s.cs2;
  }
  r.g = mk_g_var(m, x, active);
  r.F = r.ps * vs - r.g;
  // dP_s/dchi = dP_s/dV_s V + dP_s/de_s (-B'), B' = g/chi; one divide for 1/chi and 1/phi
  const T inv = 1.0 / (chi * x.f);
  const T dps = dpsdvs * V - dpde * r.g * x.f * inv;
  r.dF = dps * vs + r.ps * V - m.p_c * m.v_ref * chi * inv;
  return r;
}

// Equilibrium sound speed^2 (EOSlib EqPorous::c2): c_s^2 - (c_s^2 - P_s V_s)^2 / (c_s^2 + chi^2 B''),
// chi^2 B'' = chi g'(chi) - g(chi).
// With phi > 0: d^2 / (c_s^2 + chi^2 B'') = d^2 phi / (phi (c_s^2 - g) + chi P_c v_ref), one divide.
template <class T>
KOKKOS_INLINE_FUNCTION T mk_cs2_eq_g(const PorousParams& m, T cs2_solid, T psvs, T chi, T phi, T g) {
  const T d = cs2_solid - psvs;
  const T den = phi * (cs2_solid - g) + chi * (m.p_c * m.v_ref);  // phi (c_s^2 + chi^2 B'')
  const T c2 = choose(den > 0.0, cs2_solid - d * d * phi / den, cs2_solid);
  return choose(c2 > 0.0, c2, 0.0);
}
KOKKOS_INLINE_FUNCTION Real mk_cs2_eq(const PorousParams& m, Real cs2_solid, Real psvs, Real chi) {
  return mk_cs2_eq_g(m, cs2_solid, psvs, chi, 1.0 - chi, mk_g(m, chi));
}

// The solve of one zone, or of a pack of zones in lock step: each lane iterates exactly as it
// would alone (its own brackets, steps and stopping test) and then stays put while the others
// finish; a pack of zones at rest (no lane compacting) costs one residual.
template <class T>
KOKKOS_INLINE_FUNCTION PorousResultT<T> mk_eval(const EosParams& solid, const PorousParams& m, T rho, T e,
                                                T chi_old) {
  PorousResultT<T> out;
  const T V = 1.0 / rho;
  const Real c = 1.0 - m.chi_ref;
  const MkVarT<T> top = mk_from_phi(m, fill<T>(1.0e-15 * c));  // chi < 1
  MkVarT<T> lo = mk_from_delta(m, fill<T>(0.0));
  if (!m.reversible)
    lo = mk_select(chi_old > m.chi_ref, mk_from_chi(m, chi_old), lo);
  lo = mk_select(mk_less(top, lo), top, lo);
  MkEvalT<T> r = mk_residual(solid, m, V, e, lo);
  MkVarT<T> x = lo;
  IntT<T> it{};
  // compaction: a root lies in (lo, 1) since g -> inf as chi -> 1
  auto run = mand(r.F > 0.0, mk_less(lo, top));
  out.converged = choose(run, 0, 1);
  if (any_of(run)) {
    MkVarT<T> a = lo, b = top;  // F(top) < 0 for any finite P_s: g(top) ~ 34 P_c v_ref
    MkVarT<T> x0 = mk_select(r.dF < 0.0, mk_step(m, a, -r.F / r.dF, run), mk_mid(m, a, b));  // Newton off lo
    x0 = mk_select(mand(mk_less(a, x0), mk_less(x0, b)), x0, mk_mid(m, a, b));
    x = mk_select(run, x0, x);
    for (int k = 1; k <= m.max_iter && any_of(run); ++k) {
      r = mk_select(run, mk_residual(solid, m, V, e, x, run), r);
      it = choose(run, k, it);
      const auto small = mand(run, vabs(r.F) <= m.tol * vabs(r.g));
      out.converged = choose(small, 1, out.converged);
      run = mand(run, mnot(small));
      const auto up = r.F > 0.0;
      a = mk_select(mand(run, up), x, a);
      b = mk_select(mand(run, mnot(up)), x, b);
      const auto tight = mand(run, mk_tight(a, b));  // bracket at round-off: as far as doubles allow
      out.converged = choose(tight, 1, out.converged);
      run = mand(run, mnot(tight));
      MkVarT<T> next = mk_select(r.dF < 0.0, mk_step(m, x, -r.F / r.dF, run), mk_mid(m, a, b));
      next = mk_select(mand(mk_less(a, next), mk_less(next, b)), next, mk_mid(m, a, b));
      x = mk_select(run, next, x);  // (a lane that runs out of iterations keeps its last step)
    }
  }
  const T chi = mk_chi(m, x);
  out.delta = x.d;
  out.phi = x.f;
  out.chi = chi;
  out.iters = it;
  const auto compacting = chi > chi_old;
  out.compacting = choose(compacting, 1, 0);
  const T vs = chi * V;
  out.p = chi * r.ps;
  out.cs2 = r.cs2;
  out.cs2_eq = mk_cs2_eq_g(m, r.cs2, r.ps * vs, chi, x.f, r.g);
  // on the equilibrium branch (compacting, or reversible) the path slope is the equilibrium one
  const auto on_eq = mor(compacting, mand(fill_mask<T>(m.reversible != 0), x.d > 0.0));
  out.cs2_path = choose(on_eq, out.cs2_eq, out.cs2);
  out.status = r.status;
  return out;
}

// ---------------------------------------------------------------- classical P-alpha -------
KOKKOS_INLINE_FUNCTION Real palpha_curve(const PorousParams& m, Real p, Real& dadp) {
  dadp = 0.0;
  if (p <= m.p_e) return m.alpha0;
  if (p >= m.p_sat) return 1.0;
  const Real w = m.p_sat - m.p_e;
  if (m.curve == kCrushQuadratic) {  // Herrmann: 1 + (alpha0 - 1) ((P_sat - P)/(P_sat - P_e))^2
    const Real t = (m.p_sat - p) / w;
    dadp = -2.0 * (m.alpha0 - 1.0) * t / w;
    return 1.0 + (m.alpha0 - 1.0) * t * t;
  }
  dadp = -(m.alpha0 - 1.0) / w;  // Eq. S1
  return m.alpha0 - (m.alpha0 - 1.0) * (p - m.p_e) / w;
}

// adiabatic slope along the crush curve: c_s^2 / (1 - (dPs/drhos rho - P) alpha'(P) / alpha)
KOKKOS_INLINE_FUNCTION Real palpha_cs2_eq(const EosResult& s, Real rho, Real p, Real alpha, Real dadp) {
  const Real den = 1.0 - (s.dpdrho * rho - p) * dadp / alpha;
  const Real c2c = den > 0.0 ? s.cs2 / den : s.cs2;
  return c2c > 0.0 ? c2c : 0.0;
}

KOKKOS_INLINE_FUNCTION PorousResult palpha_eval(const EosParams& solid, const PorousParams& m, Real rho, Real e,
                                                Real chi_old) {
  PorousResult out;
  const Real a_old = 1.0 / chi_old;
  EosResult s = eos_eval(solid, a_old * rho, e);
  Real p = s.p / a_old;
  Real dadp = 0.0;
  Real alpha = a_old;
  int it = 0;
  // G(alpha) = alpha - alpha_c(P(alpha)), G(1) <= 0: compaction if G(alpha_old) > 0
  if (a_old > 1.0 && a_old - palpha_curve(m, p, dadp) > 0.0) {
    s = eos_eval(solid, rho, e);
    if (s.p >= m.p_sat) {  // fully compacted
      alpha = 1.0;
      it = 1;
    } else {
      Real lo = 1.0, hi = a_old;
      out.converged = 0;
      for (it = 1; it <= m.max_iter; ++it) {
        s = eos_eval(solid, alpha * rho, e);
        p = s.p / alpha;
        const Real G = alpha - palpha_curve(m, p, dadp);
        if (kmath::fabs(G) <= m.tol * alpha) {
          out.converged = 1;
          break;
        }
        if (G > 0.0) hi = alpha; else lo = alpha;
        if (hi - lo <= 4.0e-16 * hi) {
          out.converged = 1;
          break;
        }
        const Real dG = 1.0 - dadp * (s.dpdrho * rho - p) / alpha;  // dP/dalpha = (dPs/drhos rho - P)/alpha
        Real next = dG > 0.0 ? alpha - G / dG : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        alpha = next;
      }
      if (it > m.max_iter) it = m.max_iter;
    }
    s = eos_eval(solid, alpha * rho, e);
    p = s.p / alpha;
    palpha_curve(m, p, dadp);
    out.compacting = alpha < a_old ? 1 : 0;
  }
  out.chi = 1.0 / alpha;
  out.iters = it;
  out.p = p;
  out.cs2 = s.cs2;
  out.cs2_eq = palpha_cs2_eq(s, rho, p, alpha, dadp);
  out.cs2_path = out.compacting ? out.cs2_eq : out.cs2;
  out.status = s.status;
  return out;
}

}  // namespace crush
