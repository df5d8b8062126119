#include "run/run_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <cstdio>
#include <random>

#include <nlohmann/json.hpp>

#include "deck/deck.hpp"
#include "io/h5io.hpp"
#include "io/io_error.hpp"

namespace fs = std::filesystem;

namespace crush {

namespace {
// What crush writes into a run directory: a name not in this list is the user's.
bool crush_wrote(const fs::path& rel) {
  std::string n = rel.filename().string();
  if (n.size() > 4 && n.compare(n.size() - 4, 4, ".tmp") == 0) n.resize(n.size() - 4);  // a write cut short
  static const char* exact[] = {".crush_run", "deck.yaml", "deck_effective.yaml", "summary.json", "gauges.csv",
                                "final_zones.csv", "dt_history.csv", "fields.xdmf", "histories.h5", "checkpoints"};
  for (const char* e : exact)
    if (n == e) return true;
  auto ends = [&](const char* suf) {
    const size_t k = std::strlen(suf);
    return n.size() >= k && n.compare(n.size() - k, k, suf) == 0;
  };
  if (n.rfind("snap_", 0) == 0 && ends(".h5")) return true;
  if (n.rfind("ckpt_", 0) == 0 && ends(".h5")) return true;
  return ends(".png") || ends(".gif");  // the pictures plot_run.py / plot_meso.py draw into it
}
}  // namespace
// The entries of a run directory crush did not write (its checkpoints/ folder included).
std::vector<std::string> foreign_entries(const fs::path& d) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    const fs::path rel = fs::relative(e.path(), d);
    const bool in_ckpt = rel.begin() != rel.end() && *rel.begin() == "checkpoints";
    if (e.is_directory() && rel == "checkpoints") continue;
    if (!crush_wrote(rel) || (in_ckpt && rel.filename().string().rfind("ckpt_", 0) != 0 && rel != "checkpoints"))
      v.push_back(rel.string());
  }
  std::sort(v.begin(), v.end());
  return v;
}
// A run directory: it has crush's marker, or (written before the marker) a summary.json and
// nothing but files crush writes -- replacing it then loses nothing of the user's.
bool is_crush_run_dir(const fs::path& d) {
  if (fs::is_regular_file(d / kRunMarker)) return true;
  return fs::is_regular_file(d / "summary.json") && foreign_entries(d).empty();
}

// How the run in a directory ended, from its summary.json ("status": completed, failed, interrupted,
// max_cycles), for messages; "status unknown" if it cannot be read.
std::string run_status_of(const fs::path& d) {
  try {
    std::ifstream in(d / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.contains("status") && j["status"].is_string()) return j["status"].get<std::string>();
  } catch (const std::exception&) {
  }
  return "status unknown";
}

// The identity in a run directory's marker ("" if none).
static std::string run_identity_of(const fs::path& d) {
  std::ifstream in(d / kRunMarker);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("id: ", 0) == 0) return line.substr(4);
  return "";
}

// The run identity: a fresh one, or the one in the marker of the run a checkpoint continues.
static std::string run_identity(const fs::path& continues) {
  if (!continues.empty()) {
    std::ifstream in(continues / kRunMarker);
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("id: ", 0) == 0) return line.substr(4);
  }
  std::random_device rd;
  char b[40];
  std::snprintf(b, sizeof b, "%08x%08x%08llx", rd(), rd(),
                static_cast<unsigned long long>(std::chrono::system_clock::now().time_since_epoch().count() & 0xffffffffull));
  return b;
}
static void write_marker(const fs::path& dir, const std::string& id, const std::string& deck) {
  std::ofstream(dir / kRunMarker) << "a crush run directory: crush may replace what it wrote here, nothing else\n"
                                  << "id: " << id << "\ndeck: " << deck << "\n";
}

std::string strip_partial(std::string d) {
  const std::string suf = ".partial";
  if (d.size() > suf.size() && d.compare(d.size() - suf.size(), suf.size(), suf) == 0) d.resize(d.size() - suf.size());
  return d;
}

// Put a file into the new run directory: a hard link where possible, else a copy.
static void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

