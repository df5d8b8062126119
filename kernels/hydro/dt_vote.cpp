#include "hydro/dt_vote.hpp"

#include <deque>
#include <mutex>

namespace crush {

namespace {
std::deque<std::string>& causes() {
  static std::deque<std::string> c{"cfl", "volume", "growth", "dt_max", "stop_time", "initial"};
  return c;
}
std::mutex& causes_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

DtVote dt_vote_min(const std::vector<DtVote>& votes) {
  DtVote best;
  for (const DtVote& v : votes) best = dt_vote_min(best, v);
  return best;
}

int register_dt_cause(const std::string& name) {
  std::lock_guard<std::mutex> lock(causes_mutex());
  auto& c = causes();
  for (size_t i = 0; i < c.size(); ++i)
    if (c[i] == name) return static_cast<int>(i);
  c.push_back(name);
  return static_cast<int>(c.size()) - 1;
}

int num_dt_causes() {
  std::lock_guard<std::mutex> lock(causes_mutex());
  return static_cast<int>(causes().size());
}

const char* dt_cause_name(int cause) {
  std::lock_guard<std::mutex> lock(causes_mutex());
  const auto& c = causes();
  return cause >= 0 && cause < static_cast<int>(c.size()) ? c[cause].c_str() : "?";
}

}  // namespace crush
