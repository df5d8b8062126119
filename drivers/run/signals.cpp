#include "run/signals.hpp"

#include <unistd.h>

namespace crush {

volatile std::sig_atomic_t g_signal = 0;

namespace {
extern "C" void on_signal(int sig) {
  g_signal = sig;
  static const char msg[] = "\n[crush] signal received: writing a checkpoint and stopping (again to kill)\n";
  ssize_t r = ::write(2, msg, sizeof msg - 1);
  (void)r;
  std::signal(sig, SIG_DFL);
}
}  // namespace

SignalGuard::SignalGuard(bool on) : on_(on) {
  g_signal = 0;
  if (on_) old_int_ = std::signal(SIGINT, on_signal), old_term_ = std::signal(SIGTERM, on_signal);
}
SignalGuard::~SignalGuard() {
  if (on_) std::signal(SIGINT, old_int_), std::signal(SIGTERM, old_term_);
}

}  // namespace crush