// An exclusive lock on DIR (DIR.lock, flock: released when the process ends, however it ends).
RunLock::RunLock(const fs::path& dir) : path_(dir.string() + ".lock") {
  fs::create_directories(dir.parent_path());
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd_ < 0) throw DeckError("--out " + dir.string() + ": cannot create the lock " + path_ + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char b[64] = {0};
    ssize_t k = ::pread(fd_, b, sizeof b - 1, 0);
    ::close(fd_);
    fd_ = -1;
    std::string holder = k > 0 ? std::string(b, static_cast<size_t>(k)) : "?";
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    throw DeckError("--out " + dir.string() + ": another crush (pid " + holder + ") is running in it (" + path_ + ")");
  }
  {  // a file of that name that is not a crush lock (a pid, or empty) is the user's: refuse, touch nothing
    char b[64] = {0};
    const ssize_t k = ::pread(fd_, b, sizeof b - 1, 0);
    bool pid_like = k >= 0 && k < static_cast<ssize_t>(sizeof b - 1);
    for (ssize_t i = 0; pid_like && i < k; ++i) pid_like = (b[i] >= '0' && b[i] <= '9') || b[i] == '\n';
    if (!pid_like) {
      ::close(fd_);
      fd_ = -1;
      throw DeckError("--out " + dir.string() + ": " + path_ + " exists and is not a crush lock: crush will not touch it");
    }
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    ssize_t w = ::pwrite(fd_, pid.data(), pid.size(), 0);
    (void)w;
  }
}
RunLock::~RunLock() {
  if (fd_ >= 0) {
    ::unlink(path_.c_str());
    ::close(fd_);
  }
}


// `out` as the directory it names: lexically normal ("a/./b/../c" is "a/c"), without trailing
// separators (DIR/ from tab completion is DIR), absolute. Refused when the names crush derives from
// it (DIR.partial, DIR.lock, the swap's unique name) would pass the filesystem's limits.
fs::path normalised_run_dir(const std::string& out) {
  if (out.empty()) throw DeckError("--out: an empty path");
  fs::path p = fs::path(out).lexically_normal();
  while (!p.empty() && p.filename().empty() && p != p.root_path()) p = p.parent_path();
  if (p.empty() || p == p.root_path() || p.filename() == "." || p.filename() == "..")
    throw DeckError("--out " + out + ": names no directory of its own (give a folder name, e.g. runs/name)");
  p = fs::absolute(p).lexically_normal();
  const size_t longest_suffix = 40;  // ".crush-swap-<pid>-<16 hex>" and ".partial.prev"
  if (p.filename().string().size() + longest_suffix > 255)
    throw DeckError("--out " + out + ": the folder name is " + std::to_string(p.filename().string().size()) +
                    " bytes; crush needs it under " + std::to_string(255 - longest_suffix) +
                    " (255, the filesystem's limit, less what DIR.partial and the swap add)");
  if (p.string().size() + longest_suffix > 4000)
    throw DeckError("--out: the path is " + std::to_string(p.string().size()) + " bytes; crush needs it under " +
                    std::to_string(4000 - longest_suffix));
  return p;
}

// A name next to `dir` that nothing has: DIR.crush-swap-<pid>-<random>; crush made it, so crush may
// remove it (a DIR.old or any other name a user chose is never touched).
fs::path unique_sibling(const fs::path& dir, const char* what) {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    char b[64];
    std::snprintf(b, sizeof b, ".crush-%s-%d-%08x%08x", what, static_cast<int>(::getpid()), rd(), rd());
    const fs::path p = dir.string() + b;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(p, ec))) return p;
  }
  throw OutputError(dir.string() + ": no free name for crush's " + what + " directory");
}

