// crush: the zone-centred hydro state and the numerical parameters of the hydro scheme.
#pragma once
#include "materials/material.hpp"
#include "mesh/mesh.hpp"

namespace crush {

struct ZoneState {
  CRUSH_ZONE_FIELDS(CRUSH_FIELD_MEMBER)
  Kokkos::View<Material*, MemSpace> materials;  // indexed by zone_mat
};
template <class F>
void for_each_field(ZoneState& s, F&& f) {
  CRUSH_ZONE_FIELDS(CRUSH_FIELD_VISIT_ONE)
}

ZoneState make_zone_state(int num_zones);

// The artificial viscosity (hydro.viscosity; viscosity.hpp).
enum ViscosityKind : int { kViscosityTensor = 0, kViscosityEdge = 1 };

struct HydroParams {
  Real cfl = 0.6;        // Courant number
  Real cflv = 0.1;       // max relative volume change per step
  Real growth = 1.2;     // max dt growth per step
  Real q1 = 0.1;         // linear viscosity coefficient
  Real q2 = 1.0;         // quadratic viscosity coefficient
  Real q_gamma = 5.0 / 3.0;  // gamma in the (gamma+1)/4 factor of the quadratic term
  int viscosity = 0;     // ViscosityKind: kViscosityTensor (Campbell-Shashkov) or kViscosityEdge
  bool edge_limiter = false;  // edge viscosity: CSW's limiter (edge_limiter.hpp; needs mesh.corner_psi)
  int geometry = 0;      // GeometryKind (geometry.hpp): kPlanar or kRz (x = z, y = r)
  Real hg_alpha = 0.5;   // sub-zonal pressure (hourglass) coefficient
  Real hg_cs_min = 0.0;  // sound-speed floor in the hourglass pressure
  // set at setup, not a deck key: some material has strength, so the host kernels prefetch the
  // stress fields (a hint only: no value depends on it)
  bool strength_fields = false;
};

// Why a step had the dt it had: the built-in causes; a phase adds its own through
// register_dt_cause() (dt_vote.hpp). Values < 0 report a failure found while computing dt.
enum DtLimit : int {
  kDtCfl = 0,
  kDtVolume = 1,
  kDtGrowth = 2,
  kDtMax = 3,
  kDtEnd = 4,
  kDtInit = 5,
  kNumBuiltinDtLimits = 6
};
enum ZoneFailure : int {
  kFailNone = 0,
  kFailNegativeArea = 1,
  kFailNegativeCorner = 2,
  kFailNaN = 3,
  kFailEosRange = 4,
  kFailPorousSolve = 5,
  kFailTangled = 6,  // a side triangle of non-positive height: the zone's edges cross
  kNumFailures = 7
};
// Encoding of the zone reduction's location: loc = zone * kLocStride + code, in 64 bits.
constexpr std::int64_t kLocStride = 8;

}  // namespace crush
