// crush: the open time-step vote. Every phase of the cycle may return a DtVote (a dt candidate,
// its cause and the 64-bit global id of the entity that set it); the step takes the minimum, ties
// broken by the smaller id, then the smaller cause, so the choice never depends on the order in
// which phases or threads report. Causes are named in one host-side registry: the built-in ones
// (DtLimit, hydro_state.hpp) first, then any a phase registers (contact adds its own).
#pragma once
#include <string>
#include <vector>

#include "hydro/hydro_state.hpp"

namespace crush {

struct DtVote {
  Real dt = 1.7976931348623157e308;  // < 0: a failure (cause is then a ZoneFailure)
  int cause = kDtCfl;                // DtLimit or a registered cause
  Gid id = -1;                       // global id of the zone (or entity) that set it, -1 for none
  bool failed() const { return dt < 0.0; }
};

// a better than b: smaller dt, then smaller id, then smaller cause (a failure, dt < 0, wins)
inline bool dt_vote_better(const DtVote& a, const DtVote& b) {
  if (a.dt != b.dt) return a.dt < b.dt;
  if (a.id != b.id) return a.id < b.id;
  return a.cause < b.cause;
}
inline DtVote dt_vote_min(const DtVote& a, const DtVote& b) { return dt_vote_better(b, a) ? b : a; }
DtVote dt_vote_min(const std::vector<DtVote>& votes);

// The cause registry. Built-ins are registered first, in DtLimit's order.
int register_dt_cause(const std::string& name);  // the cause's index (the same name: the same index)
int num_dt_causes();
const char* dt_cause_name(int cause);

}  // namespace crush
