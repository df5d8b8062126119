// crush: what the contact's phases share inside kernels/contact/ (not a public interface): the dt
// vote's deterministic reduction, the incidence sums through the CSR, one Jacobi sweep.
#pragma once
#include <cmath>
#include <string>

#include "contact/contact.hpp"

namespace crush {
namespace contact_detail {

template <class T>
View1<T> zeros(const char* name, size_t n) {
  return View1<T>(std::string(name), n);
}

// The dt vote's reduction: the smallest dt, ties to the smaller id (the slave node's global id),
// whatever order threads join in.
struct VoteMin {
  struct value_type {
    Real dt;
    Gid id;
  };
  View1<int> bnodes, first, cand, sel, n0, n1, bidx;
  View1<Real> xi, nx, ny;
  View1<Real> x, y, u, v;
  Gid gid0;
  Real frac;
  KOKKOS_INLINE_FUNCTION void init(value_type& a) const {
    a.dt = 1.7976931348623157e308;
    a.id = 9223372036854775807LL;
  }
  KOKKOS_INLINE_FUNCTION static bool better(Real d, Gid i, Real bd, Gid bi) { return d < bd || (d == bd && i < bi); }
  KOKKOS_INLINE_FUNCTION void join(value_type& a, const value_type& b) const {
    if (better(b.dt, b.id, a.dt, a.id)) a = b;
  }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& a, const volatile value_type& b) const {
    if (better(b.dt, b.id, a.dt, a.id)) a.dt = b.dt, a.id = b.id;
  }
  KOKKOS_INLINE_FUNCTION void operator()(const int i, value_type& best) const {
    const int s = bnodes(i);
    for (int slot = first(i); slot < first(i + 1); ++slot) {
      if (!sel(slot)) continue;
      const int g = cand(slot), a = n0(g), b = n1(g);
      const Real w = xi(slot);
      const Real vrel = (u(s) - (1.0 - w) * u(a) - w * u(b)) * nx(slot) + (v(s) - (1.0 - w) * v(a) - w * v(b)) * ny(slot);
      if (!(vrel < 0.0)) continue;  // not closing
      const Real lx = x(b) - x(a), ly = y(b) - y(a);
      const Real d = frac * kmath::sqrt(lx * lx + ly * ly) / -vrel;
      const Gid id = gid0 + s;
      if (better(d, id, best.dt, best.id)) best.dt = d, best.id = id;
    }
  }
};
// How a boundary node responds to an impulse under its boundary condition, from what the predict
// pass gathered: node_impulse_response's cases, bit for bit (free: p / m; slide: the in-plane part
// over m; fixed or prescribed: none).
enum NodeKind : int { kNodeFree = 0, kNodeSlide = 1, kNodeHeld = 2 };
KOKKOS_INLINE_FUNCTION int node_kind(int bc) {
  return bc == kBcSlide ? kNodeSlide : ((bc == kBcFixed || bc == kBcVelocity) ? kNodeHeld : kNodeFree);
}
KOKKOS_INLINE_FUNCTION void gathered_response(int kind, Real minv, Real ax, Real ay, Real px, Real py, Real& dx,
                                              Real& dy) {
  if (kind == kNodeSlide) {
    const Real pn = px * ax + py * ay;
    dx = (px - pn * ax) * minv;
    dy = (py - pn * ay) * minv;
  } else if (kind == kNodeHeld) {
    dx = dy = 0.0;
  } else {
    dx = px * minv, dy = py * minv;
  }
}

// The impulse boundary node i receives from the selected pairs it is in (its compact incidences,
// build_pairs), p one per pair along the pair's normal: +p as the slave, -(1 - xi) p and -xi p as
// the segment's start and end node. Each incidence carries its pair, its signed weight (1, -(1 - xi)
// or -xi) and the pair's normal, in the node's order: the sweeps stream them and gather only p.
// (w p n with w negated is the same bits as the subtraction it replaced: negation is exact.)
KOKKOS_INLINE_FUNCTION void incidence_impulse_sum(int i, const View1<int>& ioff, const View1<int>& inc,
                                                  const View1<Real>& iw, const View1<Real>& inx,
                                                  const View1<Real>& iny, const View1<Real>& p, Real& sx, Real& sy) {
  sx = 0.0, sy = 0.0;
  for (int q = ioff(i); q < ioff(i + 1); ++q) {
    const Real wp = iw(q) * p(inc(q));
    sx += wp * inx(q), sy += wp * iny(q);
  }
}

// Nesterov's momentum schedule of the accelerated sweeps (FISTA): t_{k+1} = (1 + sqrt(1 + 4 t_k^2)) / 2,
// beta_k = (t_k - 1) / t_{k+1}; 0 on the last sweep, so that its iterate is the projected one.
struct Momentum {
  Real t = 1.0;
  Real next(bool last) {
    const Real tn = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * t * t));
    const Real beta = last ? 0.0 : (t - 1.0) / tn;
    t = tn;
    return beta;
  }
};

