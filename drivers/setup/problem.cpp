#include "setup/problem.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "setup/assembler.hpp"
#include "hydro/edge_limiter.hpp"
#include "setup/mesh_deck.hpp"
#include "setup/overlap.hpp"
#include "setup/mesh_gen.hpp"
#include "setup/packing.hpp"
#include "setup/probes.hpp"
#include "hydro/setup.hpp"
#include "hydro/dt_vote.hpp"

namespace crush {

// The most snapshots a run writes (each a full HDF5 field file, listed in fields.xdmf).
constexpr size_t kMaxSnapshots = 10000;


namespace {

template <class T>
int index_of(const std::vector<T>& v, const T& x) {
  auto it = std::find(v.begin(), v.end(), x);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}

std::string list_names(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

Material make_material(const DeckNode& m) {
  Material mat;
  const DeckNode eos = m.child("eos");
  const std::string kind = eos.only_key();
  const DeckNode e = eos.child(kind);
  if (kind == "ideal_gas") {
    mat.eos.type = kEosIdealGas;
    mat.eos.gamma = e.real("gamma");
  } else if (kind != "mie_gruneisen") {
    eos.fail(kind, "unknown EOS model '" + kind + "' (this crush has ideal_gas, mie_gruneisen)");
  } else {
    mat.eos.type = kEosMieGruneisen;
    mat.eos.rho0 = e.real("rho0");
    mat.eos.c0 = e.real("c0");
    mat.eos.s = e.real("s");
    mat.eos.gamma0 = e.real("gamma0");
  }
  const DeckNode str = m.child("strength");
  if (str.valid()) {
    StrengthParams& s = mat.strength;
    s.G = str.real("shear_modulus");
    const DeckNode y = str.child("yield");
    const std::string yk = y.only_key();
    const DeckNode yp = y.child(yk);
    if (yk == "constant") {
      s.type = kYieldConstant;
      s.y0 = yp.real("Y0");
    } else if (yk == "linear_hardening") {
      s.type = kYieldLinear;
      s.y0 = yp.real("Y0");
      s.h = yp.real("H");
      s.y_max = yp.real("Y_max");
      if (s.y_max < s.y0) yp.fail("Y_max", "must not be below Y0");
    } else if (yk != "pressure_sigmoid") {
      y.fail(yk, "unknown yield model '" + yk + "' (this crush has constant, linear_hardening, pressure_sigmoid)");
    } else {
      s.type = kYieldPressure;
      s.a = yp.real("a");
      s.b = yp.real("b");
      s.c = yp.real("c");
      s.d = yp.real("d");
    }
  }
  const DeckNode por = m.child("porous");
  if (por.valid()) {
    const std::string pk = por.only_key();
    const DeckNode p = por.child(pk);
    if (pk == "menikoff_kober") {
      mat.porous.type = kPorousMK;
      mat.porous.p_c = p.real("P_c");
      mat.porous.chi_ref = p.real("chi_ref");
      mat.porous.p_ref = p.real("P_ref");
      const double vref = p.real("v_ref");
      if (vref > 0.0) mat.porous.v_ref = vref;
      else if (mat.eos.type == kEosMieGruneisen) mat.porous.v_ref = 1.0 / mat.eos.rho0;
      else p.fail("v_ref", "needs a value: the solid EOS has no reference density");
      mat.porous.reversible = p.boolean("reversible") ? 1 : 0;
      mat.porous.tol = p.real("tolerance");
      mat.porous.max_iter = p.integer("max_iterations");
      mat.porous.tau = p.real("relaxation_time");
      mk_prepare(mat.porous);
    } else if (pk != "p_alpha") {
      por.fail(pk, "unknown porous model '" + pk + "' (this crush has menikoff_kober, p_alpha)");
    } else {
      mat.porous.type = kPorousPAlpha;
      mat.porous.alpha0 = p.real("alpha0");
      mat.porous.p_e = p.has("P_e") ? p.real("P_e") : 0.0;
      mat.porous.p_sat = p.real("P_sat");
      if (!(mat.porous.p_sat > mat.porous.p_e)) p.fail("P_sat", "must be larger than P_e");
      mat.porous.curve = p.pick<CrushCurve>("curve", {{"linear", kCrushLinear}, {"quadratic", kCrushQuadratic}});
      mat.porous.tol = p.real("tolerance");
      mat.porous.max_iter = p.integer("max_iterations");
      mat.porous.tau = p.real("relaxation_time");
    }
  }
  return mat;
}

namespace {

// ---- the setup steps of build_problem, in order ----

void read_materials(const DeckNode& root, Problem& P) {
  for (const auto& [name, node] : root.child("materials").named()) {
    P.material_names.push_back(name);
    P.materials.push_back(make_material(node));
  }
}

struct RegionInit {
  double rho, e;
  bool has_e;
  double p, u, v, vr, chi;
  double alpha;  // homologous expansion rate: u += alpha (x, y)
};
struct Regions {
  std::vector<RegionInit> init;
  std::vector<DeckNode> node;
};

Regions read_regions(const DeckNode& root, Problem& P) {
  Regions R;
  for (const auto& [name, node] : root.child("regions").named()) {
    const std::string mat = node.str("material");
    const int mi = index_of(P.material_names, mat);
    if (mi < 0) node.fail("material", "unknown material '" + mat + "' (materials: " + list_names(P.material_names) + ")");
    if (node.has("p") && node.has("e")) node.fail("e", "give the initial pressure p or the energy e, not both");
    const auto vel = node.reals("velocity");
    if (vel.size() != 2) node.fail("velocity", "must have two components [u, v]");
    const Material& M = P.materials[mi];
    double chi = material_initial_chi(M);
    if (node.has("chi")) {
      if (M.porous.type == kPorousNone) node.fail("chi", "material '" + mat + "' is not porous");
      chi = node.real("chi");
      if (M.porous.type == kPorousMK && chi < M.porous.chi_ref)
        node.fail("chi", "must not be below the material's chi_ref");
    }
    double rho0 = 0.0;
    if (node.has("rho")) rho0 = node.real("rho");
    else if (M.porous.type != kPorousNone && M.eos.type == kEosMieGruneisen) rho0 = chi * M.eos.rho0;
    else node.fail("rho", "missing required key (initial density)");
    const double rhos = rho0 / chi;
    if (M.eos.type == kEosMieGruneisen && M.eos.s > 0.0 && 1.0 - M.eos.s * (1.0 - M.eos.rho0 / rhos) <= 1.0e-3)
      node.fail("rho", "initial density is beyond the Mie-Grueneisen Hugoniot limit rho0 s/(s-1)");
    R.init.push_back({rho0, node.has("e") ? node.real("e") : 0.0, node.has("e"), node.has("p") ? node.real("p") : 0.0,
                      vel[0], vel[1], node.real("radial_velocity"), chi, node.real("expansion_rate")});
    R.node.push_back(node);
    P.region_names.push_back(name);
    P.region_material.push_back(mi);
  }
  return R;
}


void check_regions_used(const HostMesh& hm, const Problem& P, const Regions& R) {
  std::vector<int> used(P.region_names.size(), 0);
  for (int r : hm.zone_region) used[r] = 1;
  for (size_t r = 0; r < used.size(); ++r)
    if (!used[r]) R.node[r].fail("", "region '" + P.region_names[r] + "' is not used by any zone of the mesh");
}

// rz: the mesh lies in the half plane y = r >= 0 (the axis is its edge, never crossed).
void check_rz_mesh(const DeckNode& root, const HostMesh& hm) {
  double ymax = 0;
  for (double y : hm.y) ymax = std::max(ymax, std::fabs(y));
  for (int n = 0; n < hm.num_nodes(); ++n)
    if (hm.y[n] < -1e-12 * ymax) {
      char b[240];
      std::snprintf(b, sizeof b,
                    "rz needs every node at y = r >= 0, but node %d is at (%g, %g): move the mesh above the axis "
                    "(mesh.blocks.y0, a polar angle within [0, 180])",
                    n, hm.x[n], hm.y[n]);
      root.fail("geometry", b);
    }
}

// Device mesh, zone state at the regions' initial state, masses, energy deposits.
void build_state(const DeckNode& root, Problem& P, const HostMesh& hm, const Regions& R) {
  const int nz = hm.num_zones();
  P.mesh = make_device_mesh(hm);
  P.zs = make_zone_state(nz);
  P.zs.materials = Kokkos::View<Material*, MemSpace>("materials", P.materials.size());
  {
    auto h = Kokkos::create_mirror_view(P.zs.materials);
    for (size_t i = 0; i < P.materials.size(); ++i) {
      h(i) = P.materials[i];
      if (P.materials[i].strength.type != kYieldNone) P.hp.strength_fields = true;
    }
    Kokkos::deep_copy(P.zs.materials, h);
  }
  auto hmat = Kokkos::create_mirror_view(P.zs.zone_mat);
  auto hrho = Kokkos::create_mirror_view(P.zs.zone_rho);
  auto he = Kokkos::create_mirror_view(P.zs.zone_e);
  auto hchi = Kokkos::create_mirror_view(P.zs.zone_chi);
  for (int z = 0; z < nz; ++z) {
    const int r = hm.zone_region[z];
    const RegionInit& ri = R.init[r];
    hmat(z) = P.region_material[r];
    hrho(z) = ri.rho;
    he(z) = ri.has_e ? ri.e : material_energy_from_pressure(P.materials[hmat(z)], ri.rho, ri.p, ri.chi);
    hchi(z) = ri.chi;
  }
  Kokkos::deep_copy(P.zs.zone_mat, hmat);
  Kokkos::deep_copy(P.zs.zone_rho, hrho);
  Kokkos::deep_copy(P.zs.zone_chi, hchi);
  if (P.hp.geometry == kRz) make_rz_fields(P.mesh);
  initialize_masses(P.mesh, P.zs, P.hp.geometry);

  // energy deposits: into the zone whose centre is nearest the point
  auto hmass = Kokkos::create_mirror_view_and_copy(HostSpace(), P.zs.zone_mass);
  std::vector<double> zcx(nz, 0.0), zcy(nz, 0.0);  // zone centres (node averages)
  for (int z = 0; z < nz; ++z)
    for (int k = 0; k < 4; ++k) zcx[z] += 0.25 * hm.x[hm.zone_nodes[4 * z + k]], zcy[z] += 0.25 * hm.y[hm.zone_nodes[4 * z + k]];
  for (const auto& d : root.child("initial").child("energy_deposits").list()) {
    const double px = d.real("x"), py = d.real("y");
    int best = -1;
    double bd = 1e300;
    for (int z = 0; z < nz; ++z) {
      const double dd = std::hypot(zcx[z] - px, zcy[z] - py);
      if (dd < bd) bd = dd, best = z;
    }
    // the point must lie in the mesh (on a boundary counts: Sedov's origin is a mesh corner)
    auto zone_size = [&](int z) {
      const int a = hm.zone_nodes[4 * z], c = hm.zone_nodes[4 * z + 2];
      return std::hypot(hm.x[c] - hm.x[a], hm.y[c] - hm.y[a]);
    };
    bool inside = best >= 0 && point_in_quad(hm, best, px, py, 1e-6 * zone_size(best));
    for (int z = 0; !inside && z < nz; ++z) inside = point_in_quad(hm, z, px, py, 1e-6 * zone_size(z));
    if (!inside) {
      char b[200];
      std::snprintf(b, sizeof b, "the point (%g, %g) is outside the mesh (the nearest zone centre is %.3g cm away)",
                    px, py, bd);
      d.fail("x", b);
    }
    const double radius = d.real("radius");
    if (radius <= 0.0) {
      he(best) += d.real("energy") / hmass(best);
    } else {  // every zone whose centre lies within the radius, at one specific energy
      std::vector<int> in;
      double m = 0.0;
      for (int z = 0; z < nz; ++z)
        if (std::hypot(zcx[z] - px, zcy[z] - py) <= radius) in.push_back(z), m += hmass(z);
      if (in.empty()) in.push_back(best), m = hmass(best);  // a radius smaller than the zone: its nearest
      for (int z : in) he(z) += d.real("energy") / m;
    }
  }
  Kokkos::deep_copy(P.zs.zone_e, he);
}

// Node velocities: corner-mass weighted over the regions that meet at a node (momentum-conserving
// where a moving region is joined to one at rest).
void initial_velocities(Problem& P, const HostMesh& hm, const Regions& R, std::vector<double>& u,
                        std::vector<double>& v) {
  const int nz = hm.num_zones(), nn = hm.num_nodes();
  auto hcm = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.corner_mass);
  std::vector<double> mu(nn, 0.0), mv(nn, 0.0), mm(nn, 0.0);
  for (int z = 0; z < nz; ++z) {
    const RegionInit& ri = R.init[hm.zone_region[z]];
    for (int k = 0; k < 4; ++k) {
      const int n = hm.zone_nodes[4 * z + k];
      const double r = std::hypot(hm.x[n], hm.y[n]);
      double uu = ri.u, vv = ri.v;
      if (ri.vr != 0.0 && r > 0.0) uu += ri.vr * hm.x[n] / r, vv += ri.vr * hm.y[n] / r;
      if (ri.alpha != 0.0) uu += ri.alpha * hm.x[n], vv += ri.alpha * hm.y[n];
      const double c = std::max(hcm(4 * z + k), 1e-300);
      mu[n] += c * uu, mv[n] += c * vv, mm[n] += c;
    }
  }
  u.assign(nn, 0.0);
  v.assign(nn, 0.0);
  for (int n = 0; n < nn; ++n) u[n] = mm[n] > 0 ? mu[n] / mm[n] : 0.0, v[n] = mm[n] > 0 ? mv[n] / mm[n] : 0.0;
}

// A node boundary condition of the deck (boundaries[]), its node set resolved.
struct NodeBcSpec {
  enum Type { kVelocity, kFixed, kSymmetry } type;
  const std::vector<int>* nodes;
  double u = 0.0, v = 0.0;               // kVelocity
  std::pair<double, double> normal{};    // kSymmetry: the set's plane normal
};

// Every node's condition and its two numbers (a velocity, or a slide plane's normal).
struct NodeBcs {
  std::vector<int> bc;
  std::vector<double> ax, ay;
};

// Read boundaries[]: node conditions are returned in deck order; pressure loads go into P.
std::vector<NodeBcSpec> read_boundary_specs(const DeckNode& root, Problem& P) {
  auto seg0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.surface.seg_node0);
  auto seg1 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.surface.seg_node1);
  std::vector<NodeBcSpec> specs;
  for (const auto& b : root.child("boundaries").list()) {
    const std::string set = b.str("nodes");
    auto it = P.node_sets.find(set);
    if (it == P.node_sets.end()) {
      std::vector<std::string> names;
      for (const auto& kv : P.node_sets) names.push_back(kv.first);
      if (names.size() > 24) names.resize(24), names.push_back("...");
      b.fail("nodes", "unknown node set '" + set + "' (this mesh has: " + list_names(names) + ")");
    }
    enum Kind { kFree, kPressure, kNode };
    const NodeBcSpec::Type none = NodeBcSpec::kFixed;
    const auto [kind, type] = b.pick<std::pair<Kind, NodeBcSpec::Type>>(
        "type", {{"free", {kFree, none}},
                 {"pressure", {kPressure, none}},
                 {"velocity", {kNode, NodeBcSpec::kVelocity}},
                 {"fixed", {kNode, NodeBcSpec::kFixed}},
                 {"symmetry", {kNode, NodeBcSpec::kSymmetry}}});
    if (kind == kFree) continue;
    if (kind == kPressure) {  // the set's surface segments (build_surfaces), each in its zone's ccw order
      Problem::PressureLoad L;
      L.p = b.real("p"), L.ramp = b.real("ramp");
      for (int g : P.surface_parts[set]) L.edges.emplace_back(seg0(g), seg1(g));
      if (L.edges.empty()) b.fail("nodes", "node set '" + set + "' holds no boundary edge for a pressure to act on");
      P.pressure_loads.push_back(L);
      continue;
    }
    NodeBcSpec s{type, &it->second};
    if (type == NodeBcSpec::kVelocity) s.u = b.real("u"), s.v = b.real("v");
    if (type == NodeBcSpec::kSymmetry) {
      auto jt = P.node_set_normal.find(set);
      if (jt == P.node_set_normal.end()) b.fail("nodes", "node set '" + set + "' is not planar: no symmetry plane");
      s.normal = jt->second;
    }
    specs.push_back(s);
  }
  return specs;
}

// The node conditions the specs compose to, in deck order: a velocity wins over everything; fixed
// over a slide; two slides on different planes make a fixed node (a corner).
NodeBcs compose_node_bcs(int nn, const std::vector<NodeBcSpec>& specs) {
  NodeBcs r{std::vector<int>(nn, kBcFree), std::vector<double>(nn, 0.0), std::vector<double>(nn, 0.0)};
  auto& bc = r.bc;
  auto& ax = r.ax;
  auto& ay = r.ay;
  for (const NodeBcSpec& s : specs)
    for (int n : *s.nodes) {
      switch (s.type) {
        case NodeBcSpec::kVelocity: bc[n] = kBcVelocity, ax[n] = s.u, ay[n] = s.v; break;
        case NodeBcSpec::kFixed:
          if (bc[n] != kBcVelocity) bc[n] = kBcFixed, ax[n] = ay[n] = 0.0;
          break;
        case NodeBcSpec::kSymmetry:
          if (bc[n] == kBcFree) {
            bc[n] = kBcSlide, ax[n] = s.normal.first, ay[n] = s.normal.second;
          } else if (bc[n] == kBcSlide) {
            const double cr = ax[n] * s.normal.second - ay[n] * s.normal.first;
            if (std::fabs(cr) > 1e-12) bc[n] = kBcFixed, ax[n] = ay[n] = 0.0;
          }
          break;
      }
    }
  return r;
}

// rz: the axis nodes move along it only (with any plane: fixed) and carry no mass; which nodes
// accelerate with their area mass (hydro.rz_mass).
void rz_axis_and_masses(const DeckNode& root, Problem& P, NodeBcs& c) {
  const int nn = P.mesh.num_nodes;
  auto& bc = c.bc;
  auto& ax = c.ax;
  auto& ay = c.ay;
  std::vector<int> axis;
  auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.node_y);
  double ymax = 0;
  for (int n = 0; n < nn; ++n) ymax = std::max(ymax, std::fabs(hy(n)));
  for (int n = 0; n < nn; ++n) {
    if (std::fabs(hy(n)) > 1e-12 * ymax) continue;
    axis.push_back(n);
    if (bc[n] == kBcFree) {
      bc[n] = kBcSlide, ax[n] = 0.0, ay[n] = 1.0;
    } else if (bc[n] == kBcSlide) {
      if (std::fabs(ax[n]) > 1e-12) bc[n] = kBcFixed, ax[n] = ay[n] = 0.0;
    } else if (bc[n] == kBcVelocity && ay[n] != 0.0) {
      root.fail("boundaries", "a prescribed velocity with v = " + std::to_string(ay[n]) +
                                  " on the axis (rz: nodes on y = 0 move along the axis only)");
    }
  }
  // the axis carries no mass (the mass per radian near it vanishes like r): its nodes move with the
  // area-weighted momentum (their area mass) but hold no kinetic energy and do no work, and every
  // other node's work is weighted by its radius (geometry.hpp)
  auto hm = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.node_mass);
  for (int n : axis) hm(n) = 0.0;
  Kokkos::deep_copy(P.mesh.node_mass, hm);
  // where m_V / r is not the node's area mass: its control volume is not centred on its radius
  // (the axis, a free surface, a wall along z); a symmetry plane z = const mirrors the control
  // volume and keeps it centred. Such nodes accelerate with their area mass (node_update.cpp).
  auto seg0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.surface.seg_node0);
  auto seg1 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.surface.seg_node1);
  auto area = Kokkos::create_mirror_view(P.mesh.node_rz_area);
  for (int n = 0; n < nn; ++n) area(n) = 0;
  for (int g = 0; g < P.surface.num_segments; ++g)
    for (int n : {seg0(g), seg1(g)}) {
      const bool mirror_z = bc[n] == kBcSlide && std::fabs(ay[n]) < 1e-12;
      if (!mirror_z) area(n) = 1;
    }
  for (int n : axis) area(n) = 1;
  // hydro.rz_mass: area: every node by its area mass (LANL PENNANT's area-weighted scheme whole):
  // spherical symmetry on an equal-angle polar mesh for any viscosity, but a point blast at the
  // origin tangles (docs/models.md, rz geometry)
  if (root.child("hydro").pick<bool>("rz_mass", {{"area", true}, {"radius", false}}))
    for (int n = 0; n < nn; ++n) area(n) = 1;
  Kokkos::deep_copy(P.mesh.node_rz_area, area);
}

