// Artificial viscosity kernels: no force without compression, momentum conserving, dissipative,
// and of the right size for a 1D compression.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hydro/edge_limiter.hpp"
#include "hydro/viscosity.hpp"

using namespace crush;

namespace {
struct QCase {
  Quad q{{0, 1, 1, 0}, {0, 0, 1, 1}};
  double u[4] = {0, 0, 0, 0}, v[4] = {0, 0, 0, 0};
};
ViscosityOut apply(int kind, const QCase& c, double fx[4], double fy[4], double q1 = 0.1, double q2 = 1.0) {
  for (int k = 0; k < 4; ++k) fx[k] = fy[k] = 0;
  return kind == 0 ? tensor_viscosity(c.q, c.u, c.v, 1.0, 1.0, q1, q2, 5.0 / 3.0, fx, fy)
                   : edge_viscosity(c.q, c.u, c.v, 1.0, 1.0, q1, q2, 5.0 / 3.0, fx, fy);
}
}  // namespace

class Viscosity : public ::testing::TestWithParam<int> {};

TEST_P(Viscosity, NoForceForTranslationRotationOrExpansion) {
  double fx[4], fy[4];
  QCase t;  // translation
  for (int k = 0; k < 4; ++k) t.u[k] = 0.3, t.v[k] = -0.2;
  QCase r;  // rigid rotation about the centre
  QCase e;  // uniform expansion
  for (int k = 0; k < 4; ++k) {
    r.u[k] = -(r.q.y[k] - 0.5), r.v[k] = r.q.x[k] - 0.5;
    e.u[k] = r.q.x[k] - 0.5, e.v[k] = r.q.y[k] - 0.5;
  }
  for (const QCase* c : {&t, &r, &e}) {
    apply(GetParam(), *c, fx, fy);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(fx[k], 0.0, 1e-14);
      EXPECT_NEAR(fy[k], 0.0, 1e-14);
    }
  }
}

