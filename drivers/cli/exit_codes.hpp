// crush: the exit statuses of every command, in one list. The usage text, `crush exit-codes` and
// the deck reference (docs/deck-reference.md, checked by a test) are printed from it; the Python
// commands (sweep, calibrate, extract) use the same numbers.
#pragma once

namespace crush {

enum ExitCode : int {
  kExitOk = 0,
  kExitBadInput = 2,     // bad input: the message names file:line:column and the key; nothing written
  kExitRunFailed = 3,    // the run failed: cause, cycle, time, zone, position, material; state dumped
  kExitInternal = 4,     // an internal error (a bug in crush)
  kExitOutOfMemory = 5,  // out of memory (or over CRUSH_MAX_MEMORY_GB)
  kExitOutput = 6,       // an output could not be written (disk full, read-only, no permission)
  kExitSigint = 130,     // interrupted by SIGINT (128 + 2): a checkpoint and the outputs so far written
  kExitSigterm = 143,    // interrupted by SIGTERM (128 + 15): as SIGINT
};

struct ExitCodeInfo {
  int code;
  const char* name;
  const char* meaning;
};

inline const ExitCodeInfo* exit_code_table(int* n) {
  static const ExitCodeInfo t[] = {
      {kExitOk, "ok", "the command did what it was asked"},
      {kExitBadInput, "bad input",
       "a deck, spec or option is wrong: the message names the file, line, column and key; nothing is written"},
      {kExitRunFailed, "run failed",
       "the run stopped on a failure (tangled zone, NaN, dt collapse, ...): the message names the cause, cycle, "
       "time, zone, position and material; the state at failure is written"},
      {kExitInternal, "internal error", "a bug in crush: please report it with the deck"},
      {kExitOutOfMemory, "out of memory", "the problem does not fit (or is over CRUSH_MAX_MEMORY_GB)"},
      {kExitOutput, "output error",
       "an output could not be written (disk full, read-only, no permission): the file and the reason are named"},
      {kExitSigint, "interrupted (SIGINT)",
       "Ctrl-C: a checkpoint and the outputs so far are written; `crush run --restart DIR` continues"},
      {kExitSigterm, "interrupted (SIGTERM)", "as SIGINT"},
  };
  *n = static_cast<int>(sizeof t / sizeof t[0]);
  return t;
}

}  // namespace crush
