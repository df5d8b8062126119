// crush: the zone-centred hydro state and the numerical parameters of the hydro scheme.
#pragma once
#include "material.hpp"
#include "mesh.hpp"

namespace crush {

struct ZoneState {
  View1<int> zone_mat;     // material index into `materials`
  View1<Real> zone_mass;   // fixed
  View1<Real> zone_area;   // volume per unit depth, end of step
  View1<Real> zone_rho, zone_e, zone_p;
  View1<Real> zone_cs;      // sound speed used for dt and viscosity
  View1<Real> zone_dpdrho;  // dp/drho along the zone's path, for the half-step pressure
  View1<Real> zone_q;       // artificial viscosity (scalar measure, for output and predictor)
  View1<Real> zone_du;      // velocity scale for the time step (from the viscosity kernel)
  View1<Real> zone_chi;     // solid fraction (1 for non-porous materials)
  View1<int> zone_iters;    // iterations of the last porous solve
  View1<int> zone_iters_max;  // most iterations any porous solve of this zone has taken
  View1<Real> zone_sxx, zone_syy, zone_sxy;  // deviatoric stress (s_zz = -(s_xx + s_yy))
  View1<Real> zone_eps_p;   // equivalent plastic strain
  View1<Real> zone_wp;      // plastic work per unit mass (diagnostic)
  Kokkos::View<Material*, MemSpace> materials;
};

ZoneState make_zone_state(int num_zones);

struct HydroParams {
  Real cfl = 0.6;        // Courant number
  Real cflv = 0.1;       // max relative volume change per step
  Real growth = 1.2;     // max dt growth per step
  Real q1 = 0.1;         // linear viscosity coefficient
  Real q2 = 1.0;         // quadratic viscosity coefficient
  Real q_gamma = 5.0 / 3.0;  // gamma in the (gamma+1)/4 factor of the quadratic term
  int viscosity = 0;     // 0 tensor (Campbell-Shashkov), 1 edge
  Real hg_alpha = 0.5;   // sub-zonal pressure (hourglass) coefficient
  Real hg_cs_min = 0.0;  // sound-speed floor in the hourglass pressure
  // set at setup, not a deck key: some material has strength, so the host kernels prefetch the
  // stress fields (a hint only: no value depends on it)
  bool strength_fields = false;
};

// Why a step had the dt it had. Values < 0 report a failure found while computing dt.
enum DtLimit : int {
  kDtCfl = 0,
  kDtVolume = 1,
  kDtGrowth = 2,
  kDtMax = 3,
  kDtEnd = 4,
  kDtInit = 5,
  kNumDtLimits = 6
};
enum ZoneFailure : int {
  kFailNone = 0,
  kFailNegativeArea = 1,
  kFailNegativeCorner = 2,
  kFailNaN = 3,
  kFailEosRange = 4,
  kFailPorousSolve = 5,
  kNumFailures = 6
};
// Encoding of the dt reduction location: loc = zone * kLocStride + code.
constexpr int kLocStride = 8;

}  // namespace crush
