// Contact: the search and the enforcement alone, and the whole cycle with contact, on a dense
// packing: n x n square sugar grains of 10 x 10 zones packed edge to edge (a 1e-9 relative gap),
// pressurised (1 kbar) and confined by four rigid walls (every node fixed: master only), so that
// every neighbour pair and every grain on a wall pushes, in static equilibrium -- the same state per
// grain whatever n, so that the rates compare across 10^2, ~10^3 (32^2) and 10^4 grains. (The pack
// used to be free: it expanded after its warm-up, and the 10^2 pack had 1 pushing pair per grain
// where the 10^4 one had 8.) Rates in zone-cycles/s (the grains' zones), so they compare with the
// hydro benchmarks; the fraction the contact takes of the cycle is the contact's own timers over
// the cycle's (counters contact_share, search_s, enforce_s per cycle of BM_Cycle_ContactGrains).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "contact/contact.hpp"
#include "deck/deck.hpp"
#include "hydro/integrator.hpp"
#include "setup/problem.hpp"
#include "grain_pack.hpp"

namespace {
using crush_bench::GrainPack;
using crush_bench::grains;

void rate(benchmark::State& st, const GrainPack& g) {
  st.counters["grains"] = static_cast<double>(g.P.mesh.num_bodies);
  st.counters["zones"] = g.P.mesh.num_zones;
  st.counters["active_pairs"] = g.contact->stats().active;
  st.counters["candidates"] = g.contact->stats().candidates;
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
  // enforce adds to node_fx/fy and after_advance changes u: both restored (untimed) every iteration,
  // so each iteration enforces the same step (else the second would find every pair resolved)
  const auto& m = g.P.mesh;
  crush::View1<crush::Real> fx("fx0", m.num_nodes), fy("fy0", m.num_nodes), u("u0", m.num_nodes), v("v0", m.num_nodes);
  Kokkos::deep_copy(fx, m.node_fx), Kokkos::deep_copy(fy, m.node_fy);
  Kokkos::deep_copy(u, m.node_u), Kokkos::deep_copy(v, m.node_v);
  for (auto _ : st) {
    g.contact->enforce(m, g.dt);
    g.contact->after_advance(m, g.dt);
    Kokkos::fence();
    st.PauseTiming();
    Kokkos::deep_copy(m.node_fx, fx), Kokkos::deep_copy(m.node_fy, fy);
    Kokkos::deep_copy(m.node_u, u), Kokkos::deep_copy(m.node_v, v);
    Kokkos::fence();
    st.ResumeTiming();
  }
  rate(st, g);
}

// The whole cycle with contact as its force contributor (its searches every contact.search_every = 4);
// method: contact.method (the kinematic default, or the one-pass penalty); solver and iterations:
// the kinematic sweeps' (0: the deck's)
void cycle_contact_grains(benchmark::State& st, int method, int solver = -1, int iterations = 0) {
  GrainPack& g = grains(static_cast<int>(st.range(0)));
  crush::HydroCycle cycle;
  crush::ContactParams params = g.P.contact;
  params.method = method;
  if (solver >= 0) params.solver = solver;
  if (iterations > 0) params.iterations = iterations;
  auto owned = std::make_unique<crush::Contact>(g.P.mesh, g.P.surface, params);
  const crush::Contact* contact = owned.get();
  cycle.add(std::move(owned));
  const double dt = 0.5 * g.dt;
  // warm-up, untimed: the contact's first search allocates and first-touches its candidate arrays
  // (at 10^4 grains ~3x a steady search), which a run of ~14 timed cycles would otherwise carry
  for (int c = 0; c < 4; ++c) cycle.step(g.P.mesh, g.P.zs, g.P.hp, dt);
  Kokkos::fence();
  const double s0 = contact->stats().search_seconds, e0 = contact->stats().enforce_seconds;
  const auto q0 = contact->stats().searches, r0 = contact->stats().searches_triggered;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    benchmark::DoNotOptimize(cycle.step(g.P.mesh, g.P.zs, g.P.hp, dt).dt);
    Kokkos::fence();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rate(st, g);
  const auto& cs = contact->stats();
  const double n = static_cast<double>(st.iterations());
  const double ss = cs.search_seconds - s0, es = cs.enforce_seconds - e0;
  st.counters["contact_share"] = (ss + es) / wall;
  st.counters["search_ms_per_cycle"] = 1e3 * ss / n;
  st.counters["enforce_ms_per_cycle"] = 1e3 * es / n;
  st.counters["pairs_per_grain"] = cs.active / static_cast<double>(g.P.mesh.num_bodies - 4);
  st.counters["searches_per_cycle"] = static_cast<double>(cs.searches - q0) / n;
  st.counters["triggered_per_cycle"] = static_cast<double>(cs.searches_triggered - r0) / n;
}
void BM_Cycle_ContactGrains(benchmark::State& st) { cycle_contact_grains(st, crush::kContactKinematic); }
void BM_Cycle_ContactGrainsPenalty(benchmark::State& st) { cycle_contact_grains(st, crush::kContactPenalty); }
// the relaxed Jacobi sweeps at 12 + 12 (the default before the accelerated solver's 8 + 8)
void BM_Cycle_ContactGrainsJacobi12(benchmark::State& st) {
  cycle_contact_grains(st, crush::kContactKinematic, crush::kSweepJacobi, 12);
}

}  // namespace

BENCHMARK(BM_Contact_Search)->Arg(10)->Arg(32)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Contact_Enforce)->Arg(10)->Arg(32)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();
// at least 3 s: the 10^4-grain cycle takes ~1 s, and a search falls on every 4th
BENCHMARK(BM_Cycle_ContactGrains)->Arg(10)->Arg(32)->Arg(100)->MinTime(3.0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Cycle_ContactGrainsPenalty)->Arg(10)->Arg(32)->Arg(100)->MinTime(3.0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Cycle_ContactGrainsJacobi12)->Arg(10)->Arg(32)->Arg(100)->MinTime(3.0)->Unit(benchmark::kMillisecond)->UseRealTime();
