// crush: phase 1 of the cycle -- corner forces at the half step.
// One body (corner_forces, a template on the value type) serves two launches: one zone per
// iteration on a GPU, and on the host backends a pack of kSimdWidth consecutive zones per
// iteration (simd.hpp), which gives the same bits about four times faster on AVX-512.
#include "mesh/geometry.hpp"
#include "hydro/hydro.hpp"
#include "materials/strength.hpp"
#include "hydro/viscosity.hpp"

namespace crush {

namespace {

// Deviatoric stress predicted to the half step: elastic rate from the current velocities,
// limited to the yield surface. A force from s at the start of the step would make the
// predictor-corrector unstable for the elastic waves. One zone, or a pack of zones of one material.
// RZ: s0.zz is the stored hoop component, advanced by its own rate.
template <int G, class T>
KOKKOS_INLINE_FUNCTION DevStressT<T> half_step_deviator(const StrengthParams& sp, const QuadT<T>& q, const T u[4],
                                                        const T v[4], Real dt, T p_h, const DevStressT<T>& s0,
                                                        T eps_p) {
  DevStressT<T> s;
  if (sp.type == kYieldNone) return s;
  const VelGradT<T> g = quad_velocity_gradient(q, u, v);
  const Real gdt = sp.G * dt;  // 2 G (dt/2)
  DevStressT<T> sh;
  if constexpr (G == kRz) {
    sh = s0;
    add_rz_deviatoric_rate(sh, g, rz_hoop_rate(q, u, v), gdt);
  } else {
    const T third = (g.dudx + g.dvdy) * (1.0 / 3.0);
    sh.xx = s0.xx + gdt * (g.dudx - third);
    sh.yy = s0.yy + gdt * (g.dvdy - third);
    sh.xy = s0.xy + gdt * 0.5 * (g.dudy + g.dvdx);
    sh = plane_strain_zz(sh);
  }
  const T seq = von_mises(sh), y = yield_stress(sp, p_h, eps_p);
  const T f = choose(seq > y, y / seq, 1.0);
  s.xx = f * sh.xx, s.yy = f * sh.yy, s.xy = f * sh.xy, s.zz = f * sh.zz;
  return s;
}

// Corner forces of a zone from the half-step geometry q, velocities u, v, density, pressure and
// deviatoric stress: total stress -(p + q) I + s, f_k = -sigma . dA/dx_k, plus the sub-zonal
// pressures (Caramana & Shashkov 1998) that resist hourglass motion and the viscosity.
// RZ (area-weighted): the planar forces, plus the hoop terms of the deviator's divergence,
// sigma_rz / r (along z) and (s_rr - s_tt) / r (along r), integrated over each corner's area as
// s A_c / r_c = s A_c^2 / V_c (no division by r); cma[k] = rho_h A_c, the corners' area masses.
template <int G, class T>
KOKKOS_INLINE_FUNCTION ViscosityOutT<T> corner_forces(const QuadT<T>& q, const T u[4], const T v[4], T rho_h,
                                                      T p_h, const DevStressT<T>& s, T cs, const T cmass[4],
                                                      const HydroParams& h, T fx[4], T fy[4], T cma[4],
                                                      const T* psi) {
  using Gm = Geometry<G>;
  T gx[4], gy[4];
  Gm::force_gradient(q, gx, gy);
  for (int k = 0; k < 4; ++k) {
    fx[k] = (p_h - s.xx) * gx[k] - s.xy * gy[k];
    fy[k] = (p_h - s.yy) * gy[k] - s.xy * gx[k];
  }
  T vc[4];
  if constexpr (G == kRz) {
    T aa[4];
    corner_areas(q, aa);
    Gm::corner_volumes(q, vc);
    for (int k = 0; k < 4; ++k) {
      cma[k] = rho_h * aa[k];
      const T w = choose(vc[k] > 0.0, aa[k] * aa[k] / vc[k], 0.0);
      fx[k] += s.xy * w;
      fy[k] += (s.yy - s.zz) * w;
    }
  }
  if (h.hg_alpha > 0.0) {
    T dp[4];
    if constexpr (G != kRz) Gm::corner_volumes(q, vc);
    const T* ac = vc;
    const T csh = choose(cs > h.hg_cs_min, cs, h.hg_cs_min);
    const T coef = h.hg_alpha * csh * csh;
    for (int k = 0; k < 4; ++k)
      dp[k] = choose(mand(cmass[k] > 0.0, ac[k] > 0.0), coef * (cmass[k] / ac[k] - rho_h), 0.0);
    add_corner_pressure_forces(q, dp, fx, fy);
  }
  return h.viscosity == kViscosityEdge ? edge_viscosity(q, u, v, rho_h, cs, h.q1, h.q2, h.q_gamma, fx, fy, psi)
                          : tensor_viscosity(q, u, v, rho_h, cs, h.q1, h.q2, h.q_gamma, fx, fy);
}

#if CRUSH_HOST_SIMD
// The deviator of a block of several materials (or the last, partial block), zone by zone. Out of
// line: the pack body's register allocation then does not carry this rarely taken path.
template <int G>
__attribute__((noinline)) void mixed_block_deviator(const ZoneState& zs, int z0, int nz, const QuadT<VReal>& q,
                                                    const VReal u[4], const VReal v[4], Real dt, VReal p_h,
                                                    DevStressT<VReal>& s) {
  const auto sxx = zs.zone_sxx, syy = zs.zone_syy, sxy = zs.zone_sxy, szz = zs.zone_szz, zeps = zs.zone_eps_p;
  const auto zmat = zs.zone_mat;
  const auto mats = zs.materials;
  for (int i = 0; i < kSimdWidth && z0 + i < nz; ++i) {
    const int z = z0 + i;
    const StrengthParams& sp = mats(zmat(z)).strength;
    if (sp.type == kYieldNone) continue;
    Quad qi;
    Real ui[4], vi[4];
    for (int k = 0; k < 4; ++k) qi.x[k] = q.x[k][i], qi.y[k] = q.y[k][i], ui[k] = u[k][i], vi[k] = v[k][i];
    const DevStress s0{sxx(z), syy(z), sxy(z), G == kRz ? szz(z) : 0.0};
    const DevStress si = half_step_deviator<G>(sp, qi, ui, vi, dt, p_h[i], s0, zeps(z));
    s.xx[i] = si.xx, s.yy[i] = si.yy, s.xy[i] = si.xy, s.zz[i] = si.zz;
  }
}
#endif

}  // namespace

// (a template of namespace scope, not internal linkage: it holds the CUDA build's device lambdas)
template <int G>
void zone_forces_g(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt) {
  using Gm = Geometry<G>;
  const auto zn = mesh.zone_nodes;
  const auto nx = mesh.node_x, ny = mesh.node_y, nu = mesh.node_u, nv = mesh.node_v;
  const auto cmass = mesh.corner_mass;
  const auto cfx = mesh.corner_fx, cfy = mesh.corner_fy, cma_v = mesh.corner_mass_a, cpsi = mesh.corner_psi;
  const bool lim = hp.viscosity == kViscosityEdge && hp.edge_limiter;
  const auto zmass = zs.zone_mass, zrho = zs.zone_rho, zp = zs.zone_p, zcs = zs.zone_cs;
  const auto zdp = zs.zone_dpdrho, zq = zs.zone_q, zdu = zs.zone_du;
  const auto sxx = zs.zone_sxx, syy = zs.zone_syy, sxy = zs.zone_sxy, szz = zs.zone_szz, zeps = zs.zone_eps_p;
  const auto zmat = zs.zone_mat;
  const auto mats = zs.materials;
  const Real dth = 0.5 * dt;
  const HydroParams h = hp;
  const int nz = mesh.num_zones;
#if CRUSH_HOST_SIMD
  constexpr int W = kSimdWidth;
  const bool pf_strength = hp.strength_fields;
  Kokkos::parallel_for(
      "crush::zone_forces", zone_policy((nz + W - 1) / W), KOKKOS_LAMBDA(const int b) {
        const int z0 = b * W;
        QuadT<VReal> q;
        VReal u[4], v[4], cm[4];
        // the fields this block reads, kPrefetchBlocks blocks ahead (simd.hpp)
        prefetch_block<4>(zn, z0);
        prefetch_block<4>(cmass, z0);
        prefetch_block<1>(zmass, z0), prefetch_block<1>(zp, z0), prefetch_block<1>(zdp, z0), prefetch_block<1>(zrho, z0);
        prefetch_block<1>(zcs, z0);
        if (pf_strength)
          prefetch_block<1>(sxx, z0), prefetch_block<1>(syy, z0), prefetch_block<1>(sxy, z0), prefetch_block<1>(zeps, z0);
        const BlockNodes nodes = block_nodes(zn, z0, nz);
        gather_nodes(nu, nodes, u);
        gather_nodes(nv, nodes, v);
        gather_nodes(nx, nodes, q.x);
        gather_nodes(ny, nodes, q.y);
        load_corner_lanes(cmass, z0, nz, cm);
        for (int k = 0; k < 4; ++k) {
          q.x[k] = q.x[k] + dth * u[k];
          q.y[k] = q.y[k] + dth * v[k];
        }
        const VReal rho_h = load_lanes(zmass, z0, nz) / Gm::zone_volume(q);
        // half-step pressure, linearised along the zone's path (PENNANT's predictor form)
        const VReal p_h = load_lanes(zp, z0, nz) + load_lanes(zdp, z0, nz) * (rho_h - load_lanes(zrho, z0, nz));
        // the deviator: in packs when the block is one material, else zone by zone
        DevStressT<VReal> s;
        const int mat0 = block_material(zmat, z0, nz);
        if (mat0 >= 0) {
          const StrengthParams& sp = mats(mat0).strength;
          if (sp.type != kYieldNone) {
            DevStressT<VReal> s0{load_lanes(sxx, z0, nz), load_lanes(syy, z0, nz), load_lanes(sxy, z0, nz)};
            if constexpr (G == kRz) s0.zz = load_lanes(szz, z0, nz);
            s = half_step_deviator<G>(sp, q, u, v, dt, p_h, s0, load_lanes(zeps, z0, nz));
          }
        } else {
          mixed_block_deviator<G>(zs, z0, nz, q, u, v, dt, p_h, s);
        }
        VReal fx[4], fy[4], ma[4], ps[4];
        if (lim) load_corner_lanes(cpsi, z0, nz, ps);
        const ViscosityOutT<VReal> vo = corner_forces<G>(q, u, v, rho_h, p_h, s, load_lanes(zcs, z0, nz), cm, h, fx,
                                                         fy, ma, lim ? ps : nullptr);
        if constexpr (G == kRz) store_corner_lanes(cma_v, z0, nz, ma);
        store_lanes(zq, z0, nz, vo.q);
        store_lanes(zdu, z0, nz, vo.du);
        store_corner_lanes(cfx, z0, nz, fx);
        store_corner_lanes(cfy, z0, nz, fy);
      });
#else
  Kokkos::parallel_for(
      "crush::zone_forces", RangePolicy(0, nz), KOKKOS_LAMBDA(const int z) {
        Quad q;
        Real u[4], v[4], cm[4];
        for (int k = 0; k < 4; ++k) {
          const int n = zn(z, k);
          u[k] = nu(n);
          v[k] = nv(n);
          q.x[k] = nx(n) + dth * u[k];
          q.y[k] = ny(n) + dth * v[k];
          cm[k] = cmass(4 * z + k);
        }
        const Real rho_h = zmass(z) / Gm::zone_volume(q);
        const Real p_h = zp(z) + zdp(z) * (rho_h - zrho(z));
        const DevStress s0{sxx(z), syy(z), sxy(z), G == kRz ? szz(z) : 0.0};
        const DevStress s = half_step_deviator<G>(mats(zmat(z)).strength, q, u, v, dt, p_h, s0, zeps(z));
        Real fx[4], fy[4], ma[4], ps[4];
        if (lim)
          for (int k = 0; k < 4; ++k) ps[k] = cpsi(4 * z + k);
        const ViscosityOut vo = corner_forces<G>(q, u, v, rho_h, p_h, s, zcs(z), cm, h, fx, fy, ma, lim ? ps : nullptr);
        zq(z) = vo.q;
        zdu(z) = vo.du;
        for (int k = 0; k < 4; ++k) {
          cfx(4 * z + k) = fx[k];
          cfy(4 * z + k) = fy[k];
          if (G == kRz) cma_v(4 * z + k) = ma[k];  // (not constexpr-if: nvcc will not first-capture there)
        }
      });
#endif
}

void zone_forces(const Mesh& mesh, const ZoneState& zs, const HydroParams& hp, Real dt) {
  if (hp.geometry == kRz) zone_forces_g<kRz>(mesh, zs, hp, dt);
  else zone_forces_g<kPlanar>(mesh, zs, hp, dt);
}

}  // namespace crush
