// crush: SIGINT and SIGTERM during a run -- the first asks the run loop to checkpoint and stop,
// a second kills at once.
#pragma once
#include <csignal>

namespace crush {

// The signal received (0 if none) since the last SignalGuard was made.
extern volatile std::sig_atomic_t g_signal;

class SignalGuard {
 public:
  explicit SignalGuard(bool on);
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  bool on_;
  void (*old_int_)(int) = SIG_DFL;
  void (*old_term_)(int) = SIG_DFL;
};

}  // namespace crush
