// Artificial viscosity kernels: no force without compression, momentum conserving, dissipative,
// and of the right size for a 1D compression.
#include <gtest/gtest.h>

#include "viscosity.hpp"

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
