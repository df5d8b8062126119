// crush: the parts of a run's summary.json that are more than a number -- the body groups, the
// geometric overlap at every snapshot, the contact statistics, the momentum balance, the dt
// limiter counts. Each is a function of the run's state, so the run loop only assembles them.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "contact/contact.hpp"
#include "io/checkpoint.hpp"
#include "io/output.hpp"
#include "setup/problem.hpp"

namespace crush {

// Bodies by name (the names without an index): first and last body id and the count.
Json body_groups_json(const Problem& P);

// The geometric overlap of the bodies at every snapshot of the run, read back from the snapshot
// files (a restarted run reports the same): an independent check on the contact. Snapshots that
// cannot be read are listed under "snapshots_not_read" with the reason.
Json snapshot_overlap_json(const Problem& P, const std::string& dir, const std::vector<SnapshotWriter::Snap>& snaps);

// The contact's statistics over the run (ContactStats, contact.hpp) and its work.
Json to_json(const Contact& contact, double work);

// Momentum at the start and the end, and the relative change of its x component.
Json momentum_json(const Problem& P);

// dt_limiter_counts (every registered cause) and the zone that limited most (-1 for none).
Json dt_limits_json(const RunState& rs, Gid* top_zone);

// The largest number of porous-solve iterations any zone took.
int porous_max_iterations(const ZoneState& zs);

}  // namespace crush
