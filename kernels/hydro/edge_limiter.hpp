// crush: the limiter of the edge viscosity (Caramana, Shashkov & Whalen, JCP 144, 70, 1998, sec. 6).
// For each zone edge (node k to k+1) the velocity jump du = u_k+1 - u_k is compared with the jumps
// on the edges that continue it in the same logical direction through the neighbouring zones,
// beyond node k+1 and before node k: r = (du_next . du) / (du . du). Where the velocity varies
// smoothly (r ~ 1: a uniform compression, a rarefaction's ramp) the viscosity is switched off;
// at a shock (r << 1 or r >> 1) it acts in full:
//   psi = max(0, min(0.5 (r_before + r_beyond), 2 r_before, 2 r_beyond, 1)), force x (1 - psi).
// A missing continuation (a boundary) takes the other side's ratio; with neither, psi = 0.
// The continuation nodes are found once, at setup, from the zone connectivity (host).
#pragma once
#include <vector>

#include "mesh/mesh.hpp"

namespace crush {

// For zone z and edge k: the node that continues the edge beyond node k+1 (in the zone across
// edge (k+1, k+2)) and the node before node k (in the zone across edge (k-1, k)); -1 where there
// is none. 4 per zone each, zone-major like zone_nodes.
struct EdgeContinuation {
  std::vector<int> beyond, before;
};
EdgeContinuation edge_continuations(int num_zones, const std::vector<int>& zone_nodes);

// One edge's limiter from the velocity jumps along it (du), beyond it and before it; has_*: false
// where the continuation does not exist.
KOKKOS_INLINE_FUNCTION Real edge_psi(Real dux, Real duy, Real fx, Real fy, bool has_f, Real bx, Real by, bool has_b) {
  const Real d2 = dux * dux + duy * duy;
  if (!(d2 > 0.0) || (!has_f && !has_b)) return 0.0;
  Real rf = (fx * dux + fy * duy) / d2, rb = (bx * dux + by * duy) / d2;
  if (!has_f) rf = rb;
  if (!has_b) rb = rf;
  Real p = 0.5 * (rf + rb);
  p = 2.0 * rf < p ? 2.0 * rf : p;
  p = 2.0 * rb < p ? 2.0 * rb : p;
  p = p < 1.0 ? p : 1.0;
  return p > 0.0 ? p : 0.0;
}

// corner_psi(4 z + k) = psi of zone z's edge k from the current node velocities.
void edge_limiter(const Mesh& mesh);

}  // namespace crush
