// crush: how a failed run is reported -- the failure's name, the zone and node it names, and its
// record in summary.json.
#pragma once
#include <string>

#include "io/output.hpp"
#include "setup/problem.hpp"

namespace crush {

// The name of a failure code (kFail*, hydro_state.hpp).
const char* failure_name(int f);

// What stopped a run: a zone failure code (kFail*) or a message (a contributor's failure, a dt
// collapse), and the global id of the zone it names (-1 for none).
struct RunFailure {
  int code = 0;
  Gid zone = -1;
  std::string msg;
  bool failed() const { return code != 0 || !msg.empty(); }
};

// The message (cause, cycle, time, zone, position, region, material, the zone state; the first
// non-finite node of a NaN failure) and summary.json's "failure" record of a failed run.
std::string failure_report(const Problem& P, RunFailure& f, long long cycle, double t, Json& record);

// Overwrite one value of the state with a NaN (debug.inject_nan_*): tests that failures are caught.
void inject_nan(const Problem& P);

}  // namespace crush
