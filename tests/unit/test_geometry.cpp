// Geometry kernels: areas, gradients (against finite differences), corner areas, lengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mesh/geometry.hpp"

using namespace crush;

namespace {
Quad random_quad(std::mt19937& g) {
  std::uniform_real_distribution<double> d(-0.2, 0.2);
  const double bx[4] = {0, 1, 1, 0}, by[4] = {0, 0, 1, 1};
  Quad q;
  for (int k = 0; k < 4; ++k) q.x[k] = bx[k] + d(g), q.y[k] = by[k] + d(g);
  return q;
}
double shoelace(const Quad& q) {
  double a = 0;
  for (int k = 0; k < 4; ++k) a += q.x[k] * q.y[(k + 1) % 4] - q.x[(k + 1) % 4] * q.y[k];
  return 0.5 * a;
}
}  // namespace

TEST(Geometry, AreaMatchesShoelace) {
  std::mt19937 g(1);
  for (int i = 0; i < 50; ++i) {
    const Quad q = random_quad(g);
    EXPECT_NEAR(quad_area(q), shoelace(q), 1e-14);
  }
  Quad sq{{0, 2, 2, 0}, {0, 0, 3, 3}};
  EXPECT_DOUBLE_EQ(quad_area(sq), 6.0);
}

TEST(Geometry, AreaGradientMatchesFiniteDifference) {
  std::mt19937 g(2);
  const double h = 1e-6;
  for (int i = 0; i < 20; ++i) {
    Quad q = random_quad(g);
    double gx[4], gy[4];
    quad_area_gradient(q, gx, gy);
    for (int k = 0; k < 4; ++k) {
      Quad a = q, b = q;
      a.x[k] += h, b.x[k] -= h;
      EXPECT_NEAR(gx[k], (quad_area(a) - quad_area(b)) / (2 * h), 1e-9);
      a = q, b = q;
      a.y[k] += h, b.y[k] -= h;
      EXPECT_NEAR(gy[k], (quad_area(a) - quad_area(b)) / (2 * h), 1e-9);
    }
  }
}

TEST(Geometry, CornerAreasPartitionTheZone) {
  std::mt19937 g(3);
  for (int i = 0; i < 50; ++i) {
    const Quad q = random_quad(g);
    double ac[4];
    corner_areas(q, ac);
    EXPECT_NEAR(ac[0] + ac[1] + ac[2] + ac[3], quad_area(q), 1e-14);
    for (double a : ac) EXPECT_GT(a, 0.0);
  }
  Quad sq{{0, 1, 1, 0}, {0, 0, 1, 1}};
  double ac[4];
  corner_areas(sq, ac);
  for (double a : ac) EXPECT_DOUBLE_EQ(a, 0.25);
}

TEST(Geometry, CornerPressureForcesAreAreaGradients) {
  // f_j = sum_c dp_c dA_c/dx_j, checked against finite differences of sum_c dp_c A_c
  std::mt19937 g(4);
  const double h = 1e-6;
  for (int i = 0; i < 20; ++i) {
    Quad q = random_quad(g);
    const double dp[4] = {0.3, -1.2, 0.7, 2.1};
    double fx[4] = {0, 0, 0, 0}, fy[4] = {0, 0, 0, 0};
    add_corner_pressure_forces(q, dp, fx, fy);
    auto W = [&](const Quad& qq) {
      double ac[4];
      corner_areas(qq, ac);
      return dp[0] * ac[0] + dp[1] * ac[1] + dp[2] * ac[2] + dp[3] * ac[3];
    };
    for (int k = 0; k < 4; ++k) {
      Quad a = q, b = q;
      a.x[k] += h, b.x[k] -= h;
      EXPECT_NEAR(fx[k], (W(a) - W(b)) / (2 * h), 1e-8);
      a = q, b = q;
      a.y[k] += h, b.y[k] -= h;
      EXPECT_NEAR(fy[k], (W(a) - W(b)) / (2 * h), 1e-8);
    }
  }
}

TEST(Geometry, UniformSubzonalPressureActsLikeZonePressure) {
  std::mt19937 g(5);
  Quad q = random_quad(g);
  const double dp[4] = {1.5, 1.5, 1.5, 1.5};
  double fx[4] = {0, 0, 0, 0}, fy[4] = {0, 0, 0, 0}, gx[4], gy[4];
  add_corner_pressure_forces(q, dp, fx, fy);
  quad_area_gradient(q, gx, gy);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(fx[k], 1.5 * gx[k], 1e-14);
    EXPECT_NEAR(fy[k], 1.5 * gy[k], 1e-14);
  }
}

TEST(Geometry, CharacteristicLength) {
  Quad sq{{0, 0.1, 0.1, 0}, {0, 0, 0.1, 0.1}};
  EXPECT_NEAR(quad_char_length(sq), 0.1, 1e-15);
  Quad strip{{0, 0.01, 0.01, 0}, {0, 0, 1, 1}};
  EXPECT_NEAR(quad_char_length(strip), 0.01, 1e-15);
  // degenerate quad (a triangle with a repeated node): the zero-length edge is skipped
  Quad tri{{0, 1, 0, 0}, {0, 0, 1, 0}};
  EXPECT_GT(quad_char_length(tri), 0.0);
  EXPECT_LT(quad_char_length(tri), 1.0);
  // the definition side by side, min_k 4 A_k / |e_k|, against the kernel (which takes the minimum
  // over signed squares and one root)
  auto by_sides = [](const Quad& q) {
    const double zx = 0.25 * (q.x[0] + q.x[1] + q.x[2] + q.x[3]), zy = 0.25 * (q.y[0] + q.y[1] + q.y[2] + q.y[3]);
    double dl = 1e300;
    for (int k = 0; k < 4; ++k) {
      const int kp = (k + 1) & 3;
      const double ex = q.x[kp] - q.x[k], ey = q.y[kp] - q.y[k], len = std::sqrt(ex * ex + ey * ey);
      const double a = 0.5 * (ex * (zy - q.y[k]) - ey * (zx - q.x[k]));
      if (len > 0.0) dl = std::min(dl, 4.0 * a / len);
    }
    return dl;
  };
  std::mt19937 g(5);
  for (int t = 0; t < 200; ++t) {
    const Quad q = random_quad(g);
    EXPECT_NEAR(quad_char_length(q), by_sides(q), 4e-16 * by_sides(q));
  }
  EXPECT_NEAR(quad_char_length(tri), by_sides(tri), 4e-16);
  // a dart (node 2 pulled inside): its side triangle (centre, x1, x2) has negative area, and so
  // has the length, as the definition gives it
  Quad dart{{0, 1, 0.3, 0}, {0, 0, 0.3, 1}};
  EXPECT_LT(by_sides(dart), 0.0);
  EXPECT_NEAR(quad_char_length(dart), by_sides(dart), 4e-16 * std::fabs(by_sides(dart)));
}
