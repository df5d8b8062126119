// A one-dimensional staggered Lagrangian code (planar, cylindrical or spherical: geom 0, 1, 2) for
// an ideal gas with the artificial viscosity of LANL PENNANT's form on the zone's velocity jump,
// q = rho (q2 cf |du| + sqrt((q2 cf du)^2 + (q1 c)^2)) |du| where du < 0, cf = (q_gamma + 1) / 4,
// half-step predictor for the forces and a compatible energy update (work of the same forces).
// Independent of crush (its own mesh, update and time step): the reference that says what a shock
// viscosity of this class does on a given radial zoning of a 1D problem (Noh: the post-shock
// density deficit that the smeared shock leaves in converging geometry).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace crush_test {

struct Lagrange1D {
  std::vector<double> rc, rho, e;  // zone centres, densities, specific energies at the end
  std::vector<double> rn;          // node radii at the end
};

// A uniform gas ball (rho0, e0) on [0, 1] with nr zones and initial node velocity u(r) = u_of(r),
// the outer node either free (the pressure outside is 0) or held at its initial velocity.
template <class U>
inline Lagrange1D lagrange_1d(int geom, int nr, double t_end, double rho0, double e0, const U& u_of, bool free_outer,
                              double gamma = 5.0 / 3.0, double q1 = 0.1, double q2 = 1.0,
                              double q_gamma = 5.0 / 3.0, double cfl = 0.5) {
  const double cf = 0.25 * (q_gamma + 1.0);
  auto vol = [&](double r) { return std::pow(r, geom + 1) / (geom + 1); };
  std::vector<double> r(nr + 1), u(nr + 1), m(nr), e(nr, e0), mn(nr + 1, 0.0);
  for (int i = 0; i <= nr; ++i) r[i] = double(i) / nr, u[i] = u_of(r[i]);
  u[0] = 0.0;
  for (int i = 0; i < nr; ++i) {
    m[i] = rho0 * (vol(r[i + 1]) - vol(r[i]));
    mn[i] += 0.5 * m[i], mn[i + 1] += 0.5 * m[i];
  }
  std::vector<double> rh(nr + 1), P(nr), un(nr + 1), ub(nr + 1);
  double t = 0.0, dt = 1e-4;
  while (t < t_end - 1e-14) {
    double dtc = 1e300;
    for (int i = 0; i < nr; ++i) {
      const double V = vol(r[i + 1]) - vol(r[i]), rho = m[i] / V, p = (gamma - 1) * rho * e[i];
      const double c = std::sqrt(gamma * std::max(p, 0.0) / rho), du = std::fabs(u[i + 1] - u[i]);
      dtc = std::min(dtc, cfl * (r[i + 1] - r[i]) / std::max(c + q1 * c + 2 * q2 * du, 1e-30));
    }
    dt = std::min({dtc, 1.2 * dt, t_end - t});
    for (int i = 0; i <= nr; ++i) rh[i] = r[i] + 0.5 * dt * u[i];
    for (int i = 0; i < nr; ++i) {
      const double V = vol(r[i + 1]) - vol(r[i]), Vh = vol(rh[i + 1]) - vol(rh[i]);
      const double p = (gamma - 1) * m[i] / V * e[i];
      const double eh = e[i] - p * (Vh - V) / m[i], rhoh = m[i] / Vh, ph = (gamma - 1) * rhoh * eh;
      const double ch = std::sqrt(gamma * std::max(ph, 0.0) / rhoh), du = u[i + 1] - u[i];
      const double tq = q2 * cf * std::fabs(du);
      const double q = du < 0 ? rhoh * (tq + std::sqrt(tq * tq + q1 * q1 * ch * ch)) * std::fabs(du) : 0.0;
      P[i] = ph + q;
    }
    un = u;
    for (int i = 1; i < nr; ++i) un[i] = u[i] + dt * std::pow(rh[i], geom) * (P[i - 1] - P[i]) / mn[i];
    if (free_outer) un[nr] = u[nr] + dt * std::pow(rh[nr], geom) * P[nr - 1] / mn[nr];
    for (int i = 0; i <= nr; ++i) ub[i] = 0.5 * (u[i] + un[i]);
    for (int i = 0; i < nr; ++i)
      e[i] -= P[i] * (std::pow(rh[i + 1], geom) * ub[i + 1] - std::pow(rh[i], geom) * ub[i]) * dt / m[i];
    for (int i = 0; i <= nr; ++i) r[i] += dt * ub[i];
    u = un;
    t += dt;
  }
  Lagrange1D out;
  out.rn = r;
  for (int i = 0; i < nr; ++i) {
    out.rc.push_back(0.5 * (r[i] + r[i + 1]));
    out.rho.push_back(m[i] / (vol(r[i + 1]) - vol(r[i])));
    out.e.push_back(e[i]);
  }
  return out;
}

// Noh's problem: rho 1, e 0, u = -u0 toward r = 0 on [0, 1] with nr zones; inflow held at r = 1.
inline Lagrange1D noh_1d(int geom, int nr, double t_end, double gamma = 5.0 / 3.0, double q1 = 0.1,
                         double q2 = 1.0, double q_gamma = 5.0 / 3.0, double cfl = 0.5, double u0 = 1.0) {
  return lagrange_1d(geom, nr, t_end, 1.0, 0.0, [u0](double) { return -u0; }, false, gamma, q1, q2, q_gamma, cfl);
}

// Linear interpolation of a profile (rc increasing) at x.
inline double profile_at(const std::vector<double>& xs, const std::vector<double>& fs, double x) {
  if (x <= xs.front()) return fs.front();
  for (size_t i = 1; i < xs.size(); ++i)
    if (xs[i] >= x) return fs[i - 1] + (fs[i] - fs[i - 1]) * (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return fs.back();
}

}  // namespace crush_test
