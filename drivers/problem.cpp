#include "problem.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "mesh_gen.hpp"
#include "setup.hpp"

namespace crush {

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

Material make_material(const DeckNode& m) {
  Material mat;
  const DeckNode eos = m.child("eos");
  const std::string kind = eos.only_key();
  const DeckNode e = eos.child(kind);
  if (kind == "ideal_gas") {
    mat.eos.type = kEosIdealGas;
    mat.eos.gamma = e.real("gamma");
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
      mk_prepare(mat.porous);
    } else {
      mat.porous.type = kPorousPAlpha;
      mat.porous.alpha0 = p.real("alpha0");
      mat.porous.p_e = p.has("P_e") ? p.real("P_e") : 0.0;
      mat.porous.p_sat = p.real("P_sat");
      if (!(mat.porous.p_sat > mat.porous.p_e)) p.fail("P_sat", "must be larger than P_e");
      mat.porous.curve = p.str("curve") == "quadratic" ? kCrushQuadratic : kCrushLinear;
      mat.porous.tol = p.real("tolerance");
      mat.porous.max_iter = p.integer("max_iterations");
    }
  }
  return mat;
}

bool point_in_quad(const HostMesh& hm, int z, double px, double py, double tol) {
  for (int k = 0; k < 4; ++k) {
    const int a = hm.zone_nodes[4 * z + k], b = hm.zone_nodes[4 * z + ((k + 1) & 3)];
    if (a == b) continue;
    const double ex = hm.x[b] - hm.x[a], ey = hm.y[b] - hm.y[a];
    const double len = std::hypot(ex, ey);
    const double c = (ex * (py - hm.y[a]) - ey * (px - hm.x[a])) / len;  // distance to the left
    if (c < -tol) return false;
  }
  return true;
}

}  // namespace