RunDirectory::RunDirectory(const std::string& out) : out_(out), dir_(normalised_run_dir(out)) {
  const fs::path& dir = dir_;
  {  // a link is the user's: replacing it by a folder would put the run on the link's side and leave
     // its target stale (and crush replaces only what it wrote)
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(dir, ec)))
      throw DeckError("--out " + out + ": is a symbolic link (to " + fs::read_symlink(dir, ec).string() +
                      "): crush writes only into a real folder; give the folder itself");
  }
  if (fs::exists(dir) && !fs::is_directory(dir)) throw DeckError("--out " + out + ": exists and is not a directory");
  if (fs::exists(dir) && !fs::is_empty(dir) && !is_crush_run_dir(dir))
    throw DeckError("--out " + out + ": exists, is not empty and is not a crush run directory (no " + kRunMarker +
                    "): crush will not replace it; choose another directory");
  if (fs::exists(dir) && is_crush_run_dir(dir)) {
    auto foreign = foreign_entries(dir);
    // another run's checkpoint dropped into it is the user's too: never replaced
    const std::string own = run_identity_of(dir);
    if (!own.empty() && fs::is_directory(dir / "checkpoints"))
      for (const auto& e : fs::directory_iterator(dir / "checkpoints")) {
        if (checkpoint_cycle_from_name(e.path().filename().string()) < 0) continue;
        std::error_code lec;
        if (!fs::is_regular_file(fs::symlink_status(e.path(), lec))) {  // a FIFO, a link, a device: never opened
          foreign.push_back("checkpoints/" + e.path().filename().string() + " (not a regular file)");
          continue;
        }
        std::string id;  // unreadable (truncated) or without an identity: this run's leftover
        try {
          const H5In h(e.path().string());
          h.verify(false);
          if (h.has("meta/run_id")) id = h.text("meta/run_id");
        } catch (const std::exception&) {
        }
        if (!id.empty() && id != own) foreign.push_back("checkpoints/" + e.path().filename().string() + " (another run's)");
      }
    if (!foreign.empty()) {
      std::string l;
      for (size_t i = 0; i < foreign.size() && i < 8; ++i) l += (i ? ", " : "") + foreign[i];
      if (foreign.size() > 8) l += ", ...";
      throw DeckError("--out " + out + ": the run directory holds files crush did not write (" + l +
                      "): move them out first; crush replaces only a run directory of its own");
    }
  }
  lock_ = std::make_unique<RunLock>(dir);
  // DIR.partial (a run that stopped, which --restart continues) is crush's only under the same rule
  // as DIR: its marker (or a summary.json) and nothing crush does not write; else it is the user's
  const fs::path stage_probe = dir.string() + ".partial";
  std::error_code ec;
  const auto pst = fs::symlink_status(stage_probe, ec);
  if (fs::exists(pst)) {
    if (!fs::is_directory(pst))
      throw DeckError("--out " + out + ": " + stage_probe.string() + " exists and is not a directory crush made: "
                      "crush will not replace it");
    if (!fs::is_empty(stage_probe) && (!is_crush_run_dir(stage_probe) || !foreign_entries(stage_probe).empty()))
      throw DeckError("--out " + out + ": " + stage_probe.string() +
                      " exists and is not crush's staging directory (no " + kRunMarker +
                      ", or files crush did not write): crush will not replace it; move it away");
  }
}

std::string RunDirectory::stage(fs::path& src_dir, std::string& ckpt, const std::string& deck_file,
                                const CheckpointMeta& meta, RunState& rs) {
  // write into a staging directory, then swap it in: an existing DIR is never half-overwritten
  stage_ = dir_.string() + ".partial";
  fs::path prev;  // a crashed run's staging directory we restart from, moved aside
  if (!src_dir.empty() && fs::exists(stage_) && fs::equivalent(src_dir, stage_)) {
    prev = unique_sibling(dir_, "prev");
    fs::rename(stage_, prev);
    src_dir = prev;
    ckpt = (prev / "checkpoints" / fs::path(ckpt).filename()).string();
  }
  const std::string run_id = run_identity(src_dir);
  fs::remove_all(stage_);
  fs::create_directories(stage_);
  write_marker(stage_, run_id, deck_file);
  if (!src_dir.empty()) {
    // carry over the checkpoints up to this one and the snapshots written so far
    fs::create_directories(stage_ / "checkpoints");
    const fs::path cdir = fs::absolute(ckpt).parent_path();
    for (const auto& e : fs::directory_iterator(cdir)) {
      const long long c = checkpoint_cycle_from_name(e.path().filename().string());
      std::error_code lec;
      if (c >= 0 && c <= meta.cycle && fs::is_regular_file(fs::symlink_status(e.path(), lec)))
        link_or_copy(e.path(), stage_ / "checkpoints" / e.path().filename());
    }
    std::vector<SnapshotWriter::Snap> kept;
    for (const auto& sn : rs.snaps) {
      if (fs::exists(src_dir / sn.file)) {
        link_or_copy(src_dir / sn.file, stage_ / sn.file);
        kept.push_back(sn);
      } else {
        std::fprintf(stderr, "crush: warning: snapshot %s not found next to the checkpoint; fields.xdmf will "
                             "not list it\n", (src_dir / sn.file).c_str());
      }
    }
    rs.snaps = kept;
    if (!prev.empty()) fs::remove_all(prev);
  }
  return run_id;
}

