// crush: planar quad geometry as pure device functions (no Views): zone area, its gradient with
// respect to the node positions, the four corner (sub-zone) areas of the median mesh and their
// gradients, and the characteristic length used by the time-step control.
// Corner k of a quad is the quadrilateral (x_k, edge-midpoint(k,k+1), zone centre,
// edge-midpoint(k-1,k)); the zone centre is the node average. Degenerate quads are allowed.
// Each function is a template on the value type T (Real, or a host SIMD pack of zones; see
// simd.hpp); calls with a Quad deduce T = Real.
#pragma once
#include "core/simd.hpp"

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
// The minimum is taken over the signed squares l |l| = 4 a |4 a| / len^2 (monotone in l, so a
// tangled zone's negative side still gives its negative length) and one root is drawn, not four.
template <class T>
KOKKOS_INLINE_FUNCTION T quad_char_length(const QuadT<T>& q) {
  const T zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const T zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  constexpr Real kNone = 1.0e300;  // no edge of non-zero length
  T m = fill<T>(kNone);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3;
    const T ex = q.x[kp] - q.x[k], ey = q.y[kp] - q.y[k];
    const T len2 = ex * ex + ey * ey;
    const T a4 = 2.0 * cross2<T>(ex, ey, zx - q.x[k], zy - q.y[k]);  // 4 * side area
    const T l2 = a4 * vabs(a4) / len2;
    m = choose(mand(len2 > 0.0, l2 < m), l2, m);
  }
  const T r = vsqrt(vabs(m));
  return choose(m < kNone, choose(m < 0.0, -r, r), kNone);
}

// ---- axisymmetric (RZ) volumes: x is z along the axis, y is r >= 0 ----
// Volume per radian of the solid swept by a polygon turned about the axis: its first moment
// int r dA = 1/6 sum_k (x_k y_k+1 - x_k+1 y_k)(y_k + y_k+1) (no division anywhere).
template <class T>
KOKKOS_INLINE_FUNCTION T rz_moment4(const T x[4], const T y[4]) {
  T s = fill<T>(0.0);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3;
    s += cross2<T>(x[k], y[k], x[kp], y[kp]) * (y[k] + y[kp]);
  }
  return (1.0 / 6.0) * s;
}
template <class T>
KOKKOS_INLINE_FUNCTION T quad_rz_volume(const QuadT<T>& q) {
  return rz_moment4(q.x, q.y);
}
// dV/dx_k, dV/dy_k of the volume per radian (for the volume rate dV/dt = sum gV . u).
template <class T>
KOKKOS_INLINE_FUNCTION void quad_rz_volume_gradient(const QuadT<T>& q, T gx[4], T gy[4]) {
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    const T ck = cross2<T>(q.x[k], q.y[k], q.x[kp], q.y[kp]);
    const T cm = cross2<T>(q.x[km], q.y[km], q.x[k], q.y[k]);
    gx[k] = (1.0 / 6.0) * (q.y[kp] * (q.y[k] + q.y[kp]) - q.y[km] * (q.y[km] + q.y[k]));
    gy[k] = (1.0 / 6.0) * (q.x[km] * (q.y[km] + q.y[k]) - q.x[kp] * (q.y[k] + q.y[kp]) + ck + cm);
  }
}
// The four corner volumes per radian (corner k: x_k, midpoint(k, k+1), zone centre,
// midpoint(k-1, k)); they add up to the zone's volume.
template <class T>
KOKKOS_INLINE_FUNCTION void rz_corner_volumes(const QuadT<T>& q, T c[4]) {
  const T zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]);
  const T zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    const T px[4] = {q.x[k], 0.5 * (q.x[k] + q.x[kp]), zx, 0.5 * (q.x[km] + q.x[k])};
    const T py[4] = {q.y[k], 0.5 * (q.y[k] + q.y[kp]), zy, 0.5 * (q.y[km] + q.y[k])};
    c[k] = rz_moment4(px, py);
  }
}

// ---- the geometry policy ----
// What the cycle's kernels call for a zone's volume (its density is mass / volume), its corner
// volumes (the corner masses and the sub-zonal densities) and the gradient that the stress pushes
// nodes along.
//  planar: per unit depth; volumes are the areas above, the force gradient is dA/dx.
//  rz:     per radian; volumes are the first moments int r dA. Momentum is area-weighted
//          (Wilkins; PENNANT's choice): the force gradient is still dA/dx, plus the hoop terms of
//          the deviator, and a node off the axis accelerates by that planar force times its radius
//          over its true mass (m_A = m_V / r, the area mass of the continuum), a node on the axis
//          over its area mass sum_c rho_z A_c. Planar flow along the axis and spherical flow on an
//          equiangular polar mesh are then kept exactly. The zone work of a node's force is
//          weighted by its radius (0 on the axis, which carries no mass: node_mass 0 there), so the
//          total energy (true masses) closes to round-off (docs/models.md "RZ geometry", where the
//          control-volume alternative and its failures are measured).
enum GeometryKind : int { kPlanar = 0, kRz = 1 };
template <int G>
struct Geometry;
template <>
struct Geometry<kPlanar> {
  static constexpr int kind = kPlanar;
  template <class T>
  KOKKOS_INLINE_FUNCTION static T zone_volume(const QuadT<T>& q) {
    return quad_area(q);
  }
  template <class T>
  KOKKOS_INLINE_FUNCTION static void corner_volumes(const QuadT<T>& q, T c[4]) {
    corner_areas(q, c);
  }
  template <class T>
  KOKKOS_INLINE_FUNCTION static void force_gradient(const QuadT<T>& q, T gx[4], T gy[4]) {
    quad_area_gradient(q, gx, gy);
  }
};
template <>
struct Geometry<kRz> {
  static constexpr int kind = kRz;
  template <class T>
  KOKKOS_INLINE_FUNCTION static T zone_volume(const QuadT<T>& q) {
    return quad_rz_volume(q);
  }
  template <class T>
  KOKKOS_INLINE_FUNCTION static void corner_volumes(const QuadT<T>& q, T c[4]) {
    rz_corner_volumes(q, c);
  }
  // area-weighted momentum: the stress acts through the planar area gradient
  template <class T>
  KOKKOS_INLINE_FUNCTION static void force_gradient(const QuadT<T>& q, T gx[4], T gy[4]) {
    quad_area_gradient(q, gx, gy);
  }
};
// The planar policy (host setup code and tests that are planar only).
using Geo = Geometry<kPlanar>;

}  // namespace crush
