// crush: setup kernels -- masses from the initial density and geometry.
#pragma once
#include "hydro/hydro_state.hpp"

namespace crush {

// zone_mass = rho * volume, corner_mass = rho * corner volume, node_mass = sum of its corner masses,
// with the volumes of the geometry (GeometryKind: per unit depth, or per radian in rz).
// Needs zone_rho and node positions; also sets zone_area (the zone's volume).
void initialize_masses(const Mesh& mesh, const ZoneState& zs, int geometry = 0);

}  // namespace crush