// The second half of a sweep: each listed boundary node's impulse sum (times sign: the rebound's
// pull), kept in px/py when keep_sum, and its response to it in dux/duy.
struct NodeSums {
  View1<int> nodes, ioff, inc, kind;
  View1<Real> iw, inx, iny, p, minv, rax, ray, px, py, dux, duy;
  Real sign;
  bool keep_sum;
  KOKKOS_INLINE_FUNCTION void operator()(const int j) const {
    const int i = nodes(j);
    Real sx, sy;
    incidence_impulse_sum(i, ioff, inc, iw, inx, iny, p, sx, sy);
    sx *= sign, sy *= sign;
    if (keep_sum) px(i) = sx, py(i) = sy;
    Real rx, ry;
    gathered_response(kind(i), minv(i), rax(i), ray(i), sx, sy, rx, ry);
    dux(i) = rx, duy(i) = ry;
  }
};

// One Jacobi sweep of n independent updates, f(k) returning update k's residual (at the iterate it
// started from): the residuals' max when a tolerance asks for it (a reduction, exact, so the same on
// any number of threads; on a GPU a host sync), else a plain launch and 0. The impulse sweeps and the
// rebound's share it.
template <class F>
Real jacobi_sweep(const char* name, int n, bool want_max, const F& f) {
  Real m = 0.0;
  if (want_max)
    Kokkos::parallel_reduce(
        name, RangePolicy(0, n),
        KOKKOS_LAMBDA(const int k, Real& mm) {
          const Real r = f(k);
          mm = r > mm ? r : mm;
        },
        Kokkos::Max<Real>(m));
  else
    Kokkos::parallel_for(name, RangePolicy(0, n), KOKKOS_LAMBDA(const int k) { f(k); });
  return m;
}

// The selection both methods share: is candidate `slot` of boundary node i the nearest, by |gap|, of
// the candidates on its segment's body (ties: the lower segment id)? w(o) > 0 marks a candidate
// within the capture distance whose normal the nodes' conditions let push; one with w 0 never is
// selected, nor compared with.
KOKKOS_INLINE_FUNCTION bool nearest_of_its_body(int i, int slot, const View1<int>& first, const View1<int>& cand,
                                                const View1<int>& sbody, const View1<Real>& w,
                                                const View1<Real>& gstar) {
  if (!(w(slot) > 0.0)) return false;
  const int g = cand(slot);
  for (int o = first(i); o < first(i + 1); ++o) {
    const int h = cand(o);
    if (o == slot || sbody(h) != sbody(g) || !(w(o) > 0.0)) continue;
    const Real a = kmath::fabs(gstar(o)), b = kmath::fabs(gstar(slot));
    if (a < b || (a == b && h < g)) return false;
  }
  return true;
}

}  // namespace contact_detail
}  // namespace crush
