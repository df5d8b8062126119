// crush: the deck schema -- every key with its type, units, default, range and meaning.
// `crush keys` prints it and the deck reference (docs/deck-reference.md) is generated from it.
// Units: cm, g, us; pressure Mbar, velocity cm/us, specific energy Mbar*cm^3/g.
#include "deck/deck.hpp"

namespace crush {

namespace {
constexpr double inf = 1e300;

KeySpec sec(const std::string& p, const std::string& doc, bool required = false, bool oneof = false) {
  KeySpec s{p, KeyType::Section, "", "", -inf, inf, false, false, "", doc, required, oneof};
  return s;
}
KeySpec named(const std::string& p, const std::string& doc, bool required = false) {
  KeySpec s{p, KeyType::Named, "", "", -inf, inf, false, false, "", doc, required, false};
  return s;
}
KeySpec list(const std::string& p, const std::string& doc, bool required = false) {
  KeySpec s{p, KeyType::List, "", "", -inf, inf, false, false, "", doc, required, false};
  return s;
}
// real with default ("" = required), range [lo, hi] (open ends with lo_open/hi_open)
KeySpec real(const std::string& p, const std::string& units, const std::string& def, double lo,
             double hi, const std::string& doc, bool lo_open = false, bool hi_open = false) {
  KeySpec s{p, KeyType::Real, units, def, lo, hi, lo_open, hi_open, "", doc, def.empty(), false};
  return s;
}
KeySpec opt_real(const std::string& p, const std::string& units, double lo, double hi,
                 const std::string& doc, bool lo_open = false) {
  KeySpec s{p, KeyType::Real, units, "", lo, hi, lo_open, false, "", doc, false, false};
  return s;
}
KeySpec integer(const std::string& p, const std::string& def, double lo, double hi, const std::string& doc) {
  KeySpec s{p, KeyType::Int, "", def, lo, hi, false, false, "", doc, def.empty(), false};
  return s;
}
KeySpec choice(const std::string& p, const std::string& choices, const std::string& def, const std::string& doc) {
  KeySpec s{p, KeyType::Enum, "", def, -inf, inf, false, false, choices, doc, def.empty(), false};
  return s;
}
KeySpec text(const std::string& p, const std::string& def, const std::string& doc, bool required) {
  KeySpec s{p, KeyType::String, "", def, -inf, inf, false, false, "", doc, required, false};
  return s;
}
KeySpec reals(const std::string& p, const std::string& units, const std::string& def, double lo,
              double hi, const std::string& doc) {
  KeySpec s{p, KeyType::RealList, units, def, lo, hi, false, false, "", doc, false, false};
  return s;
}
KeySpec boolean(const std::string& p, const std::string& def, const std::string& doc) {
  KeySpec s{p, KeyType::Bool, "", def, -inf, inf, false, false, "", doc, false, false};
  return s;
}

std::vector<KeySpec> build() {
  std::vector<KeySpec> k;
  k.push_back(text("title", "", "free text describing the problem", false));
  k.push_back(choice("units", "cm-g-us", "cm-g-us",
                     "unit system of every value in the deck: cm, g, us (pressure Mbar, velocity cm/us, "
                     "specific energy Mbar*cm^3/g); the only one accepted"));
  k.push_back(choice("geometry", "planar|rz", "planar",
                     "planar: x-y per unit depth (plane strain); rz: axisymmetric, x = z along the axis, "
                     "y = r >= 0 (the line y = 0 is the axis: its nodes slide along it), masses, energies "
                     "and deposits per radian (x 2 pi for the whole body)"));

  // ---- mesh ----
  k.push_back(sec("mesh", "the mesh: exactly one generator", true, true));
  k.push_back(sec("mesh.blocks", "rectangular blocks stacked along x (flyer | plate | sample | window strips)"));
  k.push_back(real("mesh.blocks.height", "cm", "", 0, inf, "height of the strip (y extent)", true));
  k.push_back(integer("mesh.blocks.ny", "1", 1, 1e6, "zones across the height"));
  k.push_back(real("mesh.blocks.x0", "cm", "0", -inf, inf, "x of the left edge of the first block"));
  k.push_back(real("mesh.blocks.y0", "cm", "0", -inf, inf, "y of the bottom edge"));
  k.push_back(real("mesh.blocks.saltzman_skew", "", "0", 0, 1,
                   "Saltzman skew amplitude: x += a (y_max - y) sin(pi (x - x0)/L) on every node "
                   "(0 = off; the Saltzman problem uses 1 with height = L/10 and nx = 10 ny)"));
  k.push_back(list("mesh.blocks.stack", "the blocks, left to right", true));
  k.push_back(text("mesh.blocks.stack[].name", "", "block name (node sets <name>.xmin, <name>.xmax)", true));
  k.push_back(text("mesh.blocks.stack[].region", "", "region (initial state, material) of the block's zones", true));
  k.push_back(real("mesh.blocks.stack[].length", "cm", "", 0, inf, "x extent of the block", true));
  k.push_back(integer("mesh.blocks.stack[].nx", "", 1, 1e7, "zones along x"));
  k.push_back(integer("mesh.blocks.stack[].body", "0", 0, 1e6,
                      "body id: neighbouring blocks of the same body share their interface nodes; "
                      "different bodies get separate nodes (joined by the deck's `contact`, if any)"));
  k.push_back(list("mesh.blocks.stack[].bands",
                   "zones of the block whose centre lies above y_min take another region (the last band that applies "
                   "wins): e.g. an rz cell's wall around the specimen"));
  k.push_back(real("mesh.blocks.stack[].bands[].y_min", "cm", "", -inf, inf, "the band starts above this y", true));
  k.push_back(text("mesh.blocks.stack[].bands[].region", "", "the band's region", true));
  k.push_back(choice("mesh.blocks.interfaces", "contact|glued", "contact",
                     "contact: blocks of different `body` are separate bodies (meeting through the deck's "
                     "`contact` section); glued: every block shares its interface nodes, body ids ignored "
                     "(the strip is one body; the earlier model of an impact)"));
  k.push_back(sec("mesh.polar", "polar (\"pie\") mesh about the origin: cylindrical problems in planar geometry, spherical ones in rz"));
  k.push_back(real("mesh.polar.radius", "cm", "", 0, inf, "outer radius", true));
  k.push_back(real("mesh.polar.r_inner", "cm", "0", 0, inf,
                   "inner radius: 0 = a pie to the origin; > 0 = an annular sector (a thick-walled cylinder in planar, "
                   "a sphere in rz), with the node set inner"));
  k.push_back(integer("mesh.polar.nr", "", 1, 1e6, "zones along the radius"));
  k.push_back(integer("mesh.polar.ntheta", "", 1, 1e6, "zones along the angle"));
  k.push_back(real("mesh.polar.angle", "deg", "90", 0, 360, "opening angle of the pie, from the +x axis", true));
  k.push_back(text("mesh.polar.region", "", "region of every zone", true));
  k.push_back(sec("mesh.assembly",
                  "many bodies: pieces (a shape and a region) placed any number of times, translated and rotated; "
                  "each copy is a body of its own (bodies share no nodes), its zones and nodes contiguous"));
  k.push_back(list("mesh.assembly.pieces", "the pieces, in the order they are numbered", true));
  k.push_back(text("mesh.assembly.pieces[].name", "",
                   "piece name: node sets <name>.xmin/.xmax/.ymin/.ymax (one copy) or <name>[i].xmin ... (copy i)", true));
  k.push_back(text("mesh.assembly.pieces[].region", "", "region (initial state, material) of every copy's zones", true));
  k.push_back(sec("mesh.assembly.pieces[].rectangle", "a rectangle of nx x ny zones centred on the piece's origin", true));
  k.push_back(opt_real("mesh.assembly.pieces[].rectangle.length", "cm", 0, inf,
                       "x extent (required, but with packing_file: the grains' side)", true));
  k.push_back(opt_real("mesh.assembly.pieces[].rectangle.height", "cm", 0, inf,
                       "y extent (required, but with packing_file: the grains' side)", true));
  k.push_back(integer("mesh.assembly.pieces[].rectangle.nx", "1", 1, 1e7, "zones along x"));
  k.push_back(integer("mesh.assembly.pieces[].rectangle.ny", "1", 1, 1e7, "zones along y"));
  k.push_back(list("mesh.assembly.pieces[].placements", "copies of the piece, each where its origin goes"));
  k.push_back(real("mesh.assembly.pieces[].placements[].x", "cm", "0", -inf, inf, "x of the copy's origin"));
  k.push_back(real("mesh.assembly.pieces[].placements[].y", "cm", "0", -inf, inf, "y of the copy's origin"));
  k.push_back(real("mesh.assembly.pieces[].placements[].angle", "deg", "0", -360, 360,
                   "rotation of the copy about its origin, counter-clockwise"));
  k.push_back(text("mesh.assembly.pieces[].placements_file", "",
                   "more copies from a file: one 'x, y[, angle]' per line (cm, cm, deg; '#' comments, an optional "
                   "header line), relative to the deck's folder",
                   false));
  k.push_back(text("mesh.assembly.pieces[].packing_spec", "",
                   "copies from a grain packing made at setup from this `crush pack` spec (relative to the deck's "
                   "folder) and cached under <deck folder>/.crush_cache/packing_<hash of the spec>/ (a rerun does not "
                   "repack); the rectangle is then the grains' square unless given",
                   false));
  k.push_back(text("mesh.assembly.pieces[].packing_file", "",
                   "copies from a `crush pack` packing.csv (id,x,y,angle,side: cm, radians), relative to the deck's "
                   "folder; the rectangle is then the grains' square unless given",
                   false));

  k.push_back(sec("mesh.layers",
                  "bodies stacked along x with one width (flyer | plate | packed grains | window), `gap` apart, "
                  "each layer its own body (they meet through the deck's `contact`); node sets <layer>.xmin/.xmax/"
                  ".ymin/.ymax (grains: <layer>[i].xmin ...), ymin / ymax (every rectangle layer's nodes on y = 0 / "
                  "y = width), walls (every side-wall node)"));
  k.push_back(real("mesh.layers.width", "cm", "", 0, inf, "y extent of every layer (and of the packing box)", true));
  k.push_back(real("mesh.layers.gap", "cm", "1e-4", 0, inf,
                   "x gap between neighbouring layers at t = 0 (contact needs them apart; 1 um closes in 0.003 us at 295 m/s)"));
  k.push_back(real("mesh.layers.x0", "cm", "0", -inf, inf, "x of the first layer's left edge"));
  k.push_back(list("mesh.layers.stack", "the layers, left to right", true));
  k.push_back(text("mesh.layers.stack[].name", "", "layer name (its body name and node-set prefix)", true));
  k.push_back(text("mesh.layers.stack[].region", "", "region (initial state, material) of the layer's zones", true));
  k.push_back(opt_real("mesh.layers.stack[].length", "cm", 0, inf, "x extent of a rectangle layer (packed: the packing's)", true));
  k.push_back(real("mesh.layers.stack[].zone", "cm", "0.0025", 0, inf,
                   "a rectangle layer's zone size: nx = round(length/zone), ny = round(width/zone)", true));
  k.push_back(integer("mesh.layers.stack[].zones_per_side", "4", 1, 1000, "a packed layer: zones along each grain's side"));
  k.push_back(text("mesh.layers.stack[].packing_file", "",
                   "a packed layer from a `crush pack` packing.csv (relative to the deck's folder; its box must be "
                   "[0, packing_length] x [0, width])", false));
  k.push_back(real("mesh.layers.stack[].packing_length", "cm", "0.4", 0, inf, "with packing_file: the packing box's length", true));
  k.push_back(sec("mesh.layers.stack[].packing",
                  "a packed layer made at setup (simulated dry pluviation, `crush pack`'s keys but the width, which is "
                  "mesh.layers.width) and cached under <deck folder>/.crush_cache/packing_<hash>/; grain x = 0 on the "
                  "layer's left edge (the floor the grains were rained onto)"));
  k.push_back(real("mesh.layers.stack[].packing.length", "cm", "0.4", 0, 100, "the specimen along x (the paper's 4 mm)", true));
  k.push_back(real("mesh.layers.stack[].packing.grain", "cm", "0.012", 0, 10, "the grains' equivalent diameter (0.120 mm)", true));
  k.push_back(choice("mesh.layers.stack[].packing.equivalent", "area|side", "area",
                     "area: the square has the circle's area (side d sqrt(pi)/2); side: side = d"));
  k.push_back(real("mesh.layers.stack[].packing.porosity", "", "0.27", 0, 1, "2D porosity target (the paper's 0.27)", true, true));
  k.push_back(opt_real("mesh.layers.stack[].packing.porosity_3d", "", 0, 1,
                       "instead of porosity: a 3D porosity mapped by the paper's Eq. 3 (0.35 -> 0.265)", true));
  k.push_back(reals("mesh.layers.stack[].packing.range_3d", "", "0.0,0.66", 0, 1, "Eq. 3: the 3D porosity range"));
  k.push_back(reals("mesh.layers.stack[].packing.range_2d", "", "0.0,0.5", 0, 1, "Eq. 3: the 2D porosity range"));
  k.push_back(real("mesh.layers.stack[].packing.friction", "", "0.3", 0, 10, "grain friction during deposition only"));
  k.push_back(real("mesh.layers.stack[].packing.restitution", "", "0", 0, 1, "restitution during deposition"));
  k.push_back(real("mesh.layers.stack[].packing.press", "", "0.05", 0, 1000,
                   "light compression: piston pressure in units of the bed's weight per width"));
  k.push_back(real("mesh.layers.stack[].packing.contact_gap", "", "0.05", 0, 1,
                   "coordination: grains closer than this fraction of a side touch (thinning removes the most coordinated)"));
  k.push_back(integer("mesh.layers.stack[].packing.seed", "1", 0, 4294967295.0, "random seed of the pluviation (one packing = one sample)"));
  k.push_back(integer("mesh.layers.stack[].packing.max_steps", "20000", 1, 1e8, "Box2D steps allowed for the deposition"));
  k.push_back(sec("mesh.layers.side_walls",
                  "two fixed bodies along y = -gap and y = width + gap over the packed layers: frictionless walls "
                  "through contact, the grains' symmetry planes (give the deck `boundaries: {nodes: walls, type: fixed}`)"));
  k.push_back(text("mesh.layers.side_walls.region", "", "the walls' region", true));
  k.push_back(real("mesh.layers.side_walls.thickness", "cm", "0.01", 0, inf, "wall thickness (y)", true));
  k.push_back(real("mesh.layers.side_walls.zone", "cm", "0.005", 0, inf, "wall zone size", true));
  k.push_back(real("mesh.layers.side_walls.overhang", "cm", "0.15", 0, inf,
                   "how far the walls reach past the packed layers along x: more than the face and the backing "
                   "move in the run (grains must not squeeze out around a wall's end)"));

  // ---- materials ----
  k.push_back(named("materials", "materials by name", true));
  k.push_back(sec("materials.*.eos", "equation of state: exactly one model", true, true));
  k.push_back(sec("materials.*.eos.ideal_gas", "gamma-law gas, p = (gamma-1) rho e"));
  k.push_back(real("materials.*.eos.ideal_gas.gamma", "", "1.4", 1, 10, "ratio of specific heats", true));
  k.push_back(sec("materials.*.eos.mie_gruneisen",
                  "Mie-Grueneisen on a linear Us = c0 + s up Hugoniot, rho Gamma = rho0 Gamma0"));
  k.push_back(real("materials.*.eos.mie_gruneisen.rho0", "g/cm^3", "", 0, inf, "reference density", true));
  k.push_back(real("materials.*.eos.mie_gruneisen.c0", "cm/us", "", 0, inf, "bulk sound speed (Hugoniot intercept)", true));
  k.push_back(real("materials.*.eos.mie_gruneisen.s", "", "", 0, 10, "Hugoniot slope dUs/dup"));
  k.push_back(real("materials.*.eos.mie_gruneisen.gamma0", "", "", 0, 10, "Grueneisen parameter at rho0", true));

  k.push_back(sec("materials.*.porous", "porous model wrapped around the EOS above (the solid): at most one", false, true));
  k.push_back(sec("materials.*.porous.menikoff_kober",
                  "Menikoff-Kober P-alpha: P = chi P_s(chi V, e - B(chi)), equilibrium "
                  "P_s V_s = P_ref v_ref - P_c v_ref ln((1-chi)/(1-chi_ref)), implicit chi solve per zone"));
  k.push_back(real("materials.*.porous.menikoff_kober.P_c", "Mbar", "", 0, inf,
                   "compaction pressure scale ('crush-out pressure'; paper 1.18e-3)", true));
  k.push_back(real("materials.*.porous.menikoff_kober.chi_ref", "", "", 0, 1,
                   "reference solid fraction (initial, = 1 - porosity; paper 0.65)", true, true));
  k.push_back(real("materials.*.porous.menikoff_kober.P_ref", "Mbar", "1e-6", 0, inf,
                   "reference solid pressure (paper 1e-6: atmospheric)"));
  k.push_back(real("materials.*.porous.menikoff_kober.v_ref", "cm^3/g", "0", 0, inf,
                   "reference solid specific volume in the compaction law; 0 = 1/rho0 of the solid EOS "
                   "(the paper's 0.633 is 1/1.5805 rounded; the initial state never depends on it)"));
  k.push_back(boolean("materials.*.porous.menikoff_kober.reversible", "false",
                      "false: irreversible compaction (chi never decreases, unloading at frozen chi); "
                      "true: chi follows equilibrium both ways"));
  k.push_back(real("materials.*.porous.menikoff_kober.tolerance", "", "1e-13", 0, 1e-3,
                   "Newton stop: |F(chi)| <= tolerance * g(chi)", true));
  k.push_back(integer("materials.*.porous.menikoff_kober.max_iterations", "60", 1, 1000,
                      "iteration cap; a zone that does not converge stops the run"));
  k.push_back(real("materials.*.porous.menikoff_kober.relaxation_time", "us", "0", 0, 1e3,
                   "rate-dependent compaction: chi relaxes toward its equilibrium, dchi/dt = (chi_eq - chi)/tau, "
                   "integrated exactly over each step (stable for any dt/tau); 0 = rate independent "
                   "(equilibrium every step, bit for bit the model without the key). The non-equilibrium "
                   "response is MK's frozen one (the solid at fixed chi): see docs/models.md on the precursor"));
  k.push_back(sec("materials.*.porous.p_alpha",
                  "classical P-alpha (Herrmann, Carroll-Holt): P = P_s(alpha rho, e)/alpha, alpha on a crush curve"));
  k.push_back(real("materials.*.porous.p_alpha.alpha0", "", "", 1, inf, "initial distension rho_s/rho", true));
  k.push_back(real("materials.*.porous.p_alpha.P_e", "Mbar", "0", 0, inf, "elastic limit: compaction starts above it"));
  k.push_back(real("materials.*.porous.p_alpha.P_sat", "Mbar", "", 0, inf, "pressure of full compaction (alpha = 1)", true));
  k.push_back(choice("materials.*.porous.p_alpha.curve", "linear|quadratic", "linear",
                     "crush curve: linear (paper Eq. S1) or Herrmann's quadratic"));
  k.push_back(real("materials.*.porous.p_alpha.tolerance", "", "1e-13", 0, 1e-3,
                   "Newton stop: |alpha - alpha_c(P)| <= tolerance * alpha", true));
  k.push_back(integer("materials.*.porous.p_alpha.max_iterations", "60", 1, 1000, "iteration cap"));
  k.push_back(real("materials.*.porous.p_alpha.relaxation_time", "us", "0", 0, 1e3,
                   "rate-dependent compaction: chi = 1/alpha relaxes toward the crush curve's value, "
                   "dchi/dt = (chi_eq - chi)/tau; 0 = rate independent"));

  k.push_back(sec("materials.*.strength", "deviatoric strength: hypoelastic (Jaumann rate) with J2 radial return"));
  k.push_back(real("materials.*.strength.shear_modulus", "Mbar", "", 0, inf, "shear modulus G", true));
  k.push_back(sec("materials.*.strength.yield", "yield model: exactly one", true, true));
  k.push_back(sec("materials.*.strength.yield.constant", "elastic-perfectly plastic: Y = Y0"));
  k.push_back(real("materials.*.strength.yield.constant.Y0", "Mbar", "", 0, inf, "yield stress"));
  k.push_back(sec("materials.*.strength.yield.linear_hardening", "Y = min(Y0 + H eps_p, Y_max)"));
  k.push_back(real("materials.*.strength.yield.linear_hardening.Y0", "Mbar", "", 0, inf, "initial yield stress"));
  k.push_back(real("materials.*.strength.yield.linear_hardening.H", "Mbar", "", 0, inf, "hardening modulus dY/d eps_p"));
  k.push_back(real("materials.*.strength.yield.linear_hardening.Y_max", "Mbar", "1e300", 0, inf, "largest yield stress"));
  k.push_back(sec("materials.*.strength.yield.pressure_sigmoid",
                  "the paper's Eq. 4: Y(P) = a + b / (1 + exp(-(P - c)/d)), P the zone's bulk pressure"));
  k.push_back(real("materials.*.strength.yield.pressure_sigmoid.a", "Mbar", "0", -inf, inf, "baseline yield (paper 0)"));
  k.push_back(real("materials.*.strength.yield.pressure_sigmoid.b", "Mbar", "", 0, inf, "sigmoid height (paper 0.132)"));
  k.push_back(real("materials.*.strength.yield.pressure_sigmoid.c", "Mbar", "", -inf, inf,
                   "transition pressure (paper text 1.9e-3, supplementary table 1.9e-6)"));
  k.push_back(real("materials.*.strength.yield.pressure_sigmoid.d", "Mbar", "", 0, inf,
                   "transition width (paper 1e-4)", true));

  // ---- regions ----
  k.push_back(named("regions", "initial state per region (the mesh names the regions)", true));
  k.push_back(text("regions.*.material", "", "material of the region (a key of `materials`)", true));
  k.push_back(opt_real("regions.*.rho", "g/cm^3", 0, inf,
                       "initial (bulk) density; required unless the material is porous, where the "
                       "default is chi rho0 of the solid", true));
  k.push_back(opt_real("regions.*.p", "Mbar", -inf, inf, "initial pressure (give p or e, not both; default p = 0)"));
  k.push_back(opt_real("regions.*.e", "Mbar*cm^3/g", -inf, inf, "initial specific internal energy"));
  k.push_back(opt_real("regions.*.chi", "", 0, 1,
                       "initial solid fraction of a porous material (default: chi_ref, or 1/alpha0)", true));
  k.push_back(reals("regions.*.velocity", "cm/us", "0,0", -inf, inf, "initial velocity [u, v]"));
  k.push_back(real("regions.*.radial_velocity", "cm/us", "0", -inf, inf,
                   "added initial velocity along the unit vector from the origin (negative = inward)"));
  k.push_back(real("regions.*.expansion_rate", "1/us", "0", -inf, inf,
                   "added homologous initial velocity alpha (x, y) about the origin: a uniform expansion (> 0) or "
                   "compression (< 0); in rz the spherical one (u_z = alpha z, u_r = alpha r)"));

  // ---- initial conditions ----
  k.push_back(sec("initial", "extra initial conditions"));
  k.push_back(list("initial.energy_deposits", "energy added to the zone whose centre is nearest a point"));
  k.push_back(real("initial.energy_deposits[].x", "cm", "", -inf, inf, "point x"));
  k.push_back(real("initial.energy_deposits[].y", "cm", "", -inf, inf, "point y"));
  k.push_back(real("initial.energy_deposits[].radius", "cm", "0", 0, inf,
                   "0: all into the zone whose centre is nearest the point; > 0: into every zone whose centre lies "
                   "within this distance of it, at one specific energy (a blast source a few zones across)"));
  k.push_back(real("initial.energy_deposits[].energy", "Mbar*cm^3/cm", "", 0, inf,
                   "energy added to that zone: per cm of depth (planar), per radian (rz: x 2 pi for the whole body)"));

  // ---- boundaries ----
  k.push_back(list("boundaries", "boundary conditions on named node sets (unlisted nodes are free surfaces)"));
  k.push_back(text("boundaries[].nodes", "", "node set: xmin xmax ymin ymax, <block>.xmin/.xmax, polar "
                   "theta_min theta_max outer origin, or an assembly piece's <piece>.xmin ... / <piece>[i].xmin ...", true));
  k.push_back(choice("boundaries[].type", "symmetry|free|velocity|fixed|pressure", "",
                     "symmetry: no normal velocity (reflecting plane); velocity: prescribed (piston); fixed: u = v = 0; "
                     "pressure: a pressure p on the set's boundary edges (ramped over `ramp`)"));
  k.push_back(real("boundaries[].p", "Mbar", "0", -inf, inf, "the pressure (type pressure; < 0: a tension)"));
  k.push_back(real("boundaries[].ramp", "us", "0", 0, inf,
                   "type pressure: the pressure rises linearly from 0 over this time (0: applied at once)"));
  k.push_back(real("boundaries[].u", "cm/us", "0", -inf, inf, "prescribed x velocity (type velocity)"));
  k.push_back(real("boundaries[].v", "cm/us", "0", -inf, inf, "prescribed y velocity (type velocity)"));

  // ---- contact ----
  k.push_back(sec("contact",
                  "frictionless node-to-segment contact between bodies (the section's presence turns it on; "
                  "kernels/contact/contact.hpp): every boundary node against every other body's segments, both ways"));
  k.push_back(choice("contact.type", "frictionless", "frictionless", "contact model (friction: later)"));
  k.push_back(list("contact.pairs", "the body pairs that touch; none listed = every body against every other"));
  k.push_back(text("contact.pairs[].a", "", "a body name: a block's name (its body), an assembly piece's name "
                                            "(all its copies) or <piece>[i] (one copy)", true));
  k.push_back(text("contact.pairs[].b", "", "the other body name (may equal a: the copies of one piece among themselves)", true));
  k.push_back(real("contact.capture", "cm", "0", 0, inf,
                   "capture distance: node-segment pairs closer than this are enforced; 0 = half the shortest "
                   "segment at setup"));
  k.push_back(integer("contact.search_every", "4", 1, 1000,
                      "cycles between candidate searches; the search margin covers them (2 v_rel k dt 1.2^k, v_rel half "
                      "the diagonal of the nodes' velocity box), and a search also runs at once when a node has moved "
                      "half the margin since the last (a Verlet skin: no contact is missed). Default 4: bit-identical "
                      "results to every cycle on the grain compaction, 3.3x less search time"));
  k.push_back(integer("contact.iterations", "8", 1, 1000,
                      "sweeps over the pairs per cycle, at most, for the impulses and again for the rebound (fewer "
                      "once converged: sweep_tolerance, rebound_tolerance). 8 with the accelerated solver leaves the "
                      "grain decks' overlaps no deeper than 12 Jacobi sweeps did (the default before the accelerated "
                      "solver; docs/contact.md)"));
  k.push_back(real("contact.sweep_tolerance", "", "0", 0, 1,
                   "the sweeps stop once every pair is within this fraction of the capture distance of its target "
                   "(a pushing pair's gap at its target, an idle one not short of it; the rebound has its own: "
                   "rebound_tolerance); 0 = always `iterations` sweeps (the results before it existed, bit for "
                   "bit), the default: measured with the Jacobi sweeps on the mesoscale case (12 us, 3 x 3, 2026-12-21), 1e-3 stops the rebound after ~3.6 "
                   "sweeps but the Jacobi sweeps still need all 12 on average (11.4) and a node sinks 6.5 um into "
                   "a grain by 12 us (0.12 um with 12 sweeps); 1e-4 keeps the overlap (0.13 um) and saves nothing "
                   "(12 and 8 sweeps)"));
  k.push_back(real("contact.rebound_tolerance", "", "1e-3", 0, 1,
                   "the rebound's sweeps stop once no bouncing pair's residual normal velocity would move its gap by "
                   "more than this fraction of the capture distance in a step; 0 = always `iterations` sweeps. "
                   "Default 1e-3: with the accelerated sweeps the mesoscale case takes 3.5 rebound sweeps a step, "
                   "as many cycles and no deeper overlap, 11% faster (with the Jacobi sweeps it cost cycles and "
                   "moved the transmitted onset 0.08 us; docs/contact.md)"));
  k.push_back(choice("contact.solver", "jacobi|accelerated", "accelerated",
                     "kinematic method: how its sweeps iterate. jacobi: relaxed Jacobi on each pair's own inverse "
                     "mass (relaxation); accelerated: projected steps on each pair's Gershgorin row sum with "
                     "Nesterov's momentum between sweeps (FISTA), which reaches a given residual in fewer sweeps "
                     "(the default: 8 + 8 of them hold the mesoscale case's overlaps and onsets as 12 + 12 Jacobi "
                     "sweeps did, 12% faster; docs/contact.md)"));
  k.push_back(real("contact.relaxation", "", "0.5", 0, 1,
                   "Jacobi relaxation (0.5 splits a contact seen from both bodies exactly in one sweep)", true));
  k.push_back(real("contact.recovery_speed", "cm/us", "0", 0, inf,
                   "how fast an overlap left at a step's start is taken out (0: kept, only new approach is stopped; "
                   "a dense pack, where the Jacobi sweeps leave a residual every step, needs a few m/s or its "
                   "overlaps ratchet up; the energy that puts in is in the contact work)"));
  k.push_back(integer("contact.max_candidates", "8", 1, 1024,
                      "candidate segments per node; more within reach stops the run (never a dropped contact)"));
  k.push_back(real("contact.dt_fraction", "", "0.25", 0, 1,
                   "contact dt vote: no pair closes more than this fraction of its segment in one step", true));
  k.push_back(choice("contact.method", "kinematic|penalty", "kinematic",
                     "kinematic: impulses that put each pair at its target gap on the predicted positions, sweeps "
                     "(solver, iterations) and a rebound pass; penalty: one pass, a damped spring per "
                     "overlapping pair no stiffer than the master zone (penalty_scale, penalty_damping; docs/contact.md)"));
  k.push_back(real("contact.penalty_scale", "", "1.0", 0, 1,
                   "penalty stiffness K = scale * rho c^2 * L^2 / A of the master zone (segment length L, zone area A): "
                   "<= 1 keeps the spring no stiffer than the zone, so the CFL step stands", true));
  k.push_back(real("contact.penalty_damping", "", "0.5", 0, 2,
                   "penalty damping as a fraction of critical, 2 zeta sqrt(K m), on the pair's end-of-step closing "
                   "speed, implicit for the pair (removes the node-level ping-pong; stable for any zeta)"));
  k.push_back(real("contact.penalty_dt_bound", "", "1.5", 0, 1.9,
                   "penalty stiffness cap: K <= (bound / (cfl tau))^2 / W, tau the master zone's crossing time, W the "
                   "pair's Gershgorin sum of inverse masses, so sqrt(K W) dt <= bound whatever the step (the "
                   "half-step spring is stable below 2; 1.9 was measured to ring on the flyer-plate impact)", true));
  k.push_back(real("contact.overlap_tolerance", "", "0.1", 0, 1,
                   "the overlap summary.json accepts (\"overlap\": every snapshot checked geometrically, independently of "
                   "the contact kernel), as a fraction of the shortest boundary segment at t = 0"));

  // ---- gauges ----
  k.push_back(list("gauges", "Lagrangian velocity gauges: the node nearest each point (or a node set's mean), followed in time"));
  k.push_back(text("gauges[].name", "", "gauge name (a column of gauges.csv)", true));
  k.push_back(opt_real("gauges[].x", "cm", -inf, inf, "initial x of the gauge point (required without `nodes`)"));
  k.push_back(opt_real("gauges[].y", "cm", -inf, inf, "initial y of the gauge point (required without `nodes`)"));
  k.push_back(text("gauges[].nodes", "",
                   "a node set (e.g. face.xmax): the gauge is its node nearest (x, y) (a coordinate not given: the "
                   "set's centroid), or with average: line the set's mean", false));
  k.push_back(opt_real("gauges[].reference_onset", "us", 0, inf,
                       "the plateau onset this gauge should show (the paper's or an experiment's, after "
                       "analysis.time_zero): summary.json reports crush's beside it and the gauge plots mark both"));
  k.push_back(choice("gauges[].average", "point|line", "point",
                     "point: one node; line: the trapezoid-weighted mean velocity over the node set (a magnetic "
                     "gauge averages over its length)"));

  // ---- histories (tracers) ----
  k.push_back(list("histories", "Lagrangian tracer histories (CTH tracers, LS-DYNA history output): one field at "
                                "points that move with the material, every N cycles, into histories.h5"));
  k.push_back(text("histories[].name", "", "history name (a group of histories.h5)", true));
  k.push_back(choice("histories[].field", "p|rho|e|q|chi|s_xx|s_yy|s_xy|eps_p|sigma_xx|sigma_yy|u|v", "p",
                     "the field: a zone's (pressure, density, energy, viscosity, solid fraction, deviatoric stress, "
                     "plastic strain, Cauchy stress sigma = s - p - q, tension positive) or a node's velocity u, v"));
  k.push_back(opt_real("histories[].x", "cm", -inf, inf, "initial x of a single point"));
  k.push_back(opt_real("histories[].y", "cm", -inf, inf, "initial y of a single point"));
  k.push_back(sec("histories[].line", "points evenly spaced on a segment at t = 0 (those in no zone, a pore, are left out)"));
  k.push_back(reals("histories[].line.from", "cm", "", -inf, inf, "first point [x, y]"));
  k.push_back(reals("histories[].line.to", "cm", "", -inf, inf, "last point [x, y]"));
  k.push_back(integer("histories[].line.points", "100", 1, 100000, "points on the segment, ends included"));
  k.push_back(integer("histories[].every", "10", 1, 1e9, "sample every N cycles (and at t = 0 and the end)"));

  // ---- hydro ----
  k.push_back(sec("hydro", "numerical parameters of the hydro scheme"));
  k.push_back(real("hydro.cfl", "", "0.6", 0, 1, "Courant number on the zone length and sound speed", true));
  k.push_back(real("hydro.cflv", "", "0.1", 0, 1, "largest relative zone volume change per step", true));
  k.push_back(real("hydro.growth", "", "1.2", 1, 10, "largest dt growth factor per step"));
  k.push_back(choice("hydro.viscosity", "tensor|edge", "tensor",
                     "artificial viscosity: Campbell-Shashkov tensor or Caramana-Shashkov-Whalen edge"));
  k.push_back(boolean("hydro.edge_limiter", "true",
                      "edge viscosity: Caramana-Shashkov-Whalen's limiter (off where the velocity jump varies smoothly "
                      "from edge to edge: uniform compression, ramps), so it acts on shocks only"));
  k.push_back(choice("hydro.rz_mass", "radius|area", "radius",
                     "rz only: the mass a node off the axis accelerates with: radius = m_V / r (its true mass over "
                     "its radius; robust for point blasts on the axis), area = its area mass sum rho A_c (PENNANT's; "
                     "keeps spherical symmetry on polar meshes for either viscosity, fails a point blast at the origin)"));
  k.push_back(real("hydro.q1", "", "0.1", 0, 10, "linear viscosity coefficient"));
  k.push_back(real("hydro.q2", "", "1.0", 0, 10, "quadratic viscosity coefficient"));
  k.push_back(real("hydro.q_gamma", "", "1.6666666666666667", 1, 10,
                   "gamma in the (gamma+1)/4 factor of the quadratic viscosity"));
  k.push_back(real("hydro.hourglass", "", "0.5", 0, 10, "sub-zonal pressure (hourglass) coefficient; 0 = off"));
  k.push_back(real("hydro.hourglass_cs_min", "cm/us", "0", 0, inf,
                   "sound-speed floor in the sub-zonal pressure (cold gases, e.g. Noh)"));

  // ---- time ----
  k.push_back(sec("time", "time control", true));
  k.push_back(real("time.end", "us", "", 0, inf, "stop time", true));
  k.push_back(real("time.dt_init", "us", "0", 0, inf, "first dt; 0 = 0.1 of the initial CFL estimate"));
  k.push_back(real("time.dt_max", "us", "1e300", 0, inf, "largest dt", true));
  k.push_back(real("time.dt_min", "us", "1e-12", 0, inf,
                   "dt floor: the run stops with a failure if dt collapses below it"));
  k.push_back(integer("time.max_cycles", "100000000", 1, 2e9, "stop after this many cycles"));

  // ---- output ----
  k.push_back(sec("output", "what the run writes besides summary.json, final_zones.csv and gauges.csv"));
  k.push_back(reals("output.snapshot_times", "us", "", 0, inf,
                    "times of HDF5 field snapshots (fields.xdmf opens them in ParaView); the final "
                    "state is always written; times after time.end are ignored"));
  k.push_back(real("output.snapshot_every", "us", "0", 0, inf,
                   "also a snapshot every this many us (0 = off), merged with snapshot_times"));
  k.push_back(integer("output.gauge_every", "1", 1, 1e9, "record the gauges every N cycles"));
  k.push_back(real("output.progress_interval", "s", "5", 0, inf,
                   "wall seconds between one-line progress reports on stderr (0 = never)"));

  // ---- checkpoint / restart ----
  k.push_back(sec("checkpoint", "HDF5 checkpoints in <out>/checkpoints/ckpt_<cycle>.h5; `crush run --restart FILE|DIR` "
                                "goes on bit-identically"));
  k.push_back(integer("checkpoint.every_cycles", "0", 0, 2e9, "write a checkpoint every N cycles (0 = off)"));
  k.push_back(real("checkpoint.every_seconds", "s", "0", 0, inf,
                   "write a checkpoint every this many seconds of wall-clock time (0 = off)"));
  k.push_back(integer("checkpoint.keep", "2", 1, 1e6, "periodic checkpoints kept; older ones are deleted"));
  k.push_back(boolean("checkpoint.at_end", "false",
                      "also write one when the run ends (so it can be extended with --restart --set time.end=...)"));
  k.push_back(boolean("checkpoint.on_signal", "true",
                      "on SIGINT/SIGTERM write a checkpoint and the outputs so far, then stop with exit 128+signal "
                      "(a second signal kills at once)"));
  // ---- fault injection (tests of the failure diagnostics) ----
  k.push_back(sec("debug", "fault injection, for testing that failures are caught and reported"));
  k.push_back(integer("debug.inject_nan_cycle", "0", 0, 2e9, "after this cycle write a NaN into one value (0 = off)"));
  k.push_back(choice("debug.inject_nan_field", "node_u|node_x|zone_e|zone_s_xx", "node_u", "the field that gets the NaN"));
  k.push_back(integer("debug.inject_nan_index", "0", 0, 2e9, "the node or zone that gets the NaN"));
  // ---- analysis ----
  k.push_back(sec("analysis", "how summary.json derives the gauge metrics (see docs/validation.md, 'Run metrics')"));
  k.push_back(real("analysis.time_zero", "us", "0", -inf, inf,
                   "simulation time reported as t = 0 in metrics and plots (the run starts at impact, "
                   "simulation time 0)"));
  k.push_back(real("analysis.arrival_fraction", "", "0.5", 0, 1,
                   "arrival: first time u >= this fraction of max(u) (the half-rise time: independent "
                   "of how wide the viscosity spreads the front)", true));
  k.push_back(real("analysis.onset_fraction", "", "0.95", 0, 1,
                   "plateau onset: first time u >= this fraction of the plateau", true));
  k.push_back(real("analysis.plateau_delay", "us", "0.3", 0, inf,
                   "the plateau window starts this long after the arrival"));
  k.push_back(real("analysis.plateau_window", "us", "1.0", 0, inf,
                   "the plateau is the median of u over this window (the first plateau after arrival)", true));
  k.push_back(real("analysis.pre_arrival_margin", "us", "0.5", 0, inf,
                   "the pre-arrival fluctuation window [time_zero, arrival - this] (rms and max |u| in summary.json)"));
  return k;
}
}  // namespace

const std::vector<KeySpec>& deck_schema() {
  static const std::vector<KeySpec> s = build();
  return s;
}

}  // namespace crush
