// crush: checkpoint and restart. A checkpoint (HDF5) holds everything a run needs to go on
// bit-identically: every mesh and zone field (model state such as chi, stresses and plastic
// strain included), the connectivity (checked against the deck's mesh on restart), the run-loop
// state (time, cycle, the last dt candidate, dt statistics, energy tallies), the gauge histories
// and snapshot list so far, and the deck with its --set overrides plus build and schema
// fingerprints. A checkpoint from another crush version or deck schema is refused.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "io/output.hpp"
#include "setup/problem.hpp"

namespace crush {

// Run-loop state that a restart must reproduce exactly.
struct RunState {
  double t = 0.0;
  long long cycle = 0;
  DtVote cand;           // the dt vote of the last step
  double dt_last = 0.0;  // the dt of the last step (growth limit)
  double e_start = 0.0;
  std::map<std::string, double> work;  // energy each node-force contributor put in, by name
  std::vector<long long> limit_count = std::vector<long long>(num_dt_causes(), 0);
  std::map<Gid, long long> limit_zone;
  std::string dt_log;
  GaugeHistory gauges;
  std::vector<TracerHistory> tracers;      // one per Problem::tracers
  std::vector<SpecimenHistory> specimens;  // one per Problem::specimens
  std::vector<SnapshotWriter::Snap> snaps;
  double wall_before = 0.0;  // wall seconds of the earlier segments of this run
  int segment = 0;           // 0 for a fresh run, +1 per restart
};

struct CheckpointMeta {
  std::string deck_file, deck_text;
  std::vector<std::string> overrides;  // the --set assignments of the run
  std::string crush_version, git_hash, schema_hash, reason;
  std::string run_id;  // the identity of the run (its directory's .crush_run marker); "" if unknown
  long long cycle = 0;
  double t = 0.0;
};

// Fingerprint of the deck schema (FNV-1a of `crush keys`), stored in every checkpoint.
std::string schema_fingerprint();

// wall_total: wall seconds of the run so far (all segments), stored as the next segment's wall_before.
void write_checkpoint(const std::string& path, const Problem& P, const RunState& rs, const CheckpointMeta& meta,
                      double wall_total);

// Reads and checks the header. Throws DeckError naming the file for a file that is not a crush
// checkpoint, or one written by another crush version or deck schema.
CheckpointMeta read_checkpoint_meta(const std::string& path);

// Overwrites the state of P (built from the checkpoint's deck) and fills rs. Throws DeckError
// if the checkpoint's mesh or sizes differ from P's.
void read_checkpoint_state(const std::string& path, Problem& P, RunState& rs);

// FILE itself, or for a run directory DIR the newest checkpoint in DIR/checkpoints or
// DIR.partial/checkpoints (by cycle). Throws DeckError if there is none.
std::string resolve_checkpoint(const std::string& file_or_dir);

// checkpoints/ckpt_000001234.h5 for cycle 1234
std::string checkpoint_name(long long cycle);
long long checkpoint_cycle_from_name(const std::string& filename);  // -1 if not a checkpoint name

}  // namespace crush
