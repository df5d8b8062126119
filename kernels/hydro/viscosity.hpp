// crush: artificial viscosity forces on one quad, as pure device functions.
//  - tensor viscosity of Campbell & Shashkov (JCP 172, 739, 2001), in the corner form that
//    LANL's PENNANT uses (QCS), evaluated for the four corners of a zone in registers;
//  - edge viscosity of Caramana, Shashkov & Whalen (JCP 144, 70, 1998), with their limiter psi per
//    edge when given (edge_limiter.hpp: the force times 1 - psi).
// Both add edge forces to the node forces of the zone (+ on the edge's first node, - on the
// second), so they enter the compatible energy update like every other corner force.
// Templates on the value type (Real, or a host SIMD pack of zones: simd.hpp): the skipped
// corners and edges of the scalar algorithm are masks, so every lane gets the scalar result.
#pragma once
#include "mesh/geometry.hpp"

namespace crush {

template <class T>
struct ViscosityOutT {
  T q{};   // zone viscous pressure (mean over compressing corners), for output
  T du{};  // velocity scale for the time step: q1*cs + 2*q2*max edge |du.dx|/|dx|
};
using ViscosityOut = ViscosityOutT<Real>;

template <class T>
KOKKOS_INLINE_FUNCTION ViscosityOutT<T> tensor_viscosity(const QuadT<T>& q, const T u[4], const T v[4], T rho,
                                                         T cs, Real q1, Real q2, Real q_gamma, T fx[4],
                                                         T fy[4]) {
  ViscosityOutT<T> out;
  const T zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const T zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  const T zu = 0.25 * (u[0] + u[1] + u[2] + u[3]);
  const T zv = 0.25 * (v[0] + v[1] + v[2] + v[3]);
  T elen[4], ielen[4];  // edge k joins node k and k+1; 1/length (0 for a collapsed edge)
  T dumax = fill<T>(0.0);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3;
    const T dx = q.x[kp] - q.x[k], dy = q.y[kp] - q.y[k];
    elen[k] = vsqrt(dx * dx + dy * dy);
    ielen[k] = choose(elen[k] > 0.0, 1.0 / elen[k], 0.0);
    const T dux = vabs((u[kp] - u[k]) * dx + (v[kp] - v[k]) * dy) * ielen[k];
    dumax = choose(dux > dumax, dux, dumax);
  }
  out.du = q1 * cs + 2.0 * q2 * dumax;

  const Real cf = 0.25 * (q_gamma + 1.0);
  // each corner's share of the force on its two edges: a (edge k) and b (edge k-1), x and y
  T ax_[4], ay_[4], bx_[4], by_[4];
  T qsum = fill<T>(0.0), ncomp = fill<T>(0.0);
  // unrolled: GCC 12 keeps this loop rolled (its body is large), so every corner reloads the
  // zone's arrays from the stack; unrolled, the corner forces kernel is ~8% faster (same bits)
CRUSH_UNROLL4
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    const T de1 = elen[km], de2 = elen[k];
    auto ok = mnot(mor(de1 < 1.0e-12, de2 < 1.0e-12));
    // corner points: 0 node, 1 next edge midpoint, 2 zone centre, 3 previous edge midpoint
    const T x0 = q.x[k], y0 = q.y[k];
    const T x1 = 0.5 * (q.x[k] + q.x[kp]), y1 = 0.5 * (q.y[k] + q.y[kp]);
    const T x3 = 0.5 * (q.x[km] + q.x[k]), y3 = 0.5 * (q.y[km] + q.y[k]);
    const T u0 = u[k], v0 = v[k];
    const T u1 = 0.5 * (u[k] + u[kp]), v1 = 0.5 * (v[k] + v[kp]);
    const T u3 = 0.5 * (u[km] + u[k]), v3 = 0.5 * (v[km] + v[k]);
    const T cvol = 0.5 * cross2<T>(zx - x0, zy - y0, x3 - x1, y3 - y1);
    // corner divergence (x 2 cvol); only compressing corners of positive area get a viscosity
    const T div2 = cross2<T>(zu - u0, zv - v0, x3 - x1, y3 - y1) - cross2<T>(u3 - u1, v3 - v1, zx - x0, zy - y0);
    ok = mand(ok, mand(cvol > 0.0, div2 < 0.0));
    ax_[k] = ay_[k] = bx_[k] = by_[k] = fill<T>(0.0);
    if (!any_of(ok)) continue;
    const T ide1 = ielen[km], ide2 = ielen[k];
    const T c = 4.0 * ((x3 - x0) * (x1 - x0) + (y3 - y0) * (y1 - y0)) * (ide1 * ide2);
    // evolution length and velocity jump across the corner
    const T dxx1 = 0.5 * (x1 + zx - x0 - x3), dyy1 = 0.5 * (y1 + zy - y0 - y3);
    const T dxx2 = 0.5 * (zx + x3 - x0 - x1), dyy2 = 0.5 * (zy + y3 - y0 - y1);
    // r = dl1/dl2 where |dx1.uav| dl2 > |dx2.uav| dl1, else dl2/dl1: compared and divided in
    // squares, evol = sqrt(4 cvol r) = sqrt(4 cvol sqrt(r^2)) (two roots and a divide, not four)
    const T l1 = dxx1 * dxx1 + dyy1 * dyy1, l2 = dxx2 * dxx2 + dyy2 * dyy2;  // dl1^2, dl2^2
    const T uav = 0.25 * (u0 + u1 + zu + u3), vav = 0.25 * (v0 + v1 + zv + v3);
    const T a1 = dxx1 * uav + dyy1 * vav, a2 = dxx2 * uav + dyy2 * vav;
    const auto big1 = (a1 * a1) * l2 > (a2 * a2) * l1;
    const T rr = choose(big1, l1, l2) / choose(big1, l2, l1);
    T evol = vsqrt(4.0 * cvol * vsqrt(rr));
    const T minelen = choose(de1 < de2, de1, de2);
    evol = choose(evol < 2.0 * minelen, evol, 2.0 * minelen);
    const T ax = u1 + zu - u0 - u3, ay = v1 + zv - v0 - v3;
    const T bx = zu + u3 - u0 - u1, by = zv + v3 - v0 - v1;
    const T dv1 = ax * ax + ay * ay, dv2 = bx * bx + by * by;
    const T du = vsqrt(choose(dv1 > dv2, dv1, dv2));
    const T t = q2 * cf * du, l = q1 * cs;
    const T kur = t + vsqrt(t * t + l * l);
    const T rmu = kur * rho * evol;
    const T sin2 = 1.0 - c * c;
    const auto good = mand(ok, mnot(sin2 < 1.0e-4));
    // div2 / (2 cvol) and cvol / sin2 with one division
    const T s2 = choose(good, sin2, 1.0);
    const T inv = 1.0 / ((2.0 * cvol) * s2);
    const T div = div2 * s2 * inv;
    qsum = choose(ok, qsum + -rmu * div, qsum);
    ncomp = choose(ok, ncomp + 1.0, ncomp);
    const T r1 = rmu * ide1, r2 = rmu * ide2;
    const T qex0 = choose(ok, r1 * (u[k] - u[km]), 0.0);
    const T qey0 = choose(ok, r1 * (v[k] - v[km]), 0.0);
    const T qex1 = choose(ok, r2 * (u[kp] - u[k]), 0.0);
    const T qey1 = choose(ok, r2 * (v[kp] - v[k]), 0.0);
    const T w = choose(good, 2.0 * (cvol * cvol) * inv, 0.0);
    const T ccos = choose(good, c, 0.0);
    ax_[k] = w * (qex1 + ccos * qex0), ay_[k] = w * (qey1 + ccos * qey0);
    bx_[k] = w * (qex0 + ccos * qex1), by_[k] = w * (qey0 + ccos * qey1);
  }
  const auto some = ncomp > 0.0;
  if (!any_of(some)) return out;  // no compressing corner: no viscous force
  out.q = choose(some, qsum / ncomp, 0.0);
  for (int k = 0; k < 4; ++k) {  // edge k: corners k (c1) and k+1 (c2)
    const int kp = (k + 1) & 3;
    const auto act = mand(some, mnot(elen[k] < 1.0e-12));
    const T sx = (ax_[k] + bx_[kp]) * ielen[k];
    const T sy = (ay_[k] + by_[kp]) * ielen[k];
    fx[k] = choose(act, fx[k] + sx, fx[k]);
    fy[k] = choose(act, fy[k] + sy, fy[k]);
    fx[kp] = choose(act, fx[kp] - sx, fx[kp]);
    fy[kp] = choose(act, fy[kp] - sy, fy[kp]);
  }
  return out;
}

