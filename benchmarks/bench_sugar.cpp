// The sugar continuum case end to end (deck to files, snapshots included): its wall time is the
// number the README promises (< 5 s on 2 threads).
#include <benchmark/benchmark.h>

#include <filesystem>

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
