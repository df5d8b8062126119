// crush: the run loop -- cycles, dt control and its statistics, gauges, snapshots, progress,
// failure reports, and the files of a run directory.
#pragma once
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "deck/deck.hpp"
#include "setup/problem.hpp"
#include "run/failure.hpp"

namespace crush {

struct RunOptions {
  std::string dir;        // directory to write into (already created, empty)
  std::string deck_file;  // for provenance
  bool quiet = false;     // no progress lines
  std::vector<std::string> overrides;  // the --set assignments (stored in checkpoints)
  std::string run_id;                  // the run's identity (.crush_run), stored in checkpoints
};

struct RunResult {
  int exit_code = 0;  // 0 ok, 3 failure during the run, 128+signal interrupted (checkpoint written)
  std::string status; // "completed", "max_cycles", "failed", "interrupted"
  std::string last_checkpoint;  // path of the newest checkpoint written, if any
  std::string message;
  long long cycles = 0;
  double t = 0.0, wall = 0.0, zone_cycles_per_s = 0.0, energy_rel_change = 0.0;
  // absolute (Mbar cm^3 per cm of depth) and the total it is relative to: for a problem at rest
  // the relative change is round-off over round-off
  double energy_change = 0.0, energy_scale = 0.0;
  // the run's own overlap check at its snapshots failed (a contact run): what it found; the run is
  // kept as it is, and `crush run` says so and exits 3
  std::string overlap_message;
};

// A fresh run, or (restart != nullptr) the continuation of the state read from a checkpoint
// into P and *restart (see checkpoint.hpp); the continuation is bit-identical.

RunResult run_problem(Problem& P, const Deck& deck, const RunOptions& opt, RunState* restart = nullptr);

}  // namespace crush