// Edge viscosity: on each compressing edge (du.dx < 0), a force of magnitude
// rho (q2 cf |du| + sqrt((q2 cf |du|)^2 + (q1 cs)^2)) |du| |S| along du, where S is the
// median segment (zone centre to edge midpoint) that separates the edge's two corners.
// qe / |du| is formed without dividing by |du| (a jump of ~1e-170 ahead of a wave squares to 0).
template <class T>
KOKKOS_INLINE_FUNCTION ViscosityOutT<T> edge_viscosity(const QuadT<T>& q, const T u[4], const T v[4], T rho, T cs,
                                                       Real q1, Real q2, Real q_gamma, T fx[4], T fy[4],
                                                       const T* psi = nullptr) {
  ViscosityOutT<T> out;
  const T zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const T zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  const Real cf = 0.25 * (q_gamma + 1.0);
  T dumax = fill<T>(0.0), qmax = fill<T>(0.0);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3;
    const T dx = q.x[kp] - q.x[k], dy = q.y[kp] - q.y[k];
    const T du = u[kp] - u[k], dv = v[kp] - v[k];
    const T len = vsqrt(dx * dx + dy * dy);
    const auto edge = mnot(len < 1.0e-12);  // collapsed edges are skipped
    const T dot = du * dx + dv * dy;
    const T dux = vabs(dot) / len;
    dumax = choose(mand(edge, dux > dumax), dux, dumax);
    const auto comp = mand(edge, dot < 0.0);
    if (!any_of(comp)) continue;
    const T dmag = vsqrt(du * du + dv * dv);
    const T t = q2 * cf * dmag, l = q1 * cs;
    const T lim = psi ? 1.0 - psi[k] : fill<T>(1.0);
    const T qd = rho * (t + vsqrt(t * t + l * l)) * lim;  // qe / |du|
    const T qe = qd * dmag;
    const T sxl = 0.5 * (q.x[k] + q.x[kp]) - zx, syl = 0.5 * (q.y[k] + q.y[kp]) - zy;
    const T slen = vsqrt(sxl * sxl + syl * syl);
    const T f = qd * slen;
    fx[k] = choose(comp, fx[k] + f * du, fx[k]);
    fy[k] = choose(comp, fy[k] + f * dv, fy[k]);
    fx[kp] = choose(comp, fx[kp] - f * du, fx[kp]);
    fy[kp] = choose(comp, fy[kp] - f * dv, fy[kp]);
    qmax = choose(mand(comp, qe > qmax), qe, qmax);
  }
  out.q = qmax;
  out.du = q1 * cs + 2.0 * q2 * dumax;
  return out;
}

}  // namespace crush
