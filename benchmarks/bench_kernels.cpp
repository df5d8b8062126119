// Each hot kernel on its own (PENNANT's 540^2 Sedov mesh, ~3e5 zones): the three cycle phases,
// and the geometry, EOS and dt pieces of zone_update as stand-alone launches of the same device
// functions, so the breakdown says where the time goes.
#include <benchmark/benchmark.h>

#include "bench_problem.hpp"
#include "mesh/geometry.hpp"
#include "hydro/hydro.hpp"
#include "hydro/integrator.hpp"

namespace {
constexpr int kN = 540;

struct Fixture {
  crush::Problem P;
  double dt = 0;
  Fixture() : P(crush_bench::sedov_problem(kN)) { crush_bench::warm_up(P, 20, dt); dt *= 0.5; }
};
Fixture& fixture() {  // never destroyed: its Views must not outlive Kokkos::finalize
  static Fixture* f = new Fixture;
  return *f;
}
void rate(benchmark::State& st, int n) {
  st.counters["zone_cycles_per_s"] =
      benchmark::Counter(static_cast<double>(n) * st.iterations(), benchmark::Counter::kIsRate);
}

// stand-alone pieces
void geometry_only(const crush::Mesh& m, const crush::View1<double>& out) {
  const auto zn = m.zone_nodes;
  const auto nx = m.node_x, ny = m.node_y;
  Kokkos::parallel_for("bench::geometry", crush::RangePolicy(0, m.num_zones), KOKKOS_LAMBDA(const int z) {
    crush::Quad q;
    for (int k = 0; k < 4; ++k) q.x[k] = nx(zn(z, k)), q.y[k] = ny(zn(z, k));
    double ac[4];
    crush::corner_areas(q, ac);
    out(z) = crush::quad_area(q) + 1e-30 * (ac[0] + crush::quad_char_length(q));
  });
}
void eos_only(const crush::ZoneState& zs, const crush::View1<double>& out) {
  const auto rho = zs.zone_rho, e = zs.zone_e;
  const auto mat = zs.zone_mat;
  const auto mats = zs.materials;
  const int nz = static_cast<int>(rho.extent(0));
#if CRUSH_HOST_SIMD  // in packs, as the zone update runs it (the mesh is one material)
  using crush::VReal;
  constexpr int W = crush::kSimdWidth;
  Kokkos::parallel_for("bench::eos", crush::zone_policy((nz + W - 1) / W), KOKKOS_LAMBDA(const int b) {
    using IO = crush::ZoneIO<VReal>;
    const int z0 = b * W;
    const crush::MaterialResultT<VReal> r =
        crush::material_update(mats(mat(z0)), IO::load(rho, z0, nz), IO::load(e, z0, nz), crush::splat(1.0));
    IO::store(out, z0, nz, r.p + r.cs2);
  });
#else
  Kokkos::parallel_for("bench::eos", crush::RangePolicy(0, nz), KOKKOS_LAMBDA(const int z) {
    const crush::MaterialResult r = crush::material_update(mats(mat(z)), rho(z), e(z), 1.0);
    out(z) = r.p + r.cs2;
  });
#endif
}
double dt_only(const crush::Mesh& m, const crush::ZoneState& zs, double cfl) {
  const auto zn = m.zone_nodes;
  const auto nx = m.node_x, ny = m.node_y;
  const auto cs = zs.zone_cs, du = zs.zone_du;
  double best = 1e300;
  Kokkos::parallel_reduce("bench::dt", crush::RangePolicy(0, m.num_zones), KOKKOS_LAMBDA(const int z, double& b) {
    crush::Quad q;
    for (int k = 0; k < 4; ++k) q.x[k] = nx(zn(z, k)), q.y[k] = ny(zn(z, k));
    const double s = cs(z) > du(z) ? cs(z) : du(z);
    const double d = cfl * crush::quad_char_length(q) / (s > 1e-300 ? s : 1e-300);
    b = d < b ? d : b;
  }, Kokkos::Min<double>(best));
  return best;
}
}  // namespace

static void BM_Kernel_ZoneForces(benchmark::State& st) {
  auto& f = fixture();
  for (auto _ : st) {
    crush::zone_forces(f.P.mesh, f.P.zs, f.P.hp, f.dt);
    Kokkos::fence();
  }
  rate(st, f.P.mesh.num_zones);
}
static void BM_Kernel_NodeUpdate(benchmark::State& st) {
  auto& f = fixture();
  for (auto _ : st) {
    crush::gather_and_advance_nodes(f.P.mesh, 0.0);  // dt = 0: same work, the mesh does not move
    Kokkos::fence();
  }
  rate(st, f.P.mesh.num_zones);
}
// the node phase split in two (when a contributor adds node forces): the gather, then the advance
static void BM_Kernel_GatherNodeForces(benchmark::State& st) {
  auto& f = fixture();
  for (auto _ : st) {
    crush::gather_node_forces(f.P.mesh);
    Kokkos::fence();
  }
  rate(st, f.P.mesh.num_zones);
}
static void BM_Kernel_AdvanceNodes(benchmark::State& st) {
  auto& f = fixture();
  crush::gather_node_forces(f.P.mesh);
  for (auto _ : st) {
    crush::advance_nodes(f.P.mesh, 0.0);
    Kokkos::fence();
  }
  rate(st, f.P.mesh.num_zones);
}
static void BM_Kernel_ZoneUpdate(benchmark::State& st) {
  auto& f = fixture();
  for (auto _ : st) {
    benchmark::DoNotOptimize(crush::zone_update(f.P.mesh, f.P.zs, f.P.hp, 0.0).dt);
    Kokkos::fence();
  }
  rate(st, f.P.mesh.num_zones);
}
static void BM_Kernel_Geometry(benchmark::State& st) {
  auto& f = fixture();
  crush::View1<double> out("out", f.P.mesh.num_zones);
  for (auto _ : st) {
    geometry_only(f.P.mesh, out);
    Kokkos::fence();
  }
  rate(st, f.P.mesh.num_zones);
}
static void BM_Kernel_Eos(benchmark::State& st) {
  auto& f = fixture();
  crush::View1<double> out("out", f.P.mesh.num_zones);
  for (auto _ : st) {
    eos_only(f.P.zs, out);
    Kokkos::fence();
  }
  rate(st, f.P.mesh.num_zones);
}
static void BM_Kernel_Dt(benchmark::State& st) {
  auto& f = fixture();
  for (auto _ : st) benchmark::DoNotOptimize(dt_only(f.P.mesh, f.P.zs, 0.6));
  rate(st, f.P.mesh.num_zones);
}
BENCHMARK(BM_Kernel_ZoneForces)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Kernel_NodeUpdate)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Kernel_GatherNodeForces)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Kernel_AdvanceNodes)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Kernel_ZoneUpdate)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Kernel_Geometry)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Kernel_Eos)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Kernel_Dt)->Unit(benchmark::kMicrosecond)->UseRealTime();
