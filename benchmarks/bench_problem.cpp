#include "bench_problem.hpp"

#include <string>

#include "hydro/integrator.hpp"

namespace crush_bench {

crush::Problem sedov_problem(int n, bool rz, const std::string& hydro) {
  const std::string deck = std::string(rz ? "geometry: rz\n" : "") + R"(title: bench_sedov
mesh:
  blocks:
    height: 1.2
    ny: )" + std::to_string(n) + R"(
    stack:
      - {name: gas, region: gas, length: 1.2, nx: )" + std::to_string(n) + R"(}
materials:
  gas: {eos: {ideal_gas: {gamma: 1.4}}}
regions:
  gas: {material: gas, rho: 1.0, e: 1.0e-6}
initial:
  energy_deposits: [{x: 0.0, y: 0.0, energy: 0.25}]
boundaries:
  - {nodes: xmin, type: symmetry}
  - {nodes: ymin, type: symmetry}   # rz: the axis (a slide line either way)
  - {nodes: xmax, type: symmetry}
  - {nodes: ymax, type: symmetry}
time: {end: 1.0}
)" + (hydro.empty() ? std::string() : "hydro: {" + hydro + "}\n");
  crush::Problem P = crush::build_problem(crush::Deck::from_string(deck, "bench_sedov"));
  crush::zone_init(P.mesh, P.zs, P.hp);
  return P;
}

void warm_up(crush::Problem& P, int cycles, double& dt) {
  crush::DtVote c = crush::zone_init(P.mesh, P.zs, P.hp);
  dt = 0.1 * c.dt;
  for (int i = 0; i < cycles; ++i) {
    c = crush::hydro_cycle(P.mesh, P.zs, P.hp, dt);
    dt = std::min(c.dt, 1.2 * dt);
  }
}

void time_cycles(benchmark::State& st, crush::Problem& P, int warm_cycles, bool split_node_phase) {
  double dt;
  warm_up(P, warm_cycles, dt);
  const double dt_fixed = 0.5 * dt;  // a fixed, stable dt: every iteration does the same work
  crush::HydroCycle cycle;
  cycle.set_always_split(split_node_phase);
  for (auto _ : st) {
    const crush::DtVote c = cycle.step(P.mesh, P.zs, P.hp, dt_fixed);
    benchmark::DoNotOptimize(c.dt);
    Kokkos::fence();
  }
  st.counters["zones"] = P.mesh.num_zones;
  st.counters["zone_cycles_per_s"] =
      benchmark::Counter(static_cast<double>(P.mesh.num_zones) * st.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace crush_bench
