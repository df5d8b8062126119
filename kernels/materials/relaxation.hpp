// crush: rate-dependent compaction -- the solid fraction relaxes toward its equilibrium value,
//   d chi / dt = (chi_eq(V, e) - chi) / tau,
// for either porous model (the paper's proposed fix for P-alpha's too-rapid collapse).
//
// The step: the rate-independent solve (mk_eval / palpha_eval) gives chi_eq at the end-of-step
// (V, e), with the irreversibility bound chi_eq >= chi_old as before; then over the step chi_eq is
// held and the ODE integrated exactly:
//   chi_new = chi_old + w (chi_eq - chi_old),  w = 1 - exp(-dt / tau)   (expm1: exact for dt << tau).
// w is in [0, 1] for every dt / tau, so the update is unconditionally stable: dt >> tau gives
// w = 1 (the equilibrium model, bit for bit: the equilibrium result is returned unchanged), dt = 0
// gives chi unchanged (zone_init never relaxes). The zone's state is then evaluated at (V, e,
// chi_new): P = chi P_s(chi V, e - B(chi)) for MK, P = P_s(rho / chi, e) chi for P-alpha.
//
// Energy: relaxation happens at fixed total specific energy e (the hydro's variable; MK's stored
// compaction energy B(chi) is part of e), so the compaction work relaxation dissipates becomes
// solid internal energy e_s = e - B(chi) and the total energy balance closes to round-off as it
// does without relaxation. Entropy production is T dS = (P_s V_s - g(chi)) d chi / chi >= 0 for MK
// while chi rises toward chi_eq (P_s V_s > g below the root).
//
// Sound speeds: the frozen one (solid at fixed chi) is what the dt and the viscosity use, as
// without relaxation, so a zone with tau << dt is limited as the equilibrium model is and one with
// tau >> dt as a solid is: no extra dt vote is needed. The path slope of the half-step pressure
// is the frozen one blended toward the equilibrium path by w. chi_lag = chi - chi_eq (<= 0 while
// compaction lags) is returned for output, exact in the more precise of MK's two variables.
#pragma once
#include "core/elementary.hpp"
#include "materials/porous.hpp"

namespace crush {

// w = 1 - exp(-dt / tau): the fraction of the gap to equilibrium closed in one step (tau > 0).
// Arithmetic (the series below x = 1e-3, else elementary.hpp's exp): the same bits on every
// backend, and no cancellation for dt << tau.
KOKKOS_INLINE_FUNCTION Real relax_weight(Real dt, Real tau) {
  const Real x = dt / tau;
  if (x < 1.0e-3) return x * (1.0 - 0.5 * x * (1.0 - x * (1.0 / 3.0) * (1.0 - 0.25 * x)));
  return 1.0 - exp_arith(-x);
}

// MK: relax from chi_old toward eq (the equilibrium result at (rho, e)) by w in (0, 1).
template <class T>
KOKKOS_INLINE_FUNCTION PorousResultT<T> mk_relax(const EosParams& solid, const PorousParams& m, T rho, T e,
                                                 T chi_old, const PorousResultT<T>& eq, Real w) {
  PorousResultT<T> out = eq;
  // chi_old in the pair (delta, phi), the more precise variable exact, as mk_eval's lower bound
  const MkVarT<T> xo = mk_from_chi(m, chi_old);
  // a pack in which no lane's equilibrium moved from chi_old (at rest, unloading): nothing to
  // relax, and the equilibrium result is already the state at chi_old
  if (!any_of(mor(eq.delta != xo.d, eq.phi != xo.f))) return out;
  const MkVarT<T> xn = mk_select(eq.delta <= eq.phi, mk_from_delta(m, xo.d + w * (eq.delta - xo.d)),
                                 mk_from_phi(m, xo.f + w * (eq.phi - xo.f)));
  const T V = 1.0 / rho;
  const MkEvalT<T> r = mk_residual(solid, m, V, e, xn);
  const T chi = mk_chi(m, xn);
  out.delta = xn.d;
  out.phi = xn.f;
  out.chi = chi;
  out.p = chi * r.ps;
  out.cs2 = r.cs2;
  out.cs2_eq = mk_cs2_eq_g(m, r.cs2, r.ps * chi * V, chi, xn.f, r.g);
  out.cs2_path = r.cs2 + w * (eq.cs2_path - r.cs2);
  out.chi_lag = choose(xn.d <= xn.f, xn.d - eq.delta, eq.phi - xn.f);
  out.compacting = choose(chi > chi_old, 1, 0);
  out.status = choose(eq.status != 0, eq.status, r.status);
  return out;
}

// classical P-alpha: the same law on chi = 1 / alpha (one zone).
KOKKOS_INLINE_FUNCTION PorousResult palpha_relax(const EosParams& solid, const PorousParams& m, Real rho, Real e,
                                                 Real chi_old, const PorousResult& eq, Real w) {
  PorousResult out = eq;
  const Real chi = chi_old + w * (eq.chi - chi_old);
  const Real alpha = 1.0 / chi;
  const EosResult s = eos_eval(solid, alpha * rho, e);
  const Real p = s.p / alpha;
  Real dadp = 0.0;
  palpha_curve(m, p, dadp);
  out.chi = chi;
  out.p = p;
  out.cs2 = s.cs2;
  out.cs2_eq = palpha_cs2_eq(s, rho, p, alpha, dadp);
  out.cs2_path = s.cs2 + w * (eq.cs2_path - s.cs2);
  out.chi_lag = chi - eq.chi;
  out.compacting = chi > chi_old ? 1: 0;
  out.status = eq.status != 0 ? eq.status: s.status;
  return out;
}

}  // namespace crush
