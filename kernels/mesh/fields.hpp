// crush: every state field declared once. Each list below is an X-macro: one line per field with
// its member name, entity, checkpoint name, snapshot name, units, flags, initial value and meaning.
// The state structs (mesh.hpp, hydro_state.hpp) generate their members from these lists, their
// allocation iterates over them, and so do the checkpoint (drivers/io/checkpoint.cpp), the snapshot
// writer and its XDMF index (drivers/io/output.cpp) and the field table in docs/deck-reference.md
// (`crush fields`). A new field is one new line here, nothing else.
//
// X(type, member, entity, checkpoint_name, snapshot_name, units, flags, init, doc)
//   entity: Node | Zone | Corner (the extent: num_nodes, num_zones, 4 num_zones)
//   checkpoint_name: the dataset in a checkpoint ("" with no kCkpt flag)
//   snapshot_name: the dataset (and ParaView attribute) in snap_NNNNN.h5, "" = not written
//   flags: kCkpt saved and restored by a checkpoint; kCompare saved and, on restart, required to
//          equal what the deck builds (set at setup, never changed by the cycle)
#pragma once
#include <vector>

#include "core/types.hpp"

namespace crush {

enum FieldFlag : unsigned { kFieldNone = 0, kCkpt = 1, kCompare = 2 };
enum class Entity : int { Node = 0, Zone = 1, Corner = 2 };

// The node state: positions, velocities, masses, the node forces of the node phase, and the
// boundary condition of each node (NodeBc, mesh.hpp).
#define CRUSH_NODE_FIELDS(X)                                                                                      \
  X(Real, node_x, Node, "nodes/x", "", "cm", kCkpt, 0, "position x")                                              \
  X(Real, node_y, Node, "nodes/y", "", "cm", kCkpt, 0, "position y")                                              \
  X(Real, node_u, Node, "nodes/u", "node_u", "cm/us", kCkpt, 0, "velocity x (end of step)")                       \
  X(Real, node_v, Node, "nodes/v", "node_v", "cm/us", kCkpt, 0, "velocity y (end of step)")                       \
  X(Real, node_ubar, Node, "nodes/ubar", "", "cm/us", kCkpt, 0, "step-averaged velocity x, (u_0 + u)/2")          \
  X(Real, node_vbar, Node, "nodes/vbar", "", "cm/us", kCkpt, 0, "step-averaged velocity y")                       \
  X(Real, node_mass, Node, "nodes/mass", "", "g/cm", kCompare, 0,                                                   \
    "mass per unit depth (planar) or per radian (rz): the sum of its corner masses (rz: 0 on the axis)")                               \
  X(Real, node_mass_a, Node, "", "", "g/cm", kFieldNone, 0,                                                        \
    "the mass the node accelerates with: node_mass itself (planar; the same View); rz: node_mass / r at the "     \
    "half step, on the axis the area mass sum_c rho_z A_c (recomputed every step)")                                    \
  X(int, node_rz_area, Node, "", "", "", kFieldNone, 0,                                                          \
    "rz: 1 where the node accelerates with its area mass (the axis, a free surface, a wall along z: where its "   \
    "control volume is not centred on its radius), 0 where with node_mass / r (set at setup)")                    \
  X(Real, node_w, Node, "", "", "cm", kFieldNone, 0,                                                               \
    "rz: node_mass / node_mass_a (the node's half-step radius, 0 on the axis): the weight of its work in the "    \
    "energy update (unused in planar)")          \
  X(Real, node_fx, Node, "", "", "Mbar cm", kFieldNone, 0,                                                         \
    "force x of the node phase: corner sum plus contributors (recomputed every step)")                             \
  X(Real, node_fy, Node, "", "", "Mbar cm", kFieldNone, 0, "force y of the node phase")                           \
  X(int, node_bc, Node, "mesh/node_bc", "", "", kCompare, 0, "boundary condition kind (NodeBc)")                  \
  X(Real, node_bc_ax, Node, "nodes/bc_ax", "", "", kCkpt, 0, "slide: plane normal x; velocity: prescribed u")      \
  X(Real, node_bc_ay, Node, "nodes/bc_ay", "", "", kCkpt, 0, "slide: plane normal y; velocity: prescribed v")

// The corner state (corner c = 4 z + k).
#define CRUSH_CORNER_FIELDS(X)                                                                                    \
  X(Real, corner_mass, Corner, "corners/mass", "", "g/cm", kCompare, 0, "fixed sub-zonal mass (hourglass control)")  \
  X(Real, corner_mass_a, Corner, "", "", "g/cm^2", kFieldNone, 0,                                                  \
    "rz: the corner's area-weighted mass rho_z A_c at the half step (unused in planar)")                           \
  X(Real, corner_psi, Corner, "", "", "", kFieldNone, 0,                                                        \
    "edge viscosity limiter psi of the zone's edge k (node k to k+1), 0 = full viscosity (edge limiter only)")     \
  X(Real, corner_fx, Corner, "corners/fx", "", "Mbar cm", kCkpt, 0, "force x of the zone on the corner's node")    \
  X(Real, corner_fy, Corner, "corners/fy", "", "Mbar cm", kCkpt, 0, "force y of the zone on the corner's node")

// The zone state: hydro, porous and strength state.
#define CRUSH_ZONE_FIELDS(X)                                                                                      \
  X(int, zone_mat, Zone, "mesh/zone_material", "", "", kCompare, 0, "material index")                             \
  X(Real, zone_mass, Zone, "zones/mass", "", "g/cm", kCompare, 0, "mass per unit depth (planar) or per radian (rz), fixed")                     \
  X(Real, zone_area, Zone, "zones/area", "", "cm^2", kCkpt, 0, "volume per unit depth (planar) or per radian (rz), end of step")              \
  X(Real, zone_rho, Zone, "zones/rho", "rho", "g/cm^3", kCkpt, 0, "density")                                      \
  X(Real, zone_e, Zone, "zones/e", "e", "Mbar cm^3/g", kCkpt, 0, "specific internal energy")                      \
  X(Real, zone_p, Zone, "zones/p", "p", "Mbar", kCkpt, 0, "pressure")                                             \
  X(Real, zone_cs, Zone, "zones/cs", "cs", "cm/us", kCkpt, 0, "sound speed of the dt and viscosity (frozen)")     \
  X(Real, zone_dpdrho, Zone, "zones/dpdrho", "", "Mbar cm^3/g", kCkpt, 0,                                          \
    "dp/drho along the zone's path, for the half-step pressure")                                                   \
  X(Real, zone_q, Zone, "zones/q", "q", "Mbar", kCkpt, 0, "artificial viscosity (scalar measure)")                \
  X(Real, zone_du, Zone, "zones/du", "", "cm/us", kCkpt, 0, "velocity scale of the viscosity, for dt")            \
  X(Real, zone_chi, Zone, "zones/chi", "chi", "", kCkpt, 1, "solid fraction (1: not porous)")                     \
  X(Real, zone_chi_lag, Zone, "zones/chi_lag", "chi_lag", "", kCkpt, 0,                                           \
    "chi - chi_eq: how far rate-dependent compaction lags equilibrium (0 without relaxation)")                     \
  X(int, zone_iters, Zone, "zones/iters", "", "", kCkpt, 0, "iterations of the last porous solve")                \
  X(int, zone_iters_max, Zone, "zones/iters_max", "", "", kCkpt, 0, "most iterations of any porous solve")        \
  X(Real, zone_sxx, Zone, "zones/s_xx", "s_xx", "Mbar", kCkpt, 0, "deviatoric stress xx")                         \
  X(Real, zone_syy, Zone, "zones/s_yy", "s_yy", "Mbar", kCkpt, 0, "deviatoric stress yy")                         \
  X(Real, zone_sxy, Zone, "zones/s_xy", "s_xy", "Mbar", kCkpt, 0, "deviatoric stress xy")                         \
  X(Real, zone_szz, Zone, "zones/s_zz", "s_zz", "Mbar", kCkpt, 0,                                                  \
    "deviatoric stress zz (out of plane; planar: -(s_xx + s_yy), RZ: the hoop component)")                         \
  X(Real, zone_eps_p, Zone, "zones/eps_p", "eps_p", "", kCkpt, 0, "equivalent plastic strain")                    \
  X(Real, zone_wp, Zone, "zones/w_p", "", "Mbar cm^3/g", kCkpt, 0, "plastic work per unit mass (diagnostic)")

// What the registry knows of one field, for the code that iterates over fields.
struct FieldInfo {
  const char* member;
  Entity entity;
  const char* ckpt;  // checkpoint dataset ("" = not checkpointed)
  const char* snap;  // snapshot dataset ("" = not written)
  const char* units;
  unsigned flags;
  double init;
  const char* doc;
};

// Extent of an entity's fields.
inline size_t entity_extent(Entity e, int num_nodes, int num_zones) {
  return e == Entity::Node ? static_cast<size_t>(num_nodes)
                           : (e == Entity::Zone ? static_cast<size_t>(num_zones) : 4 * static_cast<size_t>(num_zones));
}

// Visit the fields of a state struct S generated from LIST: f(const FieldInfo&, View1<T>&).
#define CRUSH_FIELD_VISIT_ONE(T, member, entity, ckpt, snap, units, flags, init, doc) \
  f(::crush::FieldInfo{#member, ::crush::Entity::entity, ckpt, snap, units, flags, init, doc}, s.member);
#define CRUSH_FIELD_MEMBER(T, member, entity, ckpt, snap, units, flags, init, doc) View1<T> member;

// The registry as a table (docs, tests, `crush fields`).
std::vector<FieldInfo> field_table();

}  // namespace crush
