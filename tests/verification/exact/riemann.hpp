// Exact solution of the Riemann problem for an ideal gas (Toro, "Riemann Solvers and Numerical
// Methods for Fluid Dynamics", ch. 4): an independent reference for the Sod test.
#pragma once
#include <cmath>

namespace crush_test {

struct GasState { double rho, u, p; };

class ExactRiemann {
 public:
  ExactRiemann(GasState L, GasState R, double gamma) : L_(L), R_(R), g_(gamma) { solve(); }
  double p_star() const { return ps_; }
  double u_star() const { return us_; }
  // state at similarity coordinate s = (x - x0) / t
  GasState sample(double s) const {
    const double g = g_;
    if (s <= us_) {  // left of contact
      const double cl = std::sqrt(g * L_.p / L_.rho);
      if (ps_ > L_.p) {  // left shock
        const double sl = L_.u - cl * std::sqrt((g + 1) / (2 * g) * ps_ / L_.p + (g - 1) / (2 * g));
        if (s <= sl) return L_;
        const double r = L_.rho * ((ps_ / L_.p + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * ps_ / L_.p + 1));
        return {r, us_, ps_};
      }
      const double csl = cl * std::pow(ps_ / L_.p, (g - 1) / (2 * g));
      const double shl = L_.u - cl, stl = us_ - csl;
      if (s <= shl) return L_;
      if (s >= stl) return {L_.rho * std::pow(ps_ / L_.p, 1 / g), us_, ps_};
      const double c = 2 / (g + 1) * (cl + (g - 1) / 2 * (L_.u - s));
      const double u = 2 / (g + 1) * (cl + (g - 1) / 2 * L_.u + s);
      const double r = L_.rho * std::pow(c / cl, 2 / (g - 1));
      return {r, u, L_.p * std::pow(c / cl, 2 * g / (g - 1))};
    }
    const double cr = std::sqrt(g * R_.p / R_.rho);
    if (ps_ > R_.p) {  // right shock
      const double sr = R_.u + cr * std::sqrt((g + 1) / (2 * g) * ps_ / R_.p + (g - 1) / (2 * g));
      if (s >= sr) return R_;
      const double r = R_.rho * ((ps_ / R_.p + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * ps_ / R_.p + 1));
      return {r, us_, ps_};
    }
    const double csr = cr * std::pow(ps_ / R_.p, (g - 1) / (2 * g));
    const double shr = R_.u + cr, str = us_ + csr;
    if (s >= shr) return R_;
    if (s <= str) return {R_.rho * std::pow(ps_ / R_.p, 1 / g), us_, ps_};
    const double c = 2 / (g + 1) * (cr - (g - 1) / 2 * (R_.u - s));
    const double u = 2 / (g + 1) * (-cr + (g - 1) / 2 * R_.u + s);
    const double r = R_.rho * std::pow(c / cr, 2 / (g - 1));
    return {r, u, R_.p * std::pow(c / cr, 2 * g / (g - 1))};
  }

 private:
  double f(double p, const GasState& K, double& df) const {
    const double g = g_, c = std::sqrt(g * K.p / K.rho);
    if (p > K.p) {
      const double A = 2 / ((g + 1) * K.rho), B = (g - 1) / (g + 1) * K.p;
      const double q = std::sqrt(A / (p + B));
      df = q * (1 - (p - K.p) / (2 * (B + p)));
      return (p - K.p) * q;
    }
    df = 1 / (K.rho * c) * std::pow(p / K.p, -(g + 1) / (2 * g));
    return 2 * c / (g - 1) * (std::pow(p / K.p, (g - 1) / (2 * g)) - 1);
  }
  void solve() {
    double p = 0.5 * (L_.p + R_.p);
    for (int i = 0; i < 100; ++i) {
      double dl, dr;
      const double F = f(p, L_, dl) + f(p, R_, dr) + (R_.u - L_.u);
      const double pn = std::max(1e-12, p - F / (dl + dr));
      if (std::fabs(pn - p) < 1e-15 * p) {
        p = pn;
        break;
      }
      p = pn;
    }
    double dl, dr;
    ps_ = p;
    us_ = 0.5 * (L_.u + R_.u) + 0.5 * (f(p, R_, dr) - f(p, L_, dl));
  }
  GasState L_, R_;
  double g_, ps_ = 0, us_ = 0;
};

}  // namespace crush_test