fs::path RunDirectory::commit(const RunResult& R, bool restarted, bool* kept_previous) {
  // a completed earlier run survives a new run that fails or is interrupted: the new one then
  // stays beside it (DIR.partial, from which --restart continues), named in the message. So does a
  // completed run that a restart extends (its time.end raised) and that extension fails or is
  // interrupted; only an interrupted or failed run is replaced by its own continuation.
  const bool keep_previous = fs::exists(dir_) && is_crush_run_dir(dir_) && fs::exists(dir_ / "summary.json") &&
                             R.exit_code != 0 && (!restarted || run_status_of(dir_) == "completed");
  *kept_previous = keep_previous;
  if (keep_previous) return stage_;
  if (fs::exists(dir_)) {
    const fs::path old = unique_sibling(dir_, "swap");  // never DIR.old: that name is the user's
    fs::rename(dir_, old);
    fs::rename(stage_, dir_);
    fs::remove_all(old);
  } else {
    fs::create_directories(dir_.parent_path());
    fs::rename(stage_, dir_);
  }
  return dir_;
}

OwnedFolder::OwnedFolder(const std::string& out, std::string marker, std::vector<std::string> own)
    : out_(out), marker_(std::move(marker)), own_(std::move(own)), dir_(normalised_run_dir(out)) {
  std::error_code ec;
  const auto st = fs::symlink_status(dir_, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st))
      throw DeckError("--out " + out + ": exists and is not a directory (a file, a link or a device): crush will not "
                      "replace it");
    if (!fs::is_empty(dir_)) {
      if (!fs::is_regular_file(fs::symlink_status(dir_ / marker_)))
        throw DeckError("--out " + out + ": exists, is not empty and is not a folder crush wrote (no " + marker_ +
                        "): crush will not replace it; choose another folder");
      std::vector<std::string> foreign;
      for (const auto& e : fs::directory_iterator(dir_)) {
        const std::string n = e.path().filename().string();
        if (std::find(own_.begin(), own_.end(), n) == own_.end() || !fs::is_regular_file(e.symlink_status()))
          foreign.push_back(n);
      }
      if (!foreign.empty()) {
        std::string l;
        for (size_t i = 0; i < foreign.size() && i < 8; ++i) l += (i ? ", " : "") + foreign[i];
        throw DeckError("--out " + out + ": holds files crush did not write (" + l + "): move them out first");
      }
    }
  }
  lock_ = std::make_unique<RunLock>(dir_);
}

const fs::path& OwnedFolder::stage() {
  fs::create_directories(dir_.parent_path());
  stage_ = unique_sibling(dir_, "stage");
  fs::create_directory(stage_);
  std::ofstream(stage_ / marker_) << "a folder crush wrote: crush may replace what it wrote here, nothing else\n";
  return stage_;
}

void OwnedFolder::commit() {
  if (fs::exists(fs::symlink_status(dir_))) {
    const fs::path old = unique_sibling(dir_, "swap");
    fs::rename(dir_, old);
    fs::rename(stage_, dir_);
    fs::remove_all(old);
  } else {
    fs::rename(stage_, dir_);
  }
  stage_.clear();
}

OwnedFolder::~OwnedFolder() {
  std::error_code ec;
  if (!stage_.empty()) fs::remove_all(stage_, ec);
}

}  // namespace crush
