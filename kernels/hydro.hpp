// crush: the phases of one compatible-hydro cycle (Caramana, Burton, Shashkov & Whalen 1998),
// each a named Kokkos launch over contiguous zones or nodes:
//   zone_forces  (zones) half-step geometry and pressure, corner forces: pressure,
//                sub-zonal pressure (hourglass) and artificial viscosity
//   node_update  (nodes) gather corner forces through the node->corner CSR, boundary
//                conditions, full-step velocity, step-averaged velocity, new positions
//   zone_update  (zones) compatible energy update from the same forces, new geometry, EOS,
//                time-step candidate and failure checks in one reduction
#pragma once
#include "hydro_state.hpp"

namespace crush {

struct DtCandidate {
  Real dt = 0.0;   // < 0: a failure, see `code`
  int zone = -1;
  int code = 0;    // DtLimit (dt >= 0) or ZoneFailure (dt < 0)
};

void zone_forces(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt);
void node_update(const Mesh& mesh, Real dt);
DtCandidate zone_update(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt);

// Initial geometry and EOS (no work); returns the first CFL estimate like zone_update.
DtCandidate zone_init(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp);

// Diagnostics (reductions; not deterministic in the last bit across thread counts).
Real total_kinetic_energy(const Mesh& mesh);
Real total_internal_energy(const ZoneState& zs);

}  // namespace crush