// The initial velocity made consistent with each node's condition.
void constrain_initial_velocity(const NodeBcs& c, std::vector<double>& hu, std::vector<double>& hv) {
  for (size_t n = 0; n < c.bc.size(); ++n) {
    if (c.bc[n] == kBcVelocity) hu[n] = c.ax[n], hv[n] = c.ay[n];
    else if (c.bc[n] == kBcFixed) hu[n] = hv[n] = 0.0;
    else if (c.bc[n] == kBcSlide) {
      const double un = hu[n] * c.ax[n] + hv[n] * c.ay[n];
      hu[n] -= un * c.ax[n], hv[n] -= un * c.ay[n];
    }
  }
}

// boundaries[] into the mesh's node conditions and the pressure loads; rz's axis and masses; the
// initial velocity under the conditions (the surfaces are built first: pressure loads and rz's
// area masses use them).
void boundary_conditions(const DeckNode& root, Problem& P, std::vector<double>& hu, std::vector<double>& hv) {
  NodeBcs c = compose_node_bcs(P.mesh.num_nodes, read_boundary_specs(root, P));
  if (P.hp.geometry == kRz) rz_axis_and_masses(root, P, c);
  constrain_initial_velocity(c, hu, hv);
  auto put = [](auto& view, const auto& vec) {
    auto h = Kokkos::create_mirror_view(view);
    for (size_t i = 0; i < vec.size(); ++i) h(i) = vec[i];
    Kokkos::deep_copy(view, h);
  };
  put(P.mesh.node_u, hu);
  put(P.mesh.node_v, hv);
  put(P.mesh.node_bc, c.bc);
  put(P.mesh.node_bc_ax, c.ax);
  put(P.mesh.node_bc_ay, c.ay);
}

