// crush: artificial viscosity forces on one quad, as pure device functions.
//  - tensor viscosity of Campbell & Shashkov (JCP 172, 739, 2001), in the corner form that
//    LANL's PENNANT uses (QCS), evaluated for the four corners of a zone in registers;
//  - edge viscosity of Caramana, Shashkov & Whalen (JCP 144, 70, 1998), without limiter.
// Both add edge forces to the node forces of the zone (+ on the edge's first node, - on the
// second), so they enter the compatible energy update like every other corner force.
#pragma once
#include "geometry.hpp"

namespace crush {

struct ViscosityOut {
  Real q = 0.0;   // zone viscous pressure (mean over compressing corners), for output
  Real du = 0.0;  // velocity scale for the time step: q1*cs + 2*q2*max edge |du.dx|/|dx|
};

KOKKOS_INLINE_FUNCTION ViscosityOut tensor_viscosity(const Quad& q, const Real u[4], const Real v[4],
                                                     Real rho, Real cs, Real q1, Real q2,
                                                     Real q_gamma, Real fx[4], Real fy[4]) {
  ViscosityOut out;
  const Real zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const Real zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  const Real zu = 0.25 * (u[0] + u[1] + u[2] + u[3]);
  const Real zv = 0.25 * (v[0] + v[1] + v[2] + v[3]);
  Real elen[4], ielen[4];  // edge k joins node k and k+1; 1/length (0 for a collapsed edge)
  Real dumax = 0.0;
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3;
    const Real dx = q.x[kp] - q.x[k], dy = q.y[kp] - q.y[k];
    elen[k] = kmath::sqrt(dx * dx + dy * dy);
    ielen[k] = elen[k] > 0.0 ? 1.0 / elen[k] : 0.0;
    const Real dux = kmath::fabs((u[kp] - u[k]) * dx + (v[kp] - v[k]) * dy) * ielen[k];
    dumax = dux > dumax ? dux : dumax;
  }
  out.du = q1 * cs + 2.0 * q2 * dumax;

  const Real cf = 0.25 * (q_gamma + 1.0);
  Real w[4], ccos[4], qex0[4], qey0[4], qex1[4], qey1[4];
  Real qsum = 0.0;
  int ncomp = 0;
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    w[k] = 0.0;
    ccos[k] = 0.0;
    qex0[k] = qey0[k] = qex1[k] = qey1[k] = 0.0;
    const Real de1 = elen[km], de2 = elen[k];
    if (de1 < 1.0e-12 || de2 < 1.0e-12) continue;
    // corner points: 0 node, 1 next edge midpoint, 2 zone centre, 3 previous edge midpoint
    const Real x0 = q.x[k], y0 = q.y[k];
    const Real x1 = 0.5 * (q.x[k] + q.x[kp]), y1 = 0.5 * (q.y[k] + q.y[kp]);
    const Real x3 = 0.5 * (q.x[km] + q.x[k]), y3 = 0.5 * (q.y[km] + q.y[k]);
    const Real u0 = u[k], v0 = v[k];
    const Real u1 = 0.5 * (u[k] + u[kp]), v1 = 0.5 * (v[k] + v[kp]);
    const Real u3 = 0.5 * (u[km] + u[k]), v3 = 0.5 * (v[km] + v[k]);
    const Real cvol = 0.5 * cross2(zx - x0, zy - y0, x3 - x1, y3 - y1);
    if (!(cvol > 0.0)) continue;
    // corner divergence (x 2 cvol); only compressing corners get a viscosity
    const Real div2 = cross2(zu - u0, zv - v0, x3 - x1, y3 - y1) - cross2(u3 - u1, v3 - v1, zx - x0, zy - y0);
    if (!(div2 < 0.0)) continue;
    const Real div = div2 / (2.0 * cvol);
    const Real ide1 = ielen[km], ide2 = ielen[k];
    const Real c = 4.0 * ((x3 - x0) * (x1 - x0) + (y3 - y0) * (y1 - y0)) * (ide1 * ide2);
    // evolution length and velocity jump across the corner
    const Real dxx1 = 0.5 * (x1 + zx - x0 - x3), dyy1 = 0.5 * (y1 + zy - y0 - y3);
    const Real dxx2 = 0.5 * (zx + x3 - x0 - x1), dyy2 = 0.5 * (zy + y3 - y0 - y1);
    const Real dl1 = kmath::sqrt(dxx1 * dxx1 + dyy1 * dyy1);
    const Real dl2 = kmath::sqrt(dxx2 * dxx2 + dyy2 * dyy2);
    const Real uav = 0.25 * (u0 + u1 + zu + u3), vav = 0.25 * (v0 + v1 + zv + v3);
    const Real t1 = kmath::fabs((dxx1 * uav + dyy1 * vav) * dl2);
    const Real t2 = kmath::fabs((dxx2 * uav + dyy2 * vav) * dl1);
    const Real r = t1 > t2 ? dl1 / dl2 : dl2 / dl1;
    Real evol = kmath::sqrt(4.0 * cvol * r);
    const Real minelen = de1 < de2 ? de1 : de2;
    evol = evol < 2.0 * minelen ? evol : 2.0 * minelen;
    const Real ax = u1 + zu - u0 - u3, ay = v1 + zv - v0 - v3;
    const Real bx = zu + u3 - u0 - u1, by = zv + v3 - v0 - v1;
    const Real dv1 = ax * ax + ay * ay, dv2 = bx * bx + by * by;
    const Real du = kmath::sqrt(dv1 > dv2 ? dv1 : dv2);
    const Real t = q2 * cf * du, l = q1 * cs;
    const Real kur = t + kmath::sqrt(t * t + l * l);
    const Real rmu = kur * rho * evol;
    qsum += -rmu * div;
    ++ncomp;
    const Real r1 = rmu * ide1, r2 = rmu * ide2;
    qex0[k] = r1 * (u[k] - u[km]);
    qey0[k] = r1 * (v[k] - v[km]);
    qex1[k] = r2 * (u[kp] - u[k]);
    qey1[k] = r2 * (v[kp] - v[k]);
    const Real sin2 = 1.0 - c * c;
    w[k] = sin2 < 1.0e-4 ? 0.0 : cvol / sin2;
    ccos[k] = sin2 < 1.0e-4 ? 0.0 : c;
  }
  if (ncomp == 0) return out;  // no compressing corner: no viscous force
  out.q = qsum / ncomp;
  for (int k = 0; k < 4; ++k) {  // edge k: corners k (c1) and k+1 (c2)
    const int kp = (k + 1) & 3;
    if (elen[k] < 1.0e-12) continue;
    const Real sx = (w[k] * (qex1[k] + ccos[k] * qex0[k]) + w[kp] * (qex0[kp] + ccos[kp] * qex1[kp])) * ielen[k];
    const Real sy = (w[k] * (qey1[k] + ccos[k] * qey0[k]) + w[kp] * (qey0[kp] + ccos[kp] * qey1[kp])) * ielen[k];
    fx[k] += sx;
    fy[k] += sy;
    fx[kp] -= sx;
    fy[kp] -= sy;
  }
  return out;
}

