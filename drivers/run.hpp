// crush: the run loop -- cycles, dt control and its statistics, gauges, snapshots, progress,
// failure reports, and the files of a run directory.
#pragma once
#include <string>

#include "deck.hpp"
#include "problem.hpp"

namespace crush {

struct RunOptions {
  std::string dir;        // directory to write into (already created, empty)
  std::string deck_file;  // for provenance
  bool quiet = false;     // no progress lines
};

struct RunResult {
  int exit_code = 0;  // 0 ok, 3 failure during the run
  std::string status; // "completed", "max_cycles", "failed"
  std::string message;
  long long cycles = 0;
  double t = 0.0, wall = 0.0, zone_cycles_per_s = 0.0, energy_rel_change = 0.0;
};

RunResult run_problem(Problem& P, const Deck& deck, const RunOptions& opt);

}  // namespace crush
