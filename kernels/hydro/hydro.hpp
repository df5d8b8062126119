// crush: the phases of one compatible-hydro cycle (Caramana, Burton, Shashkov & Whalen 1998),
// each a named Kokkos launch over contiguous zones or nodes (integrator.hpp runs them in order):
//   zone_forces         (zones) half-step geometry and pressure, corner forces: pressure,
//                       sub-zonal pressure (hourglass) and artificial viscosity
//   gather_node_forces  (nodes) node_fx/fy = the node's corner forces, through the node->corner CSR
//     ... the node-force contributors (boundary work, contact, later the MPI shared-node sum)
//   advance_nodes       (nodes) boundary conditions, full-step velocity, step-averaged velocity,
//                       new positions
//   zone_update         (zones) compatible energy update from the same forces, new geometry, EOS,
//                       time-step vote and failure checks in one reduction
// gather_and_advance_nodes is the gather and the advance fused, for a step no contributor adds to.
#pragma once
#include <stdexcept>

#include "hydro/dt_vote.hpp"
#include "mesh/geometry.hpp"
#include "hydro/hydro_state.hpp"

namespace crush {

// The kernels are templates on the geometry policy (geometry.hpp), picked by hp.geometry.
inline void require_geometry(const HydroParams& hp) {
  if (hp.geometry != kPlanar && hp.geometry != kRz) throw std::invalid_argument("crush: unknown geometry");
}

void zone_forces(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt);
// rz: also node_mass_a = sum of the corners' area masses and node_w = node_mass / node_mass_a
// (the rz cycle always runs the gather and the advance split)
void gather_node_forces(const Mesh& mesh, bool rz = false, Real dt = 0.0);
void advance_nodes(const Mesh& mesh, Real dt);
void gather_and_advance_nodes(const Mesh& mesh, Real dt);
// The zones' dt vote (cause kDtCfl or kDtVolume, id the zone's global id), or a failure (dt < 0,
// cause a ZoneFailure, id the failed zone's global id).
DtVote zone_update(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt);

// Initial geometry and EOS (no work); returns the first CFL estimate like zone_update.
DtVote zone_init(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp);

// Diagnostics (reductions; not deterministic in the last bit across thread counts).
Real total_kinetic_energy(const Mesh& mesh);
Real total_internal_energy(const ZoneState& zs);

}  // namespace crush