// Every body's surface, its closure checked, and the parts the node sets name.
void build_surfaces(const DeckNode& root, Problem& P) {
  P.surface = build_surface(P.mesh);
  const std::string defect = surface_defects(P.surface);
  if (!defect.empty()) root.child("mesh").fail("", "the mesh's surface is not closed: " + defect);
  auto n0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.surface.seg_node0);
  auto n1 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.surface.seg_node1);
  std::vector<char> in(P.mesh.num_nodes, 0);
  for (const auto& [name, nodes] : P.node_sets) {
    for (int n : nodes) in[n] = 1;
    std::vector<int>& part = P.surface_parts[name];
    for (int g = 0; g < P.surface.num_segments; ++g)
      if (in[n0(g)] && in[n1(g)]) part.push_back(g);
    for (int n : nodes) in[n] = 0;
  }
}

// No body may start inside another (contact cannot undo an overlap): a node of one body strictly
// inside a zone of another is a deck error naming both bodies. Zones binned on a grid (host, O(N)).
void check_no_overlap(const DeckNode& root, const Problem& P, const HostMesh& hm) {
  if (hm.num_bodies < 2) return;
  double hmax = 0.0;
  for (int z = 0; z < hm.num_zones(); ++z)
    for (int k = 0; k < 4; ++k) {
      const int a = hm.zone_nodes[4 * z + k], b = hm.zone_nodes[4 * z + ((k + 1) & 3)];
      hmax = std::max(hmax, std::hypot(hm.x[b] - hm.x[a], hm.y[b] - hm.y[a]));
    }
  // the same geometric check summary.json's "overlap" makes at every snapshot (drivers/setup/overlap.cpp)
  const OverlapReport r = measure_overlap(hm.x, hm.y, hm.zone_nodes, hm.zone_body, hm.node_body, 1e-9 * hmax);
  if (r.nodes_inside == 0 && r.centres_inside == 0) return;
  auto name = [&](int b) {
    for (const auto& [n, v] : P.body_names)
      if (v.size() == 1 && v[0] == b) return "'" + n + "'";
    return "body " + std::to_string(b);
  };
  if (r.nodes_inside == 0) {  // laid over each other or crossing, with no node inside: zone centres are
    const int a = r.worst_centre_zone, b = r.centre_in_zone;
    root.child("mesh").fail("", name(hm.zone_body[a]) + " and " + name(hm.zone_body[b]) + " overlap: the centre of zone " +
                                    std::to_string(a) + " is inside zone " + std::to_string(b) + " (" +
                                    std::to_string(r.centres_inside) + " zone centres inside another body: a body placed "
                                    "twice, or two crossing)");
  }
  const int n = r.worst_node, z = r.worst_zone;
  root.child("mesh").fail("", name(hm.node_body[n]) + " and " + name(hm.zone_body[z]) + " overlap: node " +
                                  std::to_string(n) + " at (" + std::to_string(hm.x[n]) + ", " + std::to_string(hm.y[n]) +
                                  ") is inside zone " + std::to_string(z) + " (" + std::to_string(r.nodes_inside) +
                                  " nodes inside another body)");
}