Problem build_problem(const Deck& deck) {
  Problem P;
  const DeckNode root = deck.root();
  P.title = root.str("title");

  // materials
  for (const auto& [name, node] : root.child("materials").named()) {
    P.material_names.push_back(name);
    P.materials.push_back(make_material(node));
  }
  // regions
  struct RegionInit { double rho, e; bool has_e; double p, u, v, vr, chi; };
  std::vector<RegionInit> rinit;
  std::vector<DeckNode> rnode;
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
    RegionInit r{rho0, node.has("e") ? node.real("e") : 0.0, node.has("e"),
                 node.has("p") ? node.real("p") : 0.0, vel[0], vel[1], node.real("radial_velocity"), chi};
    P.region_names.push_back(name);
    P.region_material.push_back(mi);
    rinit.push_back(r);
    rnode.push_back(node);
  }

  // mesh
  const DeckNode mesh = root.child("mesh");
  HostMesh hm;
  const std::string gen = mesh.only_key();
  if (gen == "blocks") {
    const DeckNode b = mesh.child("blocks");
    std::vector<BlockSpec> blocks;
    std::set<std::string> names;
    for (const auto& s : b.child("stack").list()) {
      BlockSpec bs;
      bs.name = s.str("name");
      if (!names.insert(bs.name).second) s.fail("name", "duplicate block name '" + bs.name + "'");
      const std::string reg = s.str("region");
      bs.region = index_of(P.region_names, reg);
      if (bs.region < 0) s.fail("region", "unknown region '" + reg + "' (regions: " + list_names(P.region_names) + ")");
      bs.length = s.real("length");
      bs.nx = s.integer("nx");
      bs.body = s.integer("body");
      blocks.push_back(bs);
    }
    if (blocks.empty()) b.fail("stack", "needs at least one block");
    hm = generate_blocks(blocks, b.real("height"), b.integer("ny"), b.real("x0"), b.real("y0"),
                         b.real("saltzman_skew"));
  } else {
    const DeckNode p = mesh.child("polar");
    const std::string reg = p.str("region");
    const int ri = index_of(P.region_names, reg);
    if (ri < 0) p.fail("region", "unknown region '" + reg + "' (regions: " + list_names(P.region_names) + ")");
    hm = generate_polar(p.real("radius"), p.integer("nr"), p.integer("ntheta"), p.real("angle"), ri);
  }
  {  // every region must be used by some zone
    std::vector<int> used(P.region_names.size(), 0);
    for (int r : hm.zone_region) used[r] = 1;
    for (size_t r = 0; r < used.size(); ++r)
      if (!used[r]) rnode[r].fail("", "region '" + P.region_names[r] + "' is not used by any zone of the mesh");
  }
  const int nz = hm.num_zones(), nn = hm.num_nodes();

  P.mesh = make_device_mesh(hm);
  P.zs = make_zone_state(nz);
  P.zs.materials = Kokkos::View<Material*, MemSpace>("materials", P.materials.size());
  bool strength_fields = false;
  {
    auto h = Kokkos::create_mirror_view(P.zs.materials);
    for (size_t i = 0; i < P.materials.size(); ++i) {
      h(i) = P.materials[i];
      if (P.materials[i].strength.type != kYieldNone) strength_fields = true;
    }
    Kokkos::deep_copy(P.zs.materials, h);
  }
  // zone state
  auto hmat = Kokkos::create_mirror_view(P.zs.zone_mat);
  auto hrho = Kokkos::create_mirror_view(P.zs.zone_rho);
  auto he = Kokkos::create_mirror_view(P.zs.zone_e);
  auto hchi = Kokkos::create_mirror_view(P.zs.zone_chi);
  for (int z = 0; z < nz; ++z) {
    const int r = hm.zone_region[z];
    const RegionInit& ri = rinit[r];
    hmat(z) = P.region_material[r];
    hrho(z) = ri.rho;
    he(z) = ri.has_e ? ri.e : material_energy_from_pressure(P.materials[hmat(z)], ri.rho, ri.p, ri.chi);
    hchi(z) = ri.chi;
  }
  for (size_t r = 0; r < rinit.size(); ++r) {
    const auto& eos = P.materials[P.region_material[r]].eos;
    const double rhos = rinit[r].rho / rinit[r].chi;
    if (eos.type == kEosMieGruneisen && eos.s > 0.0 && 1.0 - eos.s * (1.0 - eos.rho0 / rhos) <= 1.0e-3)
      rnode[r].fail("rho", "initial density is beyond the Mie-Grueneisen Hugoniot limit rho0 s/(s-1)");
  }
  Kokkos::deep_copy(P.zs.zone_mat, hmat);
  Kokkos::deep_copy(P.zs.zone_rho, hrho);
  Kokkos::deep_copy(P.zs.zone_chi, hchi);
  initialize_masses(P.mesh, P.zs);

  // energy deposits: into the zone whose centre is nearest the point
  auto hmass = Kokkos::create_mirror_view(P.zs.zone_mass);
  Kokkos::deep_copy(hmass, P.zs.zone_mass);
  for (const auto& d : root.child("initial").child("energy_deposits").list()) {
    const double px = d.real("x"), py = d.real("y");
    int best = -1;
    double bd = 1e300;
    for (int z = 0; z < nz; ++z) {
      double cx = 0, cy = 0;
      for (int k = 0; k < 4; ++k) cx += 0.25 * hm.x[hm.zone_nodes[4 * z + k]], cy += 0.25 * hm.y[hm.zone_nodes[4 * z + k]];
      const double dd = std::hypot(cx - px, cy - py);
      if (dd < bd) bd = dd, best = z;
    }
    he(best) += d.real("energy") / hmass(best);
  }
  Kokkos::deep_copy(P.zs.zone_e, he);

  // node velocities: corner-mass weighted over the regions that meet at a node (momentum-conserving
  // where a moving region is joined to one at rest)
  {
    auto hcm = Kokkos::create_mirror_view(P.mesh.corner_mass);
    Kokkos::deep_copy(hcm, P.mesh.corner_mass);
    std::vector<double> mu(nn, 0.0), mv(nn, 0.0), mm(nn, 0.0);
    for (int z = 0; z < nz; ++z) {
      const RegionInit& ri = rinit[hm.zone_region[z]];
      for (int k = 0; k < 4; ++k) {
        const int n = hm.zone_nodes[4 * z + k];
        const double r = std::hypot(hm.x[n], hm.y[n]);
        double u = ri.u, v = ri.v;
        if (ri.vr != 0.0 && r > 0.0) u += ri.vr * hm.x[n] / r, v += ri.vr * hm.y[n] / r;
        const double c = std::max(hcm(4 * z + k), 1e-300);
        mu[n] += c * u, mv[n] += c * v, mm[n] += c;
      }
    }
    auto hu = Kokkos::create_mirror_view(P.mesh.node_u);
    auto hv = Kokkos::create_mirror_view(P.mesh.node_v);
    for (int n = 0; n < nn; ++n) hu(n) = mm[n] > 0 ? mu[n] / mm[n] : 0.0, hv(n) = mm[n] > 0 ? mv[n] / mm[n] : 0.0;

    // boundary conditions
    std::vector<int> bc(nn, kBcFree);
    std::vector<double> ax(nn, 0.0), ay(nn, 0.0);
    for (const auto& b : root.child("boundaries").list()) {
      const std::string set = b.str("nodes");
      auto it = hm.node_sets.find(set);
      if (it == hm.node_sets.end()) {
        std::vector<std::string> names;
        for (const auto& kv : hm.node_sets) names.push_back(kv.first);
        b.fail("nodes", "unknown node set '" + set + "' (this mesh has: " + list_names(names) + ")");
      }
      const std::string type = b.str("type");
      if (type == "free") continue;
      std::pair<double, double> nrm{0.0, 0.0};
      if (type == "symmetry") {
        auto jt = hm.node_set_normal.find(set);
        if (jt == hm.node_set_normal.end()) b.fail("nodes", "node set '" + set + "' is not planar: no symmetry plane");
        nrm = jt->second;
      }
      for (int n : it->second) {
        if (type == "velocity") {
          bc[n] = kBcVelocity, ax[n] = b.real("u"), ay[n] = b.real("v");
        } else if (type == "fixed") {
          if (bc[n] != kBcVelocity) bc[n] = kBcFixed, ax[n] = ay[n] = 0.0;
        } else {  // symmetry
          if (bc[n] == kBcFree) {
            bc[n] = kBcSlide, ax[n] = nrm.first, ay[n] = nrm.second;
          } else if (bc[n] == kBcSlide) {
            const double cr = ax[n] * nrm.second - ay[n] * nrm.first;
            if (std::fabs(cr) > 1e-12) bc[n] = kBcFixed, ax[n] = ay[n] = 0.0;
          }
        }
      }
    }
    for (int n = 0; n < nn; ++n) {  // initial velocity consistent with the constraint
      if (bc[n] == kBcVelocity) hu(n) = ax[n], hv(n) = ay[n];
      else if (bc[n] == kBcFixed) hu(n) = hv(n) = 0.0;
      else if (bc[n] == kBcSlide) {
        const double un = hu(n) * ax[n] + hv(n) * ay[n];
        hu(n) -= un * ax[n], hv(n) -= un * ay[n];
      }
    }
    Kokkos::deep_copy(P.mesh.node_u, hu);
    Kokkos::deep_copy(P.mesh.node_v, hv);
    auto hbc = Kokkos::create_mirror_view(P.mesh.node_bc);
    auto hax = Kokkos::create_mirror_view(P.mesh.node_bc_ax);
    auto hay = Kokkos::create_mirror_view(P.mesh.node_bc_ay);
    for (int n = 0; n < nn; ++n) hbc(n) = bc[n], hax(n) = ax[n], hay(n) = ay[n];
    Kokkos::deep_copy(P.mesh.node_bc, hbc);
    Kokkos::deep_copy(P.mesh.node_bc_ax, hax);
    Kokkos::deep_copy(P.mesh.node_bc_ay, hay);
  }

  // gauges: the nearest node of the zone that contains the point
  std::set<std::string> gnames;
  for (const auto& g : root.child("gauges").list()) {
    Gauge G;
    G.name = g.str("name");
    if (!gnames.insert(G.name).second) g.fail("name", "duplicate gauge name '" + G.name + "'");
    G.x = g.real("x"), G.y = g.real("y");
    int zin = -1;
    for (int z = 0; z < nz && zin < 0; ++z) {
      double h = 0;
      for (int k = 0; k < 4; ++k) {
        const int a = hm.zone_nodes[4 * z + k], b = hm.zone_nodes[4 * z + ((k + 1) & 3)];
        h = std::max(h, std::hypot(hm.x[b] - hm.x[a], hm.y[b] - hm.y[a]));
      }
      if (point_in_quad(hm, z, G.x, G.y, 1e-9 * h)) zin = z;
    }
    if (zin < 0) g.fail("x", "gauge point (" + std::to_string(G.x) + ", " + std::to_string(G.y) + ") is outside the mesh");
    double bd = 1e300;
    for (int k = 0; k < 4; ++k) {
      const int n = hm.zone_nodes[4 * zin + k];
      const double d = std::hypot(hm.x[n] - G.x, hm.y[n] - G.y);
      if (d < bd) bd = d, G.node = n;
    }
    P.gauges.push_back(G);
  }

  // numerics
  const DeckNode h = root.child("hydro");
  P.hp.strength_fields = strength_fields;
  P.hp.cfl = h.real("cfl");
  P.hp.cflv = h.real("cflv");
  P.hp.q1 = h.real("q1");
  P.hp.q2 = h.real("q2");
  P.hp.q_gamma = h.real("q_gamma");
  P.hp.viscosity = h.str("viscosity") == "edge" ? 1 : 0;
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
  std::sort(P.snapshot_times.begin(), P.snapshot_times.end());
  // times after time.end are dropped (so a --set time.end=... shortens a run without editing them)
  while (!P.snapshot_times.empty() && P.snapshot_times.back() > P.t_end) P.snapshot_times.pop_back();
  P.gauge_every = o.integer("gauge_every");
  const DeckNode an = root.child("analysis");
  P.analysis.time_zero = an.real("time_zero");
  P.analysis.arrival_fraction = an.real("arrival_fraction");
  P.analysis.onset_fraction = an.real("onset_fraction");
  P.analysis.plateau_delay = an.real("plateau_delay");
  P.analysis.plateau_window = an.real("plateau_window");
  P.progress_interval = o.real("progress_interval");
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
  return P;
}

}  // namespace crush
