// crush: how much of this machine's cores other processes are using (Linux /proc/stat and
// /proc/self/stat). A bulk-synchronous OpenMP loop waits at every barrier for its slowest thread:
// with another process on one of two cores, 2 threads run 10-200x slower than 1. crush reads the
// load at start, picks the thread count from the cores that are free when the user gave none, and
// says so on the progress line when the machine becomes busy later.
#pragma once
#include <string>

namespace crush {

class CoreLoad {
 public:
  CoreLoad();                  // the first sample
  int cores() const { return cores_; }  // the cores this process may run on (its affinity)
  // the cores' worth of CPU that other processes used since the last sample (or the constructor),
  // this process's own use taken out; -1 when /proc cannot be read
  double others_since_last();
  // waits `seconds` and measures (the start of a run: this process is idle meanwhile)
  double others_over(double seconds);

 private:
  bool sample(double& busy, double& total, double& self) const;
  int cores_ = 1;
  double busy_ = 0, total_ = 0, self_ = 0;
  bool ok_ = false;
};

// The advice a run prints when `threads` exceed the free cores (empty when they do not):
// "1 of the 2 cores is busy with other processes (1.0 cores' worth): 2 threads ..."
std::string busy_core_advice(int threads, int cores, double others);

}  // namespace crush