// Gauges: a point given by (x, y) -> the nearest node of the zone that contains it; a node set
// (`nodes`) -> its node nearest (x, y) (a coordinate not given: the set's centroid), or with
// `average: line` the trapezoid-weighted mean over the whole set.
void place_gauges(const DeckNode& root, Problem& P, const HostMesh& hm) {
  std::set<std::string> gnames;
  const auto gauge_list = root.child("gauges").list();
  constexpr size_t kMaxGauges = 10000;  // each a gauges.csv column pair, sampled every gauge_every cycles
  if (gauge_list.size() > kMaxGauges)
    root.child("gauges").fail("", std::to_string(gauge_list.size()) + " gauges: at most " + std::to_string(kMaxGauges) +
                                      " (for a field along a line, a `histories` line)");
  for (const auto& g : gauge_list) {
    Gauge G;
    G.name = g.str("name");
    if (!gnames.insert(G.name).second) g.fail("name", "duplicate gauge name '" + G.name + "'");
    G.line = g.pick<bool>("average", {{"line", true}, {"point", false}});
    if (g.has("reference_onset")) G.reference_onset = g.real("reference_onset");
    if (g.has("nodes")) {
      const std::string set = g.str("nodes");
      auto it = P.node_sets.find(set);
      if (it == P.node_sets.end() || it->second.empty()) {
        std::vector<std::string> names;
        for (const auto& kv : P.node_sets) names.push_back(kv.first);
        if (names.size() > 24) names.resize(24), names.push_back("...");
        g.fail("nodes", "unknown node set '" + set + "' (this mesh has: " + list_names(names) + ")");
      }
      std::vector<int> ns = it->second;
      double cx = 0, cy = 0;
      for (int n : ns) cx += hm.x[n] / ns.size(), cy += hm.y[n] / ns.size();
      G.x = g.has("x") ? g.real("x") : cx;
      G.y = g.has("y") ? g.real("y") : cy;
      if (G.line) {
        if (g.has("x") || g.has("y")) g.fail(g.has("x") ? "x" : "y", "a line gauge averages its whole node set: no point");
        // order along the set: its larger extent
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (int n : ns) x0 = std::min(x0, hm.x[n]), x1 = std::max(x1, hm.x[n]), y0 = std::min(y0, hm.y[n]), y1 = std::max(y1, hm.y[n]);
        const bool along_y = (y1 - y0) >= (x1 - x0);
        auto pos = [&](int n) { return along_y ? hm.y[n] : hm.x[n]; };
        std::stable_sort(ns.begin(), ns.end(), [&](int a, int b) { return pos(a) < pos(b); });
        const size_t m = ns.size();
        if (m < 2) g.fail("nodes", "a line gauge needs a node set of two or more nodes");
        const double span = pos(ns[m - 1]) - pos(ns[0]);
        if (!(span > 0)) g.fail("nodes", "node set '" + set + "' has no length to average over");
        for (size_t i = 0; i < m; ++i) {
          const double a = i > 0 ? pos(ns[i - 1]) : pos(ns[0]), b = i + 1 < m ? pos(ns[i + 1]) : pos(ns[m - 1]);
          G.w.push_back(0.5 * (b - a) / span);
        }
        G.nodes = ns;
        G.node = ns[m / 2];
        G.x = cx, G.y = cy;
      } else {
        double bd = 1e300;
        for (int n : ns) {
          const double d = std::hypot(hm.x[n] - G.x, hm.y[n] - G.y);
          if (d < bd) bd = d, G.node = n;
        }
      }
    } else {
      if (G.line) g.fail("average", "a line gauge needs `nodes` (the node set it averages)");
      if (!g.has("x")) g.fail("x", "missing required key (or give `nodes`)");
      if (!g.has("y")) g.fail("y", "missing required key (or give `nodes`)");
      G.x = g.real("x"), G.y = g.real("y");
      const int zin = zone_holding(hm, G.x, G.y);
      if (zin < 0) g.fail("x", "gauge point (" + std::to_string(G.x) + ", " + std::to_string(G.y) + ") is outside the mesh");
      G.node = nearest_corner(hm, zin, G.x, G.y);
    }
    if (!G.line) G.nodes = {G.node}, G.w = {1.0};
    P.gauges.push_back(G);
  }
}

