// Contact: the search and the enforcement alone, and the whole cycle with contact, on n x n square
// sugar grains of 10 x 10 zones packed edge to edge (a 1e-4 gap) and pressurised so that every
// neighbour pair pushes: 10^2, ~10^3 (32^2) and 10^4 grains. Rates in zone-cycles/s (the grains'
// zones), so they compare with the hydro benchmarks; the fraction the contact takes of the cycle is
// BM_Contact_Search + BM_Contact_Enforce over BM_Cycle_ContactGrains.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "contact.hpp"
#include "deck.hpp"
#include "integrator.hpp"
#include "problem.hpp"

namespace {

struct GrainPack {
  crush::Problem P;
  std::unique_ptr<crush::Contact> contact;
  double dt = 0.0;
};

GrainPack& grains(int n) {
  // never destroyed: its Views must not outlive Kokkos::finalize (the other fixtures do the same)
  static auto* cache = new std::map<int, std::unique_ptr<GrainPack>>;
  auto& g = (*cache)[n];
  if (g) return *g;
  const double side = 0.012, pitch = side * (1.0 + 1e-9);  // touching: every neighbour pair pushes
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
      d += "          - {x: " + std::to_string(pitch * i) + ", y: " + std::to_string(pitch * j) + "}\n";
  d += R"(materials:
  sugar:
    eos: {mie_gruneisen: {rho0: 1.5805, c0: 0.304, s: 2.0, gamma0: 1.04}}
    strength: {shear_modulus: 0.1, yield: {constant: {Y0: 1.1e-3}}}
regions:
  grains: {material: sugar, rho: 1.5805, p: 1.0e-3}
contact: {}
time: {end: 1.0}
)";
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

void rate(benchmark::State& st, const GrainPack& g) {
  st.counters["grains"] = static_cast<double>(g.P.mesh.num_bodies);
  st.counters["zones"] = g.P.mesh.num_zones;
  st.counters["active_pairs"] = g.contact->stats().active;
  st.counters["zone_cycles_per_s"] =
      benchmark::Counter(static_cast<double>(g.P.mesh.num_zones) * st.iterations(), benchmark::Counter::kIsRate);
}

void BM_Contact_Search(benchmark::State& st) {
  GrainPack& g = grains(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    g.contact->search(g.P.mesh, g.dt);
    Kokkos::fence();
  }
  rate(st, g);
}

void BM_Contact_Enforce(benchmark::State& st) {
  GrainPack& g = grains(static_cast<int>(st.range(0)));
  crush::zone_forces(g.P.mesh, g.P.zs, g.P.hp, g.dt);
  crush::gather_node_forces(g.P.mesh);
  g.contact->search(g.P.mesh, g.dt);
  for (auto _ : st) {
    g.contact->enforce(g.P.mesh, g.dt);  // adds to node_fx/fy: the same work every iteration
    g.contact->after_advance(g.P.mesh, g.dt);
    Kokkos::fence();
  }
  rate(st, g);
}

// The whole cycle with contact as its force contributor (its searches every contact.search_every = 4).
void BM_Cycle_ContactGrains(benchmark::State& st) {
  GrainPack& g = grains(static_cast<int>(st.range(0)));
  crush::HydroCycle cycle;
  cycle.add(std::make_unique<crush::Contact>(g.P.mesh, g.P.surface, g.P.contact));
  const double dt = 0.5 * g.dt;
  for (auto _ : st) {
    benchmark::DoNotOptimize(cycle.step(g.P.mesh, g.P.zs, g.P.hp, dt).dt);
    Kokkos::fence();
  }
  rate(st, g);
}

}  // namespace

BENCHMARK(BM_Contact_Search)->Arg(10)->Arg(32)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Contact_Enforce)->Arg(10)->Arg(32)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Cycle_ContactGrains)->Arg(10)->Arg(32)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();