TEST_P(Viscosity, CompressionIsResistedConservativelyAndDissipatively) {
  QCase c;  // left nodes move right into the right ones
  c.u[0] = c.u[3] = 0.5;
  double fx[4], fy[4];
  const ViscosityOut o = apply(GetParam(), c, fx, fy);
  double sx = 0, sy = 0, work = 0;
  for (int k = 0; k < 4; ++k) sx += fx[k], sy += fy[k], work += fx[k] * c.u[k] + fy[k] * c.v[k];
  EXPECT_NEAR(sx, 0.0, 1e-14);  // momentum
  EXPECT_NEAR(sy, 0.0, 1e-14);
  EXPECT_LT(work, 0.0);         // the viscous force takes kinetic energy (it heats the zone)
  EXPECT_LT(fx[0], 0.0);        // it pushes the moving nodes back
  EXPECT_GT(o.q, 0.0);
  // 1D compression of a unit square by du = 0.5: the viscous pressure is
  // rho (q2 cf du + sqrt((q2 cf du)^2 + (q1 cs)^2)) du, cf = (gamma+1)/4
  const double cf = (5.0 / 3.0 + 1) / 4, t = cf * 0.5;
  const double qexact = (t + std::sqrt(t * t + 0.01)) * 0.5;
  EXPECT_NEAR(-fx[0] - fx[3], qexact, 0.02 * qexact);  // force on the unit face = q
  EXPECT_NEAR(o.du, 0.1 * 1.0 + 2.0 * 0.5, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(TensorAndEdge, Viscosity, ::testing::Values(0, 1));

// ---- the edge viscosity's limiter (edge_limiter.hpp) ----

TEST(EdgeLimiter, PsiOfSmoothShockAndBoundaryJumps) {
  // the same jump on both continuations (a uniform compression): psi 1, no viscosity
  EXPECT_DOUBLE_EQ(edge_psi(-1, 0, -1, 0, true, -1, 0, true), 1.0);
  // a shock: the jump is all on this edge, none beyond or before: psi 0, full viscosity
  EXPECT_DOUBLE_EQ(edge_psi(-1, 0, 0, 0, true, 0, 0, true), 0.0);
  // opposite signs (an extremum of the velocity): psi 0
  EXPECT_DOUBLE_EQ(edge_psi(-1, 0, 1, 0, true, 1, 0, true), 0.0);
  // a half-size jump on each side: min(0.5 (0.5 + 0.5), 1, 1, 1) = 0.5
  EXPECT_DOUBLE_EQ(edge_psi(-2, 0, -1, 0, true, -1, 0, true), 0.5);
  // a steepening ramp, 0.25 before and 1 beyond: min(0.625, 2, 0.5, 1) = 0.5
  EXPECT_DOUBLE_EQ(edge_psi(-1, 0, -1, 0, true, -0.25, 0, true), 0.5);
  // a boundary takes the other side's ratio; with neither side, full viscosity
  EXPECT_DOUBLE_EQ(edge_psi(-1, 0, -1, 0, true, 0, 0, false), 1.0);
  EXPECT_DOUBLE_EQ(edge_psi(-1, 0, 0, 0, false, 0, 0, false), 0.0);
  // only the component along the edge's jump counts; no jump at all: psi 0 (nothing to limit)
  EXPECT_DOUBLE_EQ(edge_psi(-1, 0, -1, 5, true, -1, -5, true), 1.0);
  EXPECT_DOUBLE_EQ(edge_psi(0, 0, -1, 0, true, -1, 0, true), 0.0);
}

TEST(EdgeLimiter, ContinuationsOnABlockMesh) {
  // 3 x 2 zones, nodes numbered row by row (4 per row): zone z = j * 3 + i has nodes
  // (n, n + 1, n + 5, n + 4) with n = j * 4 + i
  std::vector<int> zn;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      const int n = j * 4 + i;
      zn.insert(zn.end(), {n, n + 1, n + 5, n + 4});
    }
  const EdgeContinuation c = edge_continuations(6, zn);
  // the middle bottom zone (1): edge 0 (1 -> 2) continues beyond to 3 and before from 0
  EXPECT_EQ(c.beyond[4 * 1 + 0], 3);
  EXPECT_EQ(c.before[4 * 1 + 0], 0);
  // its edge 1 (2 -> 6) goes up: beyond node 6 there is zone 4's edge 6 -> 10; before node 2, none
  EXPECT_EQ(c.beyond[4 * 1 + 1], 10);
  EXPECT_EQ(c.before[4 * 1 + 1], -1);
  // the corner zone (0): edge 0 (0 -> 1) has nothing before node 0
  EXPECT_EQ(c.before[0], -1);
  EXPECT_EQ(c.beyond[0], 2);
  // a degenerate zone (a repeated node) has no continuation on its collapsed edge
  std::vector<int> tri = {0, 1, 2, 2};
  const EdgeContinuation t = edge_continuations(1, tri);
  EXPECT_EQ(t.beyond[2], -1);
  EXPECT_EQ(t.before[2], -1);
}

TEST(EdgeLimiter, ScalesTheEdgeViscosityByOneMinusPsi) {
  QCase c;  // compression along x: edges 0 and 2 compress
  for (int k = 0; k < 4; ++k) c.u[k] = -0.1 * c.q.x[k];
  double fx[4] = {0, 0, 0, 0}, fy[4] = {0, 0, 0, 0}, gx[4] = {0, 0, 0, 0}, gy[4] = {0, 0, 0, 0};
  edge_viscosity(c.q, c.u, c.v, 1.0, 1.0, 0.1, 1.0, 5.0 / 3.0, fx, fy);
  const double psi[4] = {0.25, 0.0, 1.0, 0.0};
  edge_viscosity(c.q, c.u, c.v, 1.0, 1.0, 0.1, 1.0, 5.0 / 3.0, gx, gy, psi);
  // edge 0 (nodes 0, 1) at 0.75 of its force, edge 2 (nodes 2, 3) switched off
  EXPECT_NEAR(gx[0], 0.75 * fx[0], 1e-15);
  EXPECT_NEAR(gx[1], 0.75 * fx[1], 1e-15);
  EXPECT_NEAR(gx[2], 0.0, 1e-15);
  EXPECT_NEAR(gx[3], 0.0, 1e-15);
  EXPECT_GT(std::fabs(fx[2]), 1e-6);
}

TEST(EdgeViscosity, AVanishingJumpGivesNoNaN) {
  // a jump of 1e-170 ahead of a wave: |du|^2 underflows to 0 while du . dx < 0 (the old division
  // by |du| gave 0/0 and stopped the sugar deck with edge viscosity at t = 0.35 us)
  QCase c;
  c.u[1] = c.u[2] = -1e-170;
  double fx[4] = {0, 0, 0, 0}, fy[4] = {0, 0, 0, 0};
  edge_viscosity(c.q, c.u, c.v, 1.0, 1.0, 0.1, 1.0, 5.0 / 3.0, fx, fy);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isfinite(fx[k]) && std::isfinite(fy[k])) << k;
}
