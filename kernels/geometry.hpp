// crush: planar quad geometry as pure device functions (no Views): zone area, its gradient with
// respect to the node positions, the four corner (sub-zone) areas of the median mesh and their
// gradients, and the characteristic length used by the time-step control.
// Corner k of a quad is the quadrilateral (x_k, edge-midpoint(k,k+1), zone centre,
// edge-midpoint(k-1,k)); the zone centre is the node average. Degenerate quads are allowed.
#pragma once
#include "types.hpp"

namespace crush {

struct Quad {
  Real x[4], y[4];
};

KOKKOS_INLINE_FUNCTION Real cross2(Real ax, Real ay, Real bx, Real by) { return ax * by - ay * bx; }

// Zone area (planar, per unit depth): 0.5 * (x2 - x0) x (x3 - x1).
KOKKOS_INLINE_FUNCTION Real quad_area(const Quad& q) {
  return 0.5 * cross2(q.x[2] - q.x[0], q.y[2] - q.y[0], q.x[3] - q.x[1], q.y[3] - q.y[1]);
}

// dA/dx_k, dA/dy_k: the area-weighted outward normal that pressure pushes node k along.
KOKKOS_INLINE_FUNCTION void quad_area_gradient(const Quad& q, Real gx[4], Real gy[4]) {
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    gx[k] = 0.5 * (q.y[kp] - q.y[km]);
    gy[k] = 0.5 * (q.x[km] - q.x[kp]);
  }
}

// Corner k area: 0.5 * (zc - x_k) x (0.5 (x_{k-1} - x_{k+1})). The four add up to the zone area.
KOKKOS_INLINE_FUNCTION void corner_areas(const Quad& q, Real ac[4]) {
  const Real zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const Real zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    ac[k] = 0.25 * cross2(zx - q.x[k], zy - q.y[k], q.x[km] - q.x[kp], q.y[km] - q.y[kp]);
  }
}

// Force on the 4 nodes from sub-zonal pressure differences dp[c] acting on the corner areas:
// f_j = sum_c dp_c dA_c/dx_j. Adds into fx, fy.
KOKKOS_INLINE_FUNCTION void add_corner_pressure_forces(const Quad& q, const Real dp[4], Real fx[4],
                                                       Real fy[4]) {
  const Real zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const Real zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    // A_k = 0.5 a x b, a = zc - x_k, b = 0.5 (x_{k-1} - x_{k+1})
    const Real ax = zx - q.x[k], ay = zy - q.y[k];
    const Real bx = 0.5 * (q.x[km] - q.x[kp]), by = 0.5 * (q.y[km] - q.y[kp]);
    const Real d = dp[k];
    // dA/da = 0.5 (b.y, -b.x); da/dx_j = (1/4 - delta_jk)
    const Real gax = 0.5 * by * d, gay = -0.5 * bx * d;
    for (int j = 0; j < 4; ++j) {
      fx[j] += 0.25 * gax;
      fy[j] += 0.25 * gay;
    }
    fx[k] -= gax;
    fy[k] -= gay;
    // dA/db = 0.5 (-a.y, a.x); db/dx_{k-1} = +1/2, db/dx_{k+1} = -1/2
    const Real gbx = -0.25 * ay * d, gby = 0.25 * ax * d;
    fx[km] += gbx;
    fy[km] += gby;
    fx[kp] -= gbx;
    fy[kp] -= gby;
  }
}

// Characteristic length: min over the 4 sides (triangles zone-centre, x_k, x_{k+1}) of
// 4 * side area / edge length (= the edge spacing for a square). Zero-length edges are skipped.
KOKKOS_INLINE_FUNCTION Real quad_char_length(const Quad& q) {
  const Real zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const Real zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  Real dl = 1.0e300;
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3;
    const Real ex = q.x[kp] - q.x[k], ey = q.y[kp] - q.y[k];
    const Real len = kmath::sqrt(ex * ex + ey * ey);
    if (len <= 0.0) continue;
    const Real area = 0.5 * cross2(ex, ey, zx - q.x[k], zy - q.y[k]);
    const Real l = 4.0 * area / len;
    dl = l < dl ? l : dl;
  }
  return dl;
}

}  // namespace crush
