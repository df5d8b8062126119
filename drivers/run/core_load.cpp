#include "run/core_load.hpp"

#include <sched.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace crush {

CoreLoad::CoreLoad() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) cores_ = std::max(1, CPU_COUNT(&set));
  ok_ = sample(busy_, total_, self_);
}

// Sums over the CPUs of this process's affinity: busy and total jiffies, and this process's own.
bool CoreLoad::sample(double& busy, double& total, double& self) const {
  cpu_set_t set;
  CPU_ZERO(&set);
  const bool aff = sched_getaffinity(0, sizeof set, &set) == 0;
  std::ifstream f("/proc/stat");
  if (!f) return false;
  std::string line;
  busy = total = 0;
  int seen = 0;
  while (std::getline(f, line)) {
    if (line.rfind("cpu", 0) != 0 || line.size() < 4 || line[3] < '0' || line[3] > '9') continue;
    std::istringstream in(line.substr(3));
    int id = -1;
    in >> id;
    if (aff && (id < 0 || id >= CPU_SETSIZE || !CPU_ISSET(id, &set))) continue;
    double v[8] = {0};
    for (double& x : v) in >> x;  // user nice system idle iowait irq softirq steal
    const double idle = v[3] + v[4];
    const double b = v[0] + v[1] + v[2] + v[5] + v[6] + v[7];
    busy += b, total += b + idle;
    ++seen;
  }
  if (seen == 0) return false;
  std::ifstream s("/proc/self/stat");
  std::string all;
  std::getline(s, all);
  const size_t close = all.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return false;
  std::istringstream in(all.substr(close + 2));
  std::string tok;
  double ut = 0, st = 0;
  for (int field = 3; in >> tok; ++field) {  // field 3 is the state; 14 utime, 15 stime
    if (field == 14) ut = std::atof(tok.c_str());
    if (field == 15) {
      st = std::atof(tok.c_str());
      break;
    }
  }
  self = ut + st;
  return true;
}

double CoreLoad::others_since_last() {
  double b, t, s;
  if (!ok_ || !sample(b, t, s)) return -1.0;
  const double db = b - busy_, dt = t - total_, ds = s - self_;
  busy_ = b, total_ = t, self_ = s;
  if (dt <= 0) return -1.0;
  // total jiffies over all cores / cores = the elapsed jiffies of one core
  const double others = (db - ds) / (dt / cores_);
  return std::max(0.0, others);
}

double CoreLoad::others_over(double seconds) {
  others_since_last();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  return others_since_last();
}

std::string busy_core_advice(int threads, int cores, double others) {
  if (others < 0) return "";
  const double free = cores - others;
  if (threads <= free + 0.5) return "";
  const int busy = std::min(cores, static_cast<int>(std::lround(others)));
  char b[400];
  std::snprintf(b, sizeof b,
                "%d of the %d cores %s busy with other processes (%.1f cores' worth): %d threads wait for %s at every "
                "step and can run 10-200x slower; use --threads %d (results are the same on any thread count), or "
                "free the cores",
                std::max(busy, 1), cores, std::max(busy, 1) == 1 ? "is" : "are", others, threads,
                std::max(busy, 1) == 1 ? "it" : "them", std::max(1, static_cast<int>(std::floor(free + 0.5))));
  return b;
}

}  // namespace crush
