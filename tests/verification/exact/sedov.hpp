// Sedov-Taylor similarity solution (planar nu=1, cylindrical nu=2, spherical nu=3) for a strong
// blast into an ideal gas at rest with zero pressure. Integrates the similarity ODEs from the
// shock inward (RK4) and returns alpha in E = alpha rho0 R^(nu+2) / t^2. Independent of crush.
#pragma once
#include <Eigen/Dense>
#include <cmath>

namespace crush_test {

inline double sedov_alpha(double gamma, int nu, int steps = 200000) {
  const double d = 2.0 / (nu + 2), lam = (1 - d) / d;
  auto rhs = [&](double x, const Eigen::Vector3d& y) {
    const double G = y(0), U = y(1), P = y(2), w = U - x;
    Eigen::Matrix3d A;
    A << w, G, 0, 0, w, 1 / G, -gamma * w / G, 0, w / P;
    Eigen::Vector3d b(-(nu - 1) * U * G / x, lam * U, 2 * lam);
    return Eigen::Vector3d(A.partialPivLu().solve(b));
  };
  Eigen::Vector3d y((gamma + 1) / (gamma - 1), 2 / (gamma + 1), 2 / (gamma + 1));
  const double x_end = 1e-5, h = -(1.0 - x_end) / steps;
  const double geo = nu == 1 ? 2.0 : (nu == 2 ? 2 * M_PI : 4 * M_PI);
  auto integrand = [&](double x, const Eigen::Vector3d& v) {
    return geo * std::pow(x, nu - 1) * (0.5 * v(0) * v(1) * v(1) + v(2) / (gamma - 1));
  };
  double x = 1.0, I = 0.0, f0 = integrand(x, y);
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector3d k1 = rhs(x, y), k2 = rhs(x + h / 2, y + h / 2 * k1), k3 = rhs(x + h / 2, y + h / 2 * k2),
                          k4 = rhs(x + h, y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    x += h;
    const double f1 = integrand(x, y);
    I += -h * 0.5 * (f0 + f1);
    f0 = f1;
  }
  return d * d * I;
}

}  // namespace crush_test
