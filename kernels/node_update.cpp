// crush: phase 2 of the cycle -- nodes gather their corner forces (CSR, no atomics), apply
// boundary conditions and advance velocity and position.
#include "hydro.hpp"

namespace crush {

void node_update(const Mesh& mesh, Real dt) {
  const auto off = mesh.node_corner_offset, list = mesh.node_corner_list;
  const auto cfx = mesh.corner_fx, cfy = mesh.corner_fy;
  const auto nx = mesh.node_x, ny = mesh.node_y, nu = mesh.node_u, nv = mesh.node_v;
  const auto nub = mesh.node_ubar, nvb = mesh.node_vbar, nm = mesh.node_mass;
  const auto bc = mesh.node_bc;
  const auto bax = mesh.node_bc_ax, bay = mesh.node_bc_ay;
  Kokkos::parallel_for(
      "crush::node_update", RangePolicy(0, mesh.num_nodes), KOKKOS_LAMBDA(const int n) {
        Real fx = 0.0, fy = 0.0;
        for (int j = off(n); j < off(n + 1); ++j) {
          const int c = list(j);
          fx += cfx(c);
          fy += cfy(c);
        }
        const Real u0 = nu(n), v0 = nv(n);
        const Real minv = 1.0 / nm(n);
        Real u1 = u0 + dt * fx * minv, v1 = v0 + dt * fy * minv;
        switch (bc(n)) {
          case kBcSlide: {
            const Real un = u1 * bax(n) + v1 * bay(n);
            u1 -= un * bax(n);
            v1 -= un * bay(n);
          } break;
          case kBcFixed: u1 = v1 = 0.0; break;
          case kBcVelocity: u1 = bax(n); v1 = bay(n); break;
          default: break;
        }
        const Real ub = 0.5 * (u0 + u1), vb = 0.5 * (v0 + v1);
        nub(n) = ub;
        nvb(n) = vb;
        if (kmath::isfinite(ub) && kmath::isfinite(vb)) {  // a NaN velocity leaves the node in place, so
          nx(n) += dt * ub;                                 // the failure report has a position to name
          ny(n) += dt * vb;
        }
        nu(n) = u1;
        nv(n) = v1;
      });
}

}  // namespace crush