// The contact section: its numerics and which bodies touch (named pairs -> body groups and a mask).
void read_contact(const DeckNode& root, Problem& P) {
  if (!root.has("contact")) return;
  const DeckNode c = root.child("contact");
  P.contact_on = true;
  ContactParams& cp = P.contact;
  cp.capture = c.real("capture");
  // the default from the mesh at t = 0 (this mesh, before a restart's state is read into it); the
  // overlap tolerance's length too
  P.overlap_length = shortest_surface_segment(P.mesh, P.surface);
  if (!(cp.capture > 0.0)) cp.capture = 0.5 * P.overlap_length;
  cp.search_every = c.integer("search_every");
  cp.iterations = c.integer("iterations");
  cp.sweep_tolerance = c.real("sweep_tolerance");
  cp.rebound_tolerance = c.real("rebound_tolerance");
  cp.relaxation = c.real("relaxation");
  cp.recovery_speed = c.real("recovery_speed");
  cp.max_candidates = c.integer("max_candidates");
  cp.dt_fraction = c.real("dt_fraction");
  cp.method = c.pick<ContactMethod>("method", {{"kinematic", kContactKinematic}, {"penalty", kContactPenalty}});
  cp.solver = c.pick<ContactSolver>("solver", {{"jacobi", kSweepJacobi}, {"accelerated", kSweepAccelerated}});
  cp.penalty_scale = c.real("penalty_scale");
  cp.penalty_damping = c.real("penalty_damping");
  cp.penalty_dt_bound = c.real("penalty_dt_bound");
  cp.rz = P.hp.geometry == kRz;
  P.overlap_tolerance = c.real("overlap_tolerance");
  if (P.mesh.num_bodies < 2 && !root.child("mesh").has("blocks"))
    c.fail("", "the mesh has one body: nothing to contact (contact needs two or more bodies)");
  if (P.mesh.num_bodies < 2) {  // e.g. mesh.blocks.interfaces: glued -- nothing to contact
    P.contact_on = false;
    P.contact_note = "inactive: the mesh has one body (mesh.blocks.interfaces: glued?)";
    return;
  }
  // the contact's dt cause, known from setup on (a checkpoint's per-cause counts are checked against
  // the causes of this problem before the run starts; Contact registers the same name again)
  register_dt_cause("contact");
  const auto pairs = c.child("pairs").list();
  if (pairs.empty()) return;  // every body against every other
  std::vector<std::vector<int>> sets;  // distinct body sets named by the pairs: the groups
  auto group_of = [&](const DeckNode& pn, const std::string& key) {
    const std::string name = pn.str(key);
    auto it = P.body_names.find(name);
    if (it == P.body_names.end()) {
      std::vector<std::string> names;
      for (const auto& kv : P.body_names) names.push_back(kv.first);
      if (names.size() > 24) names.resize(24), names.push_back("...");
      pn.fail(key, "unknown body '" + name + "' (this mesh has: " + list_names(names) + ")");
    }
    std::vector<int> set = it->second;
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    const int g = index_of(sets, set);
    if (g >= 0) return g;
    for (const auto& o : sets)
      for (int b : set)
        if (std::binary_search(o.begin(), o.end(), b))
          pn.fail(key, "body '" + name + "' overlaps another name used in contact.pairs (each body in one group)");
    sets.push_back(set);
    return static_cast<int>(sets.size()) - 1;
  };
  std::vector<std::pair<int, int>> gp;
  for (const auto& pn : pairs) {
    const int a = group_of(pn, "a"), b = group_of(pn, "b");
    gp.emplace_back(a, b);
  }
  const int ng = static_cast<int>(sets.size()) + 1;  // the last group: bodies no pair names
  cp.num_groups = ng;
  cp.body_group.assign(P.mesh.num_bodies, ng - 1);
  for (int g = 0; g + 1 < ng; ++g)
    for (int b : sets[g]) cp.body_group[b] = g;
  cp.group_mask.assign(static_cast<size_t>(ng) * ng, 0);
  for (const auto& [a, b] : gp) cp.group_mask[a * ng + b] = cp.group_mask[b * ng + a] = 1;
}