// Edge viscosity: on each compressing edge (du.dx < 0), a force of magnitude
// rho (q2 cf |du| + sqrt((q2 cf |du|)^2 + (q1 cs)^2)) |du| |S| along du, where S is the
// median segment (zone centre to edge midpoint) that separates the edge's two corners.
KOKKOS_INLINE_FUNCTION ViscosityOut edge_viscosity(const Quad& q, const Real u[4], const Real v[4],
                                                   Real rho, Real cs, Real q1, Real q2, Real q_gamma,
                                                   Real fx[4], Real fy[4]) {
  ViscosityOut out;
  const Real zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const Real zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  const Real cf = 0.25 * (q_gamma + 1.0);
  Real dumax = 0.0, qmax = 0.0;
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3;
    const Real dx = q.x[kp] - q.x[k], dy = q.y[kp] - q.y[k];
    const Real du = u[kp] - u[k], dv = v[kp] - v[k];
    const Real len = kmath::sqrt(dx * dx + dy * dy);
    if (len < 1.0e-12) continue;
    const Real dot = du * dx + dv * dy;
    const Real dux = kmath::fabs(dot) / len;
    dumax = dux > dumax ? dux : dumax;
    if (!(dot < 0.0)) continue;
    const Real dmag = kmath::sqrt(du * du + dv * dv);
    const Real t = q2 * cf * dmag, l = q1 * cs;
    const Real qe = rho * (t + kmath::sqrt(t * t + l * l)) * dmag;
    const Real sxl = 0.5 * (q.x[k] + q.x[kp]) - zx, syl = 0.5 * (q.y[k] + q.y[kp]) - zy;
    const Real slen = kmath::sqrt(sxl * sxl + syl * syl);
    const Real f = qe * slen / dmag;
    fx[k] += f * du;
    fy[k] += f * dv;
    fx[kp] -= f * du;
    fy[kp] -= f * dv;
    qmax = qe > qmax ? qe : qmax;
  }
  out.q = qmax;
  out.du = q1 * cs + 2.0 * q2 * dumax;
  return out;
}

}  // namespace crush
