// Axisymmetric (rz) geometry: the volume kernels against closed forms and finite differences, the
// hoop rate and the four-component stress update, and rz runs against exact or planar answers:
// spherical Sedov (similarity solution integrated here), an axial shock tube far from the axis
// (must equal the planar run), a uniaxial-strain elastic-plastic piston on the axis (must agree
// with the planar run to the order of the zone size), total energy to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "verification/exact/lagrange1d.hpp"
#include "verification/exact/sedov.hpp"
#include "mesh/geometry.hpp"
#include "helpers.hpp"
#include "materials/strength.hpp"

using namespace crush;
using namespace crush_test;

namespace {
Quad random_rz_quad(std::mt19937& g, double r0) {
  std::uniform_real_distribution<double> d(-0.2, 0.2);
  const double bx[4] = {0, 1, 1, 0}, by[4] = {0, 0, 1, 1};
  Quad q;
  for (int k = 0; k < 4; ++k) q.x[k] = bx[k] + d(g), q.y[k] = r0 + by[k] + d(g);
  return q;
}
}  // namespace

TEST(RzGeometry, VolumeOfARectangleIsItsRevolvedVolumePerRadian) {
  // [x0, x1] x [r0, r1]: V = (x1 - x0) (r1^2 - r0^2) / 2; a triangle (repeated node) too
  Quad q{{0.5, 2.0, 2.0, 0.5}, {1.0, 1.0, 3.0, 3.0}};
  EXPECT_NEAR(quad_rz_volume(q), 1.5 * (9.0 - 1.0) / 2.0, 1e-14);
  Quad t{{0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}};  // right triangle on the axis: V = A * r_c = 0.5 / 3
  EXPECT_NEAR(quad_rz_volume(t), 0.5 / 3.0, 1e-15);
}

TEST(RzGeometry, CornerVolumesAddUpAndGradientMatchesFiniteDifferences) {
  std::mt19937 g(3);
  for (int i = 0; i < 40; ++i) {
    const Quad q = random_rz_quad(g, i % 2 ? 0.25 : 5.0);
    double c[4];
    rz_corner_volumes(q, c);
    const double v = quad_rz_volume(q);
    EXPECT_NEAR(c[0] + c[1] + c[2] + c[3], v, 1e-13 * v);
    for (int k = 0; k < 4; ++k) EXPECT_GT(c[k], 0.0);
    double gx[4], gy[4];
    quad_rz_volume_gradient(q, gx, gy);
    const double h = 1e-6;
    for (int k = 0; k < 4; ++k) {
      Quad a = q, b = q;
      a.x[k] += h, b.x[k] -= h;
      EXPECT_NEAR(gx[k], (quad_rz_volume(a) - quad_rz_volume(b)) / (2 * h), 1e-8);
      a = q, b = q;
      a.y[k] += h, b.y[k] -= h;
      EXPECT_NEAR(gy[k], (quad_rz_volume(a) - quad_rz_volume(b)) / (2 * h), 1e-8);
    }
  }
}

TEST(RzGeometry, HoopRateOfALinearFieldIsExact) {
  // v = a r (a radial stretch): u_r / r = a exactly; an axial motion u = b z has no hoop rate
  std::mt19937 g(5);
  for (int i = 0; i < 20; ++i) {
    const Quad q = random_rz_quad(g, 0.1 + i);
    double u[4], v[4];
    for (int k = 0; k < 4; ++k) u[k] = 0.3 * q.x[k] - 0.1, v[k] = 0.7 * q.y[k];
    EXPECT_NEAR(rz_hoop_rate(q, u, v), 0.7, 1e-12);
    for (int k = 0; k < 4; ++k) v[k] = 0.0;
    EXPECT_NEAR(rz_hoop_rate(q, u, v), 0.0, 1e-12);
  }
}