// Numerics, time control, output, analysis, checkpoints and fault injection.
void read_controls(const DeckNode& root, Problem& P) {
  const DeckNode h = root.child("hydro");
  P.hp.cfl = h.real("cfl");
  P.hp.cflv = h.real("cflv");
  P.hp.q1 = h.real("q1");
  P.hp.q2 = h.real("q2");
  P.hp.q_gamma = h.real("q_gamma");
  P.hp.viscosity = h.pick<ViscosityKind>("viscosity", {{"tensor", kViscosityTensor}, {"edge", kViscosityEdge}});
  P.hp.edge_limiter = P.hp.viscosity == kViscosityEdge && h.boolean("edge_limiter");
  if (P.hp.edge_limiter) {  // the edges' continuations through the neighbouring zones (edge_limiter.hpp)
    auto zn = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.zone_nodes);
    std::vector<int> flat(4 * static_cast<size_t>(P.mesh.num_zones));
    for (int z = 0; z < P.mesh.num_zones; ++z)
      for (int k = 0; k < 4; ++k) flat[4 * z + k] = zn(z, k);
    const EdgeContinuation c = edge_continuations(P.mesh.num_zones, flat);
    auto put = [&](const std::vector<int>& v, const char* name) {
      ZoneNodes d(Kokkos::view_alloc(std::string(name), Kokkos::WithoutInitializing), P.mesh.num_zones);
      auto hd = Kokkos::create_mirror_view(d);
      for (int z = 0; z < P.mesh.num_zones; ++z)
        for (int k = 0; k < 4; ++k) hd(z, k) = v[4 * z + k];
      Kokkos::deep_copy(d, hd);
      return d;
    };
    P.mesh.zone_edge_beyond = put(c.beyond, "zone_edge_beyond");
    P.mesh.zone_edge_before = put(c.before, "zone_edge_before");
    P.mesh.corner_psi = make_field<Real>("corner_psi", 4 * static_cast<size_t>(P.mesh.num_zones), 0.0);
  }
  P.hp.hg_alpha = h.real("hourglass");
  P.hp.hg_cs_min = h.real("hourglass_cs_min");
  P.sc.growth = h.real("growth");
  const DeckNode t = root.child("time");
  P.t_end = t.real("end");
  P.dt_init = t.real("dt_init");
  P.sc.dt_max = t.real("dt_max");
  P.dt_min = t.real("dt_min");
  P.max_cycles = t.integer("max_cycles");
  const DeckNode o = root.child("output");
  P.snapshot_times = o.reals("snapshot_times");
  if (P.snapshot_times.size() > kMaxSnapshots)
    o.fail("snapshot_times", std::to_string(P.snapshot_times.size()) + " snapshot times: more than the " +
                                 std::to_string(kMaxSnapshots) + " a run may write (each is a full field file)");
  if (const double every = o.real("snapshot_every"); every > 0.0) {
    auto fmt_g = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%g", v);
      return std::string(b);
    };
    if (P.t_end / every > static_cast<double>(kMaxSnapshots))
      o.fail("snapshot_every", "every " + fmt_g(every) + " us to time.end " + fmt_g(P.t_end) + " us is more than the " +
                                   std::to_string(kMaxSnapshots) + " snapshots a run may write");
    for (long long k = 1; k * every <= P.t_end * (1.0 + 1e-12); ++k) P.snapshot_times.push_back(k * every);
  }
  std::sort(P.snapshot_times.begin(), P.snapshot_times.end());
  // one snapshot per time (a listed time that is also a multiple of snapshot_every is one file)
  P.snapshot_times.erase(std::unique(P.snapshot_times.begin(), P.snapshot_times.end(),
                                     [](double a, double b) { return std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(b)); }),
                         P.snapshot_times.end());
  // times after time.end are dropped (so a --set time.end=... shortens a run without editing them)
  while (!P.snapshot_times.empty() && P.snapshot_times.back() > P.t_end) P.snapshot_times.pop_back();
  P.gauge_every = o.integer("gauge_every");
  P.progress_interval = o.real("progress_interval");
  const DeckNode an = root.child("analysis");
  P.analysis.time_zero = an.real("time_zero");
  P.analysis.arrival_fraction = an.real("arrival_fraction");
  P.analysis.onset_fraction = an.real("onset_fraction");
  P.analysis.plateau_delay = an.real("plateau_delay");
  P.analysis.plateau_window = an.real("plateau_window");
  P.analysis.pre_arrival_margin = an.real("pre_arrival_margin");
  const DeckNode ck = root.child("checkpoint");
  P.ckpt.every_cycles = ck.integer("every_cycles");
  P.ckpt.every_seconds = ck.real("every_seconds");
  P.ckpt.keep = ck.integer("keep");
  P.ckpt.at_end = ck.boolean("at_end");
  P.ckpt.on_signal = ck.boolean("on_signal");
  const DeckNode dbg = root.child("debug");
  P.fault.nan_cycle = dbg.integer("inject_nan_cycle");
  P.fault.nan_field = dbg.str("inject_nan_field");
  P.fault.nan_index = dbg.integer("inject_nan_index");
  const int limit = P.fault.nan_field.rfind("node", 0) == 0 ? P.mesh.num_nodes : P.mesh.num_zones;
  if (P.fault.nan_cycle > 0 && P.fault.nan_index >= limit)
    dbg.fail("inject_nan_index", "index " + std::to_string(P.fault.nan_index) + " is outside the mesh (" +
                                     std::to_string(limit) + (limit == P.mesh.num_nodes ? " nodes)" : " zones)"));
}

}  // namespace

