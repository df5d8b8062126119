// The sugar continuum case end to end (deck to files, snapshots included): its wall time is the
// number the README promises (< 5 s on 2 threads).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "deck.hpp"
#include "problem.hpp"
#include "run.hpp"

static void BM_Case_SugarContinuum(benchmark::State& st) {
  const std::string deck_file = std::string(CRUSH_SOURCE_DIR) + "/inputs/sugar_continuum.yaml";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "crush_bench_sugar";
  long long zc = 0;
  for (auto _ : st) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const crush::Deck deck = crush::Deck::load(deck_file);
    crush::Problem P = crush::build_problem(deck);
    crush::RunOptions opt;
    opt.dir = dir.string();
    opt.quiet = true;
    const crush::RunResult r = crush::run_problem(P, deck, opt);
    zc += r.cycles * P.mesh.num_zones;
    if (r.exit_code != 0) st.SkipWithError("the sugar case failed");
  }
  std::filesystem::remove_all(dir);
  st.counters["zone_cycles_per_s"] = benchmark::Counter(static_cast<double>(zc), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Case_SugarContinuum)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

// The sugar mesoscale case end to end for its whole 12 us (~620 grains in contact; one snapshot, at
// the end, for the overlap check). Counters: zone-cycles per second, and the share of the wall time
// the contact takes (search + enforcement, from summary.json's timers).
static void BM_Case_SugarMesoscale(benchmark::State& st) {
  const std::string deck_file = std::string(CRUSH_SOURCE_DIR) + "/inputs/sugar_mesoscale.yaml";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "crush_bench_meso";
  long long zc = 0;
  double contact = 0, wall = 0;
  int zones = 0;
  for (auto _ : st) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const crush::Deck deck = crush::Deck::load(deck_file, {"output.snapshot_times=[12.0]"});
    crush::Problem P = crush::build_problem(deck);
    crush::RunOptions opt;
    opt.dir = dir.string();
    opt.quiet = true;
    const crush::RunResult r = crush::run_problem(P, deck, opt);
    zc += r.cycles * P.mesh.num_zones;
    zones = P.mesh.num_zones;
    if (r.exit_code != 0) st.SkipWithError("the mesoscale case failed");
    std::ifstream in(dir / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    contact += s["contact"]["search_seconds"].get<double>() + s["contact"]["enforce_seconds"].get<double>();
    wall += s["wall_seconds"].get<double>();
  }
  std::filesystem::remove_all(dir);
  st.counters["zone_cycles_per_s"] = benchmark::Counter(static_cast<double>(zc), benchmark::Counter::kIsRate);
  st.counters["contact_share"] = wall > 0 ? contact / wall : 0.0;
  st.counters["zones"] = zones;
}
BENCHMARK(BM_Case_SugarMesoscale)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