TEST(RzStrength, HoopComponentEvolvesFromItsOwnRateAndStaysTraceFree) {
  StrengthParams m;
  m.type = kYieldConstant, m.G = 0.1, m.y0 = 1.0;  // elastic here
  // a radial stretch at rate a: D_rr = D_tt = a, D_zz = 0 -> s_rr = s_tt = 2G a dt / 3, s_zz = -4G a dt / 3
  const double a = 1e-3, dt = 0.5;
  VelGrad gr{0.0, 0.0, 0.0, a};
  const ReturnResult r = strength_update_rz(m, DevStress{}, gr, a, dt, 0.0, 0.0);
  EXPECT_NEAR(r.s.yy, 2 * m.G * a * dt / 3, 1e-15);
  EXPECT_NEAR(r.s.zz, 2 * m.G * a * dt / 3, 1e-15);
  EXPECT_NEAR(r.s.xx, -4 * m.G * a * dt / 3, 1e-15);
  EXPECT_NEAR(r.s.xx + r.s.yy + r.s.zz, 0.0, 1e-18);
  // planar (plane strain) would have closed s_zz = -(s_xx + s_yy) with no hoop rate: different
  const ReturnResult p = strength_update(m, DevStress{}, gr, dt, 0.0, 0.0);
  EXPECT_GT(std::fabs(p.s.zz - r.s.zz), 1e-5);
  // the return acts on all four components: a large hoop-only rate yields to the von Mises surface
  m.y0 = 1e-4;
  const ReturnResult y = strength_update_rz(m, DevStress{}, VelGrad{0, 0, 0, 0}, 1.0, 1.0, 0.0, 0.0);
  EXPECT_EQ(y.plastic, 1);
  EXPECT_NEAR(von_mises(y.s), 1e-4, 1e-12);
}