Problem build_problem(const Deck& deck) {
  Problem P;
  const DeckNode root = deck.root();
  P.title = root.str("title");
  P.hp.geometry = root.pick<GeometryKind>("geometry", {{"planar", kPlanar}, {"rz", kRz}});
  if (P.hp.geometry != kRz && root.child("hydro").has("rz_mass"))
    root.child("hydro").fail("rz_mass", "applies to geometry: rz only (this deck is planar): remove it or set geometry: rz");
  read_materials(root, P);
  const Regions R = read_regions(root, P);
  const HostMesh hm = build_host_mesh(root, P, deck.file());
  check_regions_used(hm, P, R);
  if (P.hp.geometry == kRz) check_rz_mesh(root, hm);
  P.node_sets = hm.node_sets;
  P.node_set_normal = hm.node_set_normal;
  P.body_names = hm.body_names;
  build_state(root, P, hm, R);
  std::vector<double> u, v;
  initial_velocities(P, hm, R, u, v);
  build_surfaces(root, P);  // before the boundary conditions: pressure loads and rz use its segments
  boundary_conditions(root, P, u, v);
  {  // the initial momentum (per unit depth), for the summary's balance (a restart rebuilds the same)
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.node_mass);
    auto hu = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.node_u);
    auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.node_v);
    for (size_t n = 0; n < m.extent(0); ++n) P.momentum0[0] += m(n) * hu(n), P.momentum0[1] += m(n) * hv(n);
  }
  check_no_overlap(root, P, hm);
  place_gauges(root, P, hm);
  place_tracers(root, P, hm);
  find_specimens(root, P, hm);
  read_contact(root, P);
  read_controls(root, P);
  P.contact.courant = P.hp.cfl;
  return P;
}

}  // namespace crush
