// crush: phase 1 of the cycle -- corner forces at the half step.
#include "geometry.hpp"
#include "hydro.hpp"
#include "strength.hpp"
#include "viscosity.hpp"

namespace crush {

void zone_forces(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt) {
  const auto zn = mesh.zone_nodes;
  const auto nx = mesh.node_x, ny = mesh.node_y, nu = mesh.node_u, nv = mesh.node_v;
  const auto cmass = mesh.corner_mass;
  const auto cfx = mesh.corner_fx, cfy = mesh.corner_fy;
  const auto zmass = zs.zone_mass, zrho = zs.zone_rho, zp = zs.zone_p, zcs = zs.zone_cs;
  const auto zdp = zs.zone_dpdrho, zq = zs.zone_q, zdu = zs.zone_du;
  const auto sxx = zs.zone_sxx, syy = zs.zone_syy, sxy = zs.zone_sxy, zeps = zs.zone_eps_p;
  const auto zmat = zs.zone_mat;
  const auto mats = zs.materials;
  const Real dth = 0.5 * dt;
  const HydroParams h = hp;
  Kokkos::parallel_for(
      "crush::zone_forces", RangePolicy(0, mesh.num_zones), KOKKOS_LAMBDA(const int z) {
        Quad q;
        Real u[4], v[4];
        for (int k = 0; k < 4; ++k) {
          const int n = zn(z, k);
          u[k] = nu(n);
          v[k] = nv(n);
          q.x[k] = nx(n) + dth * u[k];
          q.y[k] = ny(n) + dth * v[k];
        }
        const Real area = quad_area(q);
        const Real rho_h = zmass(z) / area;
        // half-step pressure, linearised along the zone's path (PENNANT's predictor form)
        const Real p_h = zp(z) + zdp(z) * (rho_h - zrho(z));
        Real gx[4], gy[4], fx[4], fy[4];
        quad_area_gradient(q, gx, gy);
        // total stress -(p + q) I + s: f_k = -sigma . dA/dx_k (the viscosity is added below).
        // Like the pressure, the deviatoric stress is predicted to the half step (elastic rate from
        // the current velocities, limited to the yield surface): a force from s at the start of the
        // step would make the predictor-corrector unstable for the elastic waves.
        Real s_xx = 0.0, s_yy = 0.0, s_xy = 0.0;
        const StrengthParams& sp = mats(zmat(z)).strength;
        if (sp.type != kYieldNone) {
          const VelGrad g = quad_velocity_gradient(q, u, v);
          const Real third = (g.dudx + g.dvdy) / 3.0, gdt = sp.G * dt;  // 2 G (dt/2)
          DevStress sh;
          sh.xx = sxx(z) + gdt * (g.dudx - third);
          sh.yy = syy(z) + gdt * (g.dvdy - third);
          sh.xy = sxy(z) + gdt * 0.5 * (g.dudy + g.dvdx);
          const Real seq = von_mises(sh), y = yield_stress(sp, p_h, zeps(z));
          const Real f = seq > y ? y / seq : 1.0;
          s_xx = f * sh.xx, s_yy = f * sh.yy, s_xy = f * sh.xy;
        }
        for (int k = 0; k < 4; ++k) {
          fx[k] = (p_h - s_xx) * gx[k] - s_xy * gy[k];
          fy[k] = (p_h - s_yy) * gy[k] - s_xy * gx[k];
        }
        // sub-zonal pressures (Caramana & Shashkov 1998) resist hourglass motion
        if (h.hg_alpha > 0.0) {
          Real ac[4], dp[4];
          corner_areas(q, ac);
          const Real cs = zcs(z) > h.hg_cs_min ? zcs(z) : h.hg_cs_min;
          const Real coef = h.hg_alpha * cs * cs;
          for (int k = 0; k < 4; ++k) {
            const Real mc = cmass(4 * z + k);
            dp[k] = (mc > 0.0 && ac[k] > 0.0) ? coef * (mc / ac[k] - rho_h) : 0.0;
          }
          add_corner_pressure_forces(q, dp, fx, fy);
        }
        const ViscosityOut vo =
            h.viscosity == 1
                ? edge_viscosity(q, u, v, rho_h, zcs(z), h.q1, h.q2, h.q_gamma, fx, fy)
                : tensor_viscosity(q, u, v, rho_h, zcs(z), h.q1, h.q2, h.q_gamma, fx, fy);
        zq(z) = vo.q;
        zdu(z) = vo.du;
        for (int k = 0; k < 4; ++k) {
          cfx(4 * z + k) = fx[k];
          cfy(4 * z + k) = fy[k];
        }
      });
}

}  // namespace crush
