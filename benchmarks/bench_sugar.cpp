// The sugar continuum case end to end (deck to files, snapshots included): its wall time is the
// number docs/performance.md records (< 5 s on 2 threads).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <vector>
#include <nlohmann/json.hpp>

#include "deck/deck.hpp"
#include "setup/problem.hpp"
#include "run/run.hpp"

namespace {
// One whole run of a shipped deck into a scratch directory (deleted after): zone-cycles done, and the
// summary.json it wrote (for the counters a case reports). A failed run skips the benchmark.
struct CaseRun {
  long long zone_cycles = 0;
  int zones = 0;
  nlohmann::json summary;
};
CaseRun run_case(benchmark::State& st, const std::string& deck_rel, const std::vector<std::string>& sets,
                 const std::string& scratch) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / scratch;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const crush::Deck deck = crush::Deck::load(std::string(CRUSH_SOURCE_DIR) + "/" + deck_rel, sets);
  crush::Problem P = crush::build_problem(deck);
  crush::RunOptions opt;
  opt.dir = dir.string();
  opt.quiet = true;
  const crush::RunResult r = crush::run_problem(P, deck, opt);
  CaseRun c;
  c.zone_cycles = r.cycles * P.mesh.num_zones;
  c.zones = P.mesh.num_zones;
  if (r.exit_code != 0) st.SkipWithError((deck_rel + " failed").c_str());
  std::ifstream in(dir / "summary.json");
  if (in) c.summary = nlohmann::json::parse(in);
  std::filesystem::remove_all(dir);
  return c;
}
}  // namespace

static void BM_Case_SugarContinuum(benchmark::State& st) {
  long long zc = 0;
  for (auto _ : st) zc += run_case(st, "inputs/sugar_continuum.yaml", {}, "crush_bench_sugar").zone_cycles;
  st.counters["zone_cycles_per_s"] = benchmark::Counter(static_cast<double>(zc), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Case_SugarContinuum)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

// The sugar mesoscale case end to end for its whole 12 us (~620 grains in contact; one snapshot, at
// the end, for the overlap check). Counters: zone-cycles per second, and the share of the wall time
// the contact takes (search + enforcement, from summary.json's timers).
static void BM_Case_SugarMesoscale(benchmark::State& st) {
  long long zc = 0;
  double contact = 0, wall = 0;
  int zones = 0;
  for (auto _ : st) {
    const CaseRun c = run_case(st, "inputs/sugar_mesoscale.yaml", {"output.snapshot_times=[12.0]"}, "crush_bench_meso");
    zc += c.zone_cycles;
    zones = c.zones;
    if (c.summary.contains("contact")) {
      contact += c.summary["contact"]["search_seconds"].get<double>() + c.summary["contact"]["enforce_seconds"].get<double>();
      wall += c.summary["wall_seconds"].get<double>();
    }
  }
  st.counters["zone_cycles_per_s"] = benchmark::Counter(static_cast<double>(zc), benchmark::Counter::kIsRate);
  st.counters["contact_share"] = wall > 0 ? contact / wall : 0.0;
  st.counters["zones"] = zones;
}
BENCHMARK(BM_Case_SugarMesoscale)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
