// crush: planar quad geometry as pure device functions (no Views): zone area, its gradient with
// respect to the node positions, the four corner (sub-zone) areas of the median mesh and their
// gradients, and the characteristic length used by the time-step control.
// Corner k of a quad is the quadrilateral (x_k, edge-midpoint(k,k+1), zone centre,
// edge-midpoint(k-1,k)); the zone centre is the node average. Degenerate quads are allowed.
// Each function is a template on the value type T (Real, or a host SIMD pack of zones; see
// simd.hpp); calls with a Quad deduce T = Real.
#pragma once
#include "simd.hpp"

namespace crush {

template <class T>
struct QuadT {
  T x[4], y[4];
};
using Quad = QuadT<Real>;

template <class T>
KOKKOS_INLINE_FUNCTION T cross2(T ax, T ay, T bx, T by) {
  return ax * by - ay * bx;
}

// Zone area (planar, per unit depth): 0.5 * (x2 - x0) x (x3 - x1).
template <class T>
KOKKOS_INLINE_FUNCTION T quad_area(const QuadT<T>& q) {
  return 0.5 * cross2<T>(q.x[2] - q.x[0], q.y[2] - q.y[0], q.x[3] - q.x[1], q.y[3] - q.y[1]);
}

// dA/dx_k, dA/dy_k: the area-weighted outward normal that pressure pushes node k along.
template <class T>
KOKKOS_INLINE_FUNCTION void quad_area_gradient(const QuadT<T>& q, T gx[4], T gy[4]) {
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    gx[k] = 0.5 * (q.y[kp] - q.y[km]);
    gy[k] = 0.5 * (q.x[km] - q.x[kp]);
  }
}

// Corner k area: 0.5 * (zc - x_k) x (0.5 (x_{k-1} - x_{k+1})). The four add up to the zone area.
template <class T>
KOKKOS_INLINE_FUNCTION void corner_areas(const QuadT<T>& q, T ac[4]) {
  const T zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const T zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    ac[k] = 0.25 * cross2<T>(zx - q.x[k], zy - q.y[k], q.x[km] - q.x[kp], q.y[km] - q.y[kp]);
  }
}

// Force on the 4 nodes from sub-zonal pressure differences dp[c] acting on the corner areas:
// f_j = sum_c dp_c dA_c/dx_j. Adds into fx, fy.
template <class T>
KOKKOS_INLINE_FUNCTION void add_corner_pressure_forces(const QuadT<T>& q, const T dp[4], T fx[4], T fy[4]) {
  const T zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const T zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    // A_k = 0.5 a x b, a = zc - x_k, b = 0.5 (x_{k-1} - x_{k+1})
    const T ax = zx - q.x[k], ay = zy - q.y[k];
    const T bx = 0.5 * (q.x[km] - q.x[kp]), by = 0.5 * (q.y[km] - q.y[kp]);
    const T d = dp[k];
    // dA/da = 0.5 (b.y, -b.x); da/dx_j = (1/4 - delta_jk)
    const T gax = 0.5 * by * d, gay = -0.5 * bx * d;
    for (int j = 0; j < 4; ++j) {
      fx[j] += 0.25 * gax;
      fy[j] += 0.25 * gay;
    }
    fx[k] -= gax;
    fy[k] -= gay;
    // dA/db = 0.5 (-a.y, a.x); db/dx_{k-1} = +1/2, db/dx_{k+1} = -1/2
    const T gbx = -0.25 * ay * d, gby = 0.25 * ax * d;
    fx[km] += gbx;
    fy[km] += gby;
    fx[kp] -= gbx;
    fy[kp] -= gby;
  }
}

// Characteristic length: min over the 4 sides (triangles zone-centre, x_k, x_{k+1}) of
// 4 * side area / edge length (= the edge spacing for a square). Zero-length edges are skipped.
// Where every side area is >= 0 (any zone that is not tangled) the minimum is taken over the
// squares 16 a^2 / len^2 and one root is drawn, instead of one per side.
template <class T>
KOKKOS_INLINE_FUNCTION T quad_char_length(const QuadT<T>& q) {
  const T zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const T zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  T len2[4], area[4];
  auto tangled = fill_mask<T>(false);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3;
    const T ex = q.x[kp] - q.x[k], ey = q.y[kp] - q.y[k];
    len2[k] = ex * ex + ey * ey;
    area[k] = 0.5 * cross2<T>(ex, ey, zx - q.x[k], zy - q.y[k]);
    tangled = mor(tangled, mand(len2[k] > 0.0, area[k] < 0.0));
  }
  T dl2 = fill<T>(1.0e300);
  auto any = fill_mask<T>(false);
  for (int k = 0; k < 4; ++k) {
    const T a4 = 4.0 * area[k];
    const T l2 = a4 * a4 / len2[k];
    const auto use = mand(len2[k] > 0.0, mor(mnot(any), l2 < dl2));
    dl2 = choose(use, l2, dl2);
    any = mor(any, len2[k] > 0.0);
  }
  T dl = choose(any, vsqrt(dl2), 1.0e300);
  if (any_of(tangled)) {  // a negative side area gives a negative length: side by side (per lane)
    T dt = fill<T>(1.0e300);
    for (int k = 0; k < 4; ++k) {
      const T len = vsqrt(len2[k]);
      const T l = 4.0 * area[k] / len;
      dt = choose(mand(mnot(len <= 0.0), l < dt), l, dt);  // a zero-length edge is skipped
    }
    dl = choose(tangled, dt, dl);
  }
  return dl;
}

}  // namespace crush
