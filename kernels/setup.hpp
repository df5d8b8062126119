// crush: setup kernels -- masses from the initial density and geometry.
#pragma once
#include "hydro_state.hpp"

namespace crush {

// zone_mass = rho * area, corner_mass = rho * corner area, node_mass = sum of its corner masses.
// Needs zone_rho and node positions; also sets zone_area.
void initialize_masses(const Mesh& mesh, const ZoneState& zs);

}  // namespace crush