TEST(RzVerification, SphericalSedovShockRadius) {
  const double alpha = sedov_alpha(1.4, 3);
  EXPECT_NEAR(alpha, 0.8511, 3e-4);  // the integrator itself, against Kamm & Timmes (2007)
  const RunOut r = run_deck("verification/sedov_spherical.yaml");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const double R = std::pow(1.0 / alpha, 0.2);  // E = 1 (whole sphere), rho = 1, t = 1
  std::vector<double> rad(r.zones.cx.size()), th(rad.size());
  for (size_t z = 0; z < rad.size(); ++z)
    rad[z] = std::hypot(r.zones.cx[z], r.zones.cy[z]), th[z] = std::atan2(r.zones.cy[z], r.zones.cx[z]);
  const double peak = *std::max_element(r.zones.rho.begin(), r.zones.rho.end());
  // the shock radius where the density falls through half the peak jump, over all zones and on
  // each of six 15-degree sectors from the axis to the plane z = 0 (the symmetry of the blast)
  const double lvl = 0.5 * (peak + 1.0);
  auto front = [&](double lo, double hi) {
    std::vector<double> x, f;
    for (size_t z = 0; z < rad.size(); ++z)
      if (th[z] >= lo && th[z] < hi) x.push_back(rad[z]), f.push_back(r.zones.rho[z]);
    std::vector<size_t> o(x.size());
    for (size_t i = 0; i < o.size(); ++i) o[i] = i;
    std::sort(o.begin(), o.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
    std::vector<double> xs, fs;
    for (size_t i : o) xs.push_back(x[i]), fs.push_back(f[i]);
    return falling_crossing(xs, fs, lvl);
  };
  const double rs = front(-1.0, 2.0);
  RecordProperty("shock_radius", std::to_string(rs) + " exact " + std::to_string(R));
  EXPECT_NEAR(rs, R, 0.01 * R);
  for (int s = 0; s < 6; ++s) {
    const double lo = s * M_PI / 12, hi = (s + 1) * M_PI / 12 + (s == 5 ? 1e-9 : 0.0);
    EXPECT_NEAR(front(lo, hi), R, 0.01 * R) << "sector " << s;
  }
  EXPECT_GT(peak, 4.0);  // strong-shock limit 6; 60 zones smear it
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(RzVerification, AxialShockTubeFarFromTheAxisEqualsPlanar) {
  // Sod along the axis in a strip at r = 10 cm: flow along z has no geometric source, so rz gives
  // the planar answer (the strip's radial extent 0.005 cm changes only the round-off)
  const RunOut p = run_deck("verification/sod.yaml");
  const RunOut r = run_deck("verification/sod.yaml", {"geometry=rz", "mesh.blocks.y0=10", "gauges.0.y=10.001",
                                                        "gauges.1.y=10.001"});
  ASSERT_EQ(p.result.exit_code, 0);
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  ASSERT_EQ(p.zones.rho.size(), r.zones.rho.size());
  for (size_t z = 0; z < p.zones.rho.size(); ++z) {
    EXPECT_NEAR(r.zones.rho[z], p.zones.rho[z], 1e-6) << z;
    EXPECT_NEAR(r.zones.p[z], p.zones.p[z], 1e-6) << z;
  }
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(RzVerification, UniaxialElasticPlasticPistonOnTheAxisAgreesWithPlanar) {
  // the two-wave elastic-plastic piston in a strip on the axis between a wall at r = h: uniaxial
  // strain (u_r = 0), where s_tt = s_rr and rz must give the planar two-wave structure
  // four zones across (one zone across: the rows next to the axis and to the wall are the whole mesh,
  // and their work weights are off by h / 4r: the plastic front lags 1.2 zones, L1 0.2%)
  const RunOut p = run_deck("verification/ep_piston.yaml", {"mesh.blocks.ny=4"});
  const RunOut r = run_deck("verification/ep_piston.yaml", {"geometry=rz", "mesh.blocks.ny=4"});
  ASSERT_EQ(p.result.exit_code, 0);
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  ASSERT_EQ(p.zones.u.size(), r.zones.u.size());
  double du = 0, dp = 0, su = 0, sp = 0;
  for (size_t z = 0; z < p.zones.u.size(); ++z) {
    du += std::fabs(r.zones.u[z] - p.zones.u[z]), su += std::fabs(p.zones.u[z]);
    dp += std::fabs(r.zones.p[z] - p.zones.p[z]), sp += std::fabs(p.zones.p[z]);
  }
  RecordProperty("L1_rel_u_p", std::to_string(du / su) + " " + std::to_string(dp / sp));
  EXPECT_LT(du / su, 0.002);
  EXPECT_LT(dp / sp, 0.002);
  // both fronts (the elastic precursor at 10% of the piston speed, the plastic wave at 50%) within
  // one zone (0.0025 cm) of the planar run's
  for (double lvl : {0.001, 0.005}) {
    const double xp = falling_crossing(p.zones.cx, p.zones.u, lvl), xr = falling_crossing(r.zones.cx, r.zones.u, lvl);
    EXPECT_GT(xp, 0.0);
    EXPECT_NEAR(xr, xp, 0.0025) << "front at u = " << lvl;
  }
  // the hoop stress equals the radial one in uniaxial strain: s_rr = s_tt = -s_zz / 2, except in
  // the few zones of the fronts, where the two nodes of a column move apart and the centroid radius
  // (so the hoop rate) moves with them
  int off = 0;
  for (size_t z = 0; z < r.zones.syy.size(); ++z) off += std::fabs(r.zones.syy[z] + 0.5 * r.zones.sxx[z]) > 2e-5;
  EXPECT_LT(off, static_cast<int>(r.zones.syy.size()) / 50);
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(RzCell, SugarCellOnTheAxisMatchesTheStripUntilTheEdgeReleaseArrives) {
  // the cylindrical cell deck, coarsened to 0.5 mm zones across the radius and run to 3.5 us: on
  // the axis the input wave is the planar strip's (same zone size along x) -- the cell's edges
  // are 14 mm and more away; near the wall (r = 18 mm) the Kel-F wall's faster wave has arrived
  const std::vector<std::string> coarse = {"mesh.blocks.ny=69", "time.end=3.5", "output.snapshot_times=[]"};
  const RunOut c = run_deck("sugar_continuum_rz.yaml", coarse);
  const RunOut s = run_deck("sugar_continuum.yaml",
                            {"mesh.blocks.height=0.01", "mesh.blocks.stack.flyer.nx=150", "mesh.blocks.stack.face.nx=50",
                             "mesh.blocks.stack.sugar.nx=40", "mesh.blocks.stack.backing.nx=100", "time.end=3.5",
                             "output.snapshot_times=[]"});
  ASSERT_EQ(c.result.exit_code, 0) << c.result.message;
  ASSERT_EQ(s.result.exit_code, 0) << s.result.message;
  EXPECT_LT(std::fabs(c.result.energy_rel_change), 1e-12);
  auto gauge = [](const RunOut& r, const std::string& name) {
    const auto it = std::find(r.gauge_names.begin(), r.gauge_names.end(), name);
    return static_cast<size_t>(it - r.gauge_names.begin());
  };
  const size_t ia = gauge(c, "input"), i18 = gauge(c, "input_r18"), is = gauge(s, "input");
  ASSERT_LT(ia, c.gauge_names.size());
  auto at = [](const RunOut& r, size_t g, double t) {
    const auto& T = r.gauges.t;
    const size_t j = std::lower_bound(T.begin(), T.end(), t) - T.begin();
    return r.gauges.u[g][std::min(j, T.size() - 1)];
  };
  for (double t : {3.0, 3.4}) {
    EXPECT_NEAR(at(c, ia, t), at(s, is, t), 0.02 * at(s, is, t)) << "axis, t = " << t;  // the strip's plateau
    EXPECT_GT(at(c, i18, 3.4), at(s, is, 3.4) * 1.0);  // next to the wall: the side loading has begun
  }
}

namespace {
// Spherical Noh's final zones by shells about the origin, and the rings of zones at one radius.
struct NohShells {
  const RunOut& r;
  std::vector<double> rad, th;
  explicit NohShells(const RunOut& run) : r(run) {
    for (size_t z = 0; z < r.zones.rho.size(); ++z)
      rad.push_back(std::hypot(r.zones.cx[z], r.zones.cy[z])), th.push_back(std::atan2(r.zones.cy[z], r.zones.cx[z]));
  }
  double shell(double r0, double halfwidth = 0.005) const {
    double s = 0;
    int n = 0;
    for (size_t z = 0; z < rad.size(); ++z)
      if (std::fabs(rad[z] - r0) < halfwidth) s += r.zones.rho[z], ++n;
    return n ? s / n : NAN;
  }
  // the ring of zones at the radius of the zone nearest r0 on the 45-degree ray: that zone's density,
  // the spread (max - min) / min of the ring's zones at angles above theta_min, and the density of
  // its zone on the axis ray (theta <= 0.06; NAN if none)
  struct Ring {
    double radius, mid, spread, axis;
  };
  Ring ring(double r0, double theta_min) const {
    size_t mid = 0;
    double best = 1e300;
    for (size_t z = 0; z < rad.size(); ++z)
      if (std::fabs(th[z] - M_PI / 4) < 0.03 && std::fabs(rad[z] - r0) < best) best = std::fabs(rad[z] - r0), mid = z;
    double lo = 1e300, hi = -1e300, axis = NAN;
    for (size_t z = 0; z < rad.size(); ++z) {
      if (std::fabs(rad[z] - rad[mid]) >= 2e-3 * rad[mid]) continue;
      if (th[z] > theta_min) lo = std::min(lo, r.zones.rho[z]), hi = std::max(hi, r.zones.rho[z]);
      if (th[z] <= 0.06) axis = r.zones.rho[z];
    }
    return {rad[mid], r.zones.rho[mid], (hi - lo) / lo, axis};
  }
  double ring_spread(double r0, double theta_min) const { return ring(r0, theta_min).spread; }
};
}  // namespace

TEST(RzVerification, SphericalNohLikePennant) {
  // PENNANT's own test/noh deck (rz, 30 x 100 pie, q1 0.1, q2 1.0, t 0.6), measured with PENNANT:
  // post-shock density 22 at the origin, 54 at half the shock radius, 55-58 just behind it.
  // crush (this mesh and coefficients): 22.8, 53.3, 55.5-56.2. Exact: 64 behind the shock at
  // r = t/3 = 0.2; (1 + t/r)^2 ahead of it.
  // (the tensor form and the default radius masses; the deck itself runs the edge form, below)
  const RunOut r = run_deck("verification/noh_spherical.yaml", {"hydro.viscosity=tensor", "hydro.rz_mass=radius"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const NohShells sh(r);
  const size_t nz = r.zones.rho.size();
  const std::vector<double>&rad = sh.rad, &th = sh.th;
  auto shell = [&](double r0, double halfwidth) { return sh.shell(r0, halfwidth); };
  const double rs = 0.2;
  RecordProperty("rho_origin_half_behind", std::to_string(shell(0.0, 0.005)) + " " + std::to_string(shell(0.1, 0.005)) +
                                               " " + std::to_string(shell(0.18, 0.005)));
  EXPECT_GT(shell(0.0, 0.005), 20.0);           // PENNANT 22 (wall heating)
  EXPECT_GT(shell(0.5 * rs, 0.005), 0.98 * 54);  // PENNANT 54
  for (double f : {0.8, 0.9}) EXPECT_GT(shell(f * rs, 0.005), 55.0) << f;  // PENNANT 55-58
  for (double f : {0.3, 0.5, 0.7, 0.9}) EXPECT_LT(shell(f * rs, 0.005), 64.0) << f;
  // ahead of the shock: the converging flow's exact compression (to the viscosity's pre-heating)
  for (double x : {0.3, 0.35}) EXPECT_NEAR(shell(x, 0.005), std::pow(1 + 0.6 / x, 2), 0.03 * std::pow(1 + 0.6 / x, 2)) << x;
  // the shock at r = t/3 (where rho falls through 40, halfway from 16 to 64, along the 45-degree
  // ray), ahead by what the density deficit behind it needs: 0.2 (64 / 55)^(1/3) = 0.21
  std::vector<double> x, f;
  for (size_t z = 0; z < nz; ++z)
    if (std::fabs(th[z] - M_PI / 4) < 0.03) x.push_back(rad[z]), f.push_back(r.zones.rho[z]);
  std::vector<size_t> o(x.size());
  for (size_t i = 0; i < o.size(); ++i) o[i] = i;
  std::sort(o.begin(), o.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
  std::vector<double> xs, fs;
  for (size_t i : o) xs.push_back(x[i]), fs.push_back(f[i]);
  const double front = falling_crossing(xs, fs, 40.0);
  RecordProperty("shock_radius", std::to_string(front));
  EXPECT_GT(front, rs);
  EXPECT_LT(front, 0.2 * std::cbrt(64.0 / 55.0) + 0.005);
  // spherical symmetry: the zones of one ring (the same radius on every ray) agree to 0.5% off the
  // axis from r = 0.06 on (area-weighted momentum keeps it on an equiangular mesh); the ray along
  // the axis, within 2%
  for (double r0 : {0.06, 0.1, 0.14, 0.18, 0.3}) {
    const NohShells::Ring g = sh.ring(r0, 0.06);
    EXPECT_LT(g.spread, 0.005) << "ring r = " << g.radius;
    if (!std::isnan(g.axis)) EXPECT_NEAR(g.axis, g.mid, 0.02 * g.mid) << "axis ray, r = " << g.radius;
  }
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}


TEST(RzVerification, SphericalNohDeficitIsTheOneDimensionalSchemes) {
  // What a viscosity of PENNANT's form (q1 0.1, q2 1.0) does on 100 radial zones of a 1D spherical
  // Noh problem, computed by an independent 1D Lagrangian code (exact/lagrange1d.hpp): the smeared
  // shock in converging flow leaves 47.8 / 51.7 / 53.4 / 54.8 at 0.3 / 0.5 / 0.7 / 0.9 of the shock
  // radius (exact 64), converging at first order (200 zones: 55.1 / 57.3 / 58.4 / 58.9). crush's rz
  // run on PENNANT's 30 x 100 pie must give the 1D answer (measured 1.0-1.9 above it): its deficit
  // is the viscosity's on that radial zoning, not the rz scheme's; a 2D rz error (a wrong hoop
  // weighting, a broken axis) would move it by far more.
  const double rs = 0.2;
  const Lagrange1D d100 = noh_1d(2, 100, 0.6), d200 = noh_1d(2, 200, 0.6), d400 = noh_1d(2, 400, 0.6);
  auto at = [](const Lagrange1D& d, double x) { return profile_at(d.rc, d.rho, x); };
  // the reference converges to Noh's exact 64 at first order: the deficit halves with dr
  for (double f : {0.5, 0.7, 0.9}) {
    const double e1 = 64 - at(d100, f * rs), e2 = 64 - at(d200, f * rs), e4 = 64 - at(d400, f * rs);
    EXPECT_NEAR(e1 / e2, 2.0, 0.5) << f;
    EXPECT_NEAR(e2 / e4, 2.0, 0.5) << f;
  }
  const RunOut r = run_deck("verification/noh_spherical.yaml", {"hydro.viscosity=tensor", "hydro.rz_mass=radius"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const NohShells s(r);
  std::string rec;
  for (double f : {0.3, 0.5, 0.7, 0.9}) {
    const double ref = at(d100, f * rs), got = s.shell(f * rs);
    rec += std::to_string(got) + "/" + std::to_string(ref) + " ";
    EXPECT_GT(got - ref, -1.0) << f;
    EXPECT_LT(got - ref, 3.0) << f;
  }
  RecordProperty("crush_vs_1d_at_0.3_0.5_0.7_0.9", rec);
}

TEST(RzVerification, SphericalNohEdgeViscosityWithAreaMasses) {
  // hydro.rz_mass: area (every node by its area mass, PENNANT's scheme whole) keeps spherical
  // symmetry for the edge viscosity too, which tangles the axis row with the default radius masses
  // (docs/models.md): on PENNANT's mesh and coefficients 55.1 at half the shock radius (PENNANT 54) and
  // 56.5-57.2 behind the shock (PENNANT 55-58); the origin's wall heating is deeper (11.4, PENNANT 22).
  const RunOut r = run_deck("verification/noh_spherical.yaml", {"hydro.viscosity=edge", "hydro.rz_mass=area"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const NohShells s(r);
  const double rs = 0.2;
  RecordProperty("rho_0.3_0.5_0.7_0.9", std::to_string(s.shell(0.3 * rs)) + " " + std::to_string(s.shell(0.5 * rs)) +
                                             " " + std::to_string(s.shell(0.7 * rs)) + " " + std::to_string(s.shell(0.9 * rs)));
  EXPECT_GE(s.shell(0.5 * rs), 54.0);                                     // PENNANT 54
  for (double f : {0.7, 0.9}) EXPECT_GT(s.shell(f * rs), 56.0) << f;      // PENNANT 55-58
  for (double f : {0.3, 0.5, 0.7, 0.9}) EXPECT_LT(s.shell(f * rs), 64.0) << f;
  for (double r0 : {0.1, 0.14, 0.18}) EXPECT_LT(s.ring_spread(r0, -1.0), 0.01) << r0;  // the axis ray included
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(RzVerification, SphericalNohOnSixtyWedgesRunsWithAreaMasses) {
  // 60 wedges (1.5 degrees) tangle the axis row at the origin at t = 0.033 with the default radius
  // masses (docs/models.md); with hydro.rz_mass: area they run, symmetric, to t = 0.3 (shock at r = 0.1;
  // measured 47.7 at half its radius, the ring there within 1%)
  const RunOut r = run_deck("verification/noh_spherical.yaml",
                            {"hydro.viscosity=tensor", "hydro.rz_mass=area", "mesh.polar.ntheta=60", "time.end=0.3"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const NohShells s(r);
  for (double r0 : {0.05, 0.07}) EXPECT_LT(s.ring_spread(r0, -1.0), 0.02) << r0;
  EXPECT_GT(s.shell(0.05), 45.0);
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(RzVerification, UniformExpansionKeepsSphericalSymmetry) {
  // inputs/verification/expansion_spherical.yaml: a gas ball (gamma 5/3, rho 1, p 0.1, radius 1)
  // given u = alpha (z, r), alpha 1, to t = 1 on a 30 x 50 pie. The core, not yet reached by the
  // rarefaction from the free surface (r < 1.2 at t = 1), expands homologously: rho = 1 / (1 + t)^3 = 1/8 exactly
  // (uniform pressure: no net force; no compression: no viscosity) and p = 0.1 rho^(5/3); the
  // rarefaction and the surface against an independent 1D spherical Lagrangian code on the same
  // 50 radial zones; every ring of zones the same on every ray.
  const RunOut r = run_deck("verification/expansion_spherical.yaml");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const NohShells s(r);
  const double rho_c = 1.0 / 8.0, p_c = 0.1 * std::pow(rho_c, 5.0 / 3.0);
  int core = 0;
  for (size_t z = 0; z < s.rad.size(); ++z)
    if (s.rad[z] < 1.2) {
      ++core;
      EXPECT_NEAR(r.zones.rho[z], rho_c, 1e-9 * rho_c) << "zone " << z << " r " << s.rad[z];
      // the adiabat p dV with the half-step pressure: the integrator's second-order error, 2.2e-6
      EXPECT_NEAR(r.zones.p[z], p_c, 2e-5 * p_c) << "zone " << z;
    }
  EXPECT_GT(core, 600);
  const Lagrange1D d = lagrange_1d(2, 50, 1.0, 1.0, 0.1 / (2.0 / 3.0), [](double x) { return x; }, true);
  double surf = 0.0;
  for (size_t n = 0; n < r.node_x.size(); ++n) surf = std::max(surf, std::hypot(r.node_x[n], r.node_y[n]));
  RecordProperty("surface_crush_1d", std::to_string(surf) + " " + std::to_string(d.rn.back()));
  EXPECT_NEAR(surf, d.rn.back(), 0.005 * d.rn.back());
  for (double x : {1.5, 1.7, 1.9}) {
    EXPECT_NEAR(s.shell(x, 0.02), profile_at(d.rc, d.rho, x), 0.05 * profile_at(d.rc, d.rho, x)) << x;
    EXPECT_LT(s.ring_spread(x, -1.0), 1e-3) << x;
  }
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(RzCell, FlyerInContactWithTheCellClosesEnergyAndMatchesTheGluedRun) {
  // the flyer as its own body meeting the cell through contact (rz impulses act on the nodes' area
  // masses; their work is charged with the nodes' radii): the energy closes, and on the axis the
  // input wave is the glued run's while the interface is in compression
  const std::vector<std::string> coarse = {"mesh.blocks.ny=69", "time.end=3.5", "output.snapshot_times=[]"};
  std::vector<std::string> contact = coarse;
  contact.push_back("mesh.blocks.interfaces=contact");
  const RunOut g = run_deck("sugar_continuum_rz.yaml", coarse);
  const RunOut c = run_deck("sugar_continuum_rz.yaml", contact);
  ASSERT_EQ(c.result.exit_code, 0) << c.result.message;
  EXPECT_LT(std::fabs(c.result.energy_rel_change), 1e-12);
  const size_t ia = std::find(c.gauge_names.begin(), c.gauge_names.end(), "input") - c.gauge_names.begin();
  ASSERT_LT(ia, c.gauge_names.size());
  for (double t : {3.0, 3.4}) {
    const size_t jc = std::lower_bound(c.gauges.t.begin(), c.gauges.t.end(), t) - c.gauges.t.begin();
    const size_t jg = std::lower_bound(g.gauges.t.begin(), g.gauges.t.end(), t) - g.gauges.t.begin();
    EXPECT_NEAR(c.gauges.u[ia][jc], g.gauges.u[ia][jg], 0.01 * g.gauges.u[ia][jg]) << "t = " << t;
  }
}

namespace {
// Lame's thick-walled sphere (inputs/verification/lame_sphere.yaml): a = 0.5, b = 1.0 cm,
// K = rho0 c0^2 = 0.675, G = 0.25 Mbar; radial displacement of an elastic shell [ri, ro] under
// internal pressure pi (outer surface free) at radius r
double lame_u(double pi, double ri, double ro, double r) {
  const double K = 2.7 * 0.25, G = 0.25, d = ro * ro * ro - ri * ri * ri;
  return pi * ri * ri * ri / (3 * K * d) * r + pi * ri * ri * ri * ro * ro * ro / (4 * G * d) / (r * r);
}
// the mean radial displacement of polar ring i (nodes i (nt + 1) .. + nt) and its spread over the angle
void ring_u(const RunOut& r, int i, int nt, double r0, double& mean, double& spread) {
  double s = 0, lo = 1e300, hi = -1e300;
  for (int j = 0; j <= nt; ++j) {
    const size_t n = static_cast<size_t>(i) * (nt + 1) + j;
    const double u = std::hypot(r.node_x[n], r.node_y[n]) - r0;
    s += u, lo = std::min(lo, u), hi = std::max(hi, u);
  }
  mean = s / (nt + 1);
  spread = (hi - lo) / std::fabs(mean);
}
}  // namespace

TEST(RzVerification, LameThickSphereElastic) {
  // the pressure ramped over 80 us (~100 wall transits; the breathing mode's period is 3.5 us) so
  // the shell is quasi-static: at 90 us the displacement is Lame's
  const double p = 1e-4;
  const RunOut r = run_deck("verification/lame_sphere.yaml", {"boundaries.1.ramp=80", "time.end=90"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  double m, spread;
  for (int i : {0, 10, 20}) {
    const double r0 = 0.5 + 0.5 * i / 20.0;
    ring_u(r, i, 30, r0, m, spread);
    EXPECT_NEAR(m, lame_u(p, 0.5, 1.0, r0), 0.02 * lame_u(p, 0.5, 1.0, r0)) << "r0 = " << r0;
    EXPECT_LT(spread, 0.01) << "r0 = " << r0;  // spherical: the same on every ray (the axis ray's 0.8%)
  }
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);  // the pressure's work included
}

TEST(RzVerification, LameThickSphereElasticPerfectlyPlastic) {
  // Y0 = 1e-3 Mbar; p chosen so that Hill's plastic radius is c = 0.75 cm:
  // p = 2 Y ln(c/a) + (2 Y / 3)(1 - c^3/b^3); 40 zones across (h = 0.0125 cm), ramp 160 us
  const double Y = 1e-3, a = 0.5, b = 1.0, c = 0.75;
  const double p = 2 * Y * std::log(c / a) + (2 * Y / 3) * (1 - c * c * c / (b * b * b));
  const RunOut r = run_deck("verification/lame_sphere.yaml",
                            {"mesh.polar.nr=40", "materials.solid.strength.yield.constant.Y0=1e-3",
                             "boundaries.1.p=" + std::to_string(p), "boundaries.1.ramp=160", "time.end=170"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  // zones are numbered ring by ring (30 per ring): the plastic zone is whole rings from the inside
  const int nt = 30, nr = 40;
  int last = -1;
  for (int i = 0; i < nr; ++i) {
    int plastic = 0;
    for (int j = 0; j < nt; ++j) plastic += r.zones.eps_p[static_cast<size_t>(i) * nt + j] > 0.0;
    if (plastic == nt) last = i;
    if (plastic > 0) EXPECT_EQ(plastic, nt) << "ring " << i << ": a partly plastic ring breaks the symmetry";
  }
  const double h = (b - a) / nr, c_num = a + (last + 0.5) * h;  // the last plastic ring's middle
  RecordProperty("plastic_radius", std::to_string(c_num) + " exact " + std::to_string(c));
  EXPECT_NEAR(c_num, c, 0.02 * c);
  // the elastic shell outside the plastic zone carries p_c = (2Y/3)(1 - c^3/b^3): the outer surface
  // moves as Lame's for that shell (u(b) is 3x as sensitive to c as c itself: it is taken at the
  // computed c; at the exact c it is 3% lower)
  double m, spread;
  ring_u(r, nr, nt, b, m, spread);
  const double pc = (2 * Y / 3) * (1 - c_num * c_num * c_num / (b * b * b));
  EXPECT_NEAR(m, lame_u(pc, c_num, b, b), 0.02 * lame_u(pc, c_num, b, b));
  EXPECT_LT(std::fabs(r.result.energy_rel_change), 1e-12);
}

TEST(RzDeck, EnergyDepositOverARadiusIsOneSpecificEnergy) {
  // initial.energy_deposits[].radius: every zone whose centre lies within it gets the same
  // specific energy, and they sum to the deposit (per radian in rz); 0 keeps the single zone
  const double E = 0.07957747154594767;
  for (const double radius : {0.0, 0.05}) {
    const RunOut r = run_deck("verification/sedov_spherical.yaml",
                              {"initial.energy_deposits.0.radius=" + std::to_string(radius), "time.end=1e-9",
                               "time.dt_init=1e-10", "output.snapshot_times=[]"});
    ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
    std::vector<double> hot;
    for (double e : r.zones.e)
      if (e > 1e-3) hot.push_back(e);
    if (radius == 0.0) {
      EXPECT_EQ(hot.size(), 1u);
    } else {
      EXPECT_EQ(hot.size(), 4u);  // centres (0.01 | 0.03, 0.01 | 0.03): within 0.05 (the next, 0.051, not)
      for (double e : hot) EXPECT_NEAR(e, hot[0], 1e-6 * hot[0]);
    }
    EXPECT_NEAR(r.result.energy_scale, E, 1e-6 * E);  // the deposit (the gas's own 1e-10 aside)
  }
}
