// crush benchmarks: the dense grain pack (see grain_pack.hpp).
#include "grain_pack.hpp"

#include <cstdio>
#include <map>
#include <string>

#include "deck/deck.hpp"
#include "hydro/integrator.hpp"

namespace crush_bench {

std::string dense_pack_deck(int n) {
  const double side = 0.012, pitch = side * (1.0 + 1e-9);  // touching: every neighbour pair pushes
  const double span = pitch * n, wall = 0.1 * side;  // the pack's extent; the walls: one grain zone thick
  auto num = [](double v) {  // every digit (std::to_string keeps 6 decimals: the gaps would vanish)
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  const std::string S = num(span), W = num(wall), ny = std::to_string(10 * n);
  std::string d = R"(title: bench_contact_grains
mesh:
  assembly:
    pieces:
      - name: grain
        region: grains
        rectangle: {length: 0.012, height: 0.012, nx: 10, ny: 10}
        placements:
)";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      d += "          - {x: " + num(pitch * i) + ", y: " + num(pitch * j) + "}\n";
  // four walls one zone thick, each just outside the pack (1e-9 side), long enough to close the corners
  const double c = 0.5 * (n - 1) * pitch, reach = 0.5 * span + wall + 1e-9 * side;  // pack centre, wall centre offset
  const std::string L = num(span + 2.0 * wall + 4e-9 * side);
  d += "      - {name: left, region: wall, rectangle: {length: " + W + ", height: " + L + ", nx: 1, ny: " + ny +
       "}, placements: [{x: " + num(c - reach + 0.5 * wall) + ", y: " + num(c) + "}]}\n";
  d += "      - {name: right, region: wall, rectangle: {length: " + W + ", height: " + L + ", nx: 1, ny: " + ny +
       "}, placements: [{x: " + num(c + reach - 0.5 * wall) + ", y: " + num(c) + "}]}\n";
  d += "      - {name: floor, region: wall, rectangle: {length: " + S + ", height: " + W + ", nx: " + ny +
       ", ny: 1}, placements: [{x: " + num(c) + ", y: " + num(c - reach + 0.5 * wall) + "}]}\n";
  d += "      - {name: lid, region: wall, rectangle: {length: " + S + ", height: " + W + ", nx: " + ny +
       ", ny: 1}, placements: [{x: " + num(c) + ", y: " + num(c + reach - 0.5 * wall) + "}]}\n";
  d += R"(boundaries:
  - {nodes: left.xmin, type: fixed}
  - {nodes: left.xmax, type: fixed}
  - {nodes: right.xmin, type: fixed}
  - {nodes: right.xmax, type: fixed}
  - {nodes: floor.ymin, type: fixed}
  - {nodes: floor.ymax, type: fixed}
  - {nodes: lid.ymin, type: fixed}
  - {nodes: lid.ymax, type: fixed}
)";
  d += R"(materials:
  sugar:
    eos: {mie_gruneisen: {rho0: 1.5805, c0: 0.304, s: 2.0, gamma0: 1.04}}
    strength: {shear_modulus: 0.1, yield: {constant: {Y0: 1.1e-3}}}
  kelf:
    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}
regions:
  grains: {material: sugar, rho: 1.5805, p: 1.0e-3}
  wall: {material: kelf, rho: 2.02, p: 0.0}
contact: {}
time: {end: 1.0}
)";
  return d;
}

GrainPack& grains(int n) {
  // never destroyed: its Views must not outlive Kokkos::finalize (the other fixtures do the same)
  static auto* cache = new std::map<int, std::unique_ptr<GrainPack>>;
  auto& g = (*cache)[n];
  if (g) return *g;
  const std::string d = dense_pack_deck(n);
  g = std::make_unique<GrainPack>();
  g->P = crush::build_problem(crush::Deck::from_string(d, "bench_contact_grains"));
  g->contact = std::make_unique<crush::Contact>(g->P.mesh, g->P.surface, g->P.contact);
  g->dt = 0.1 * crush::zone_init(g->P.mesh, g->P.zs, g->P.hp).dt;
  // a few cycles so the grains press on each other
  crush::HydroCycle cycle;
  for (int c = 0; c < 10; ++c) {
    crush::zone_forces(g->P.mesh, g->P.zs, g->P.hp, g->dt);
    crush::gather_node_forces(g->P.mesh);
    g->contact->apply(g->P.mesh, g->P.zs, g->dt);
    crush::advance_nodes(g->P.mesh, g->dt);
    g->contact->after_advance(g->P.mesh, g->dt);
    crush::zone_update(g->P.mesh, g->P.zs, g->P.hp, g->dt);
  }
  return *g;
}


}  // namespace crush_bench
