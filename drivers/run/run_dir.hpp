// crush: run directories -- the one module that decides what `crush run` may write, and how.
// crush only ever replaces a directory it wrote, marked by kRunMarker (the run's identity), and in
// it only what it wrote; a run is written into DIR.partial and swapped in at the end, so DIR is
// never half-overwritten; the previous completed run stays until a new one completes; one process
// at a time holds DIR.lock (docs/reliability.md).
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "run/run.hpp"

namespace crush {

inline constexpr const char* kRunMarker = ".crush_run";

// A run directory: it has crush's marker, or (written before the marker) a summary.json and
// nothing but files crush writes.
bool is_crush_run_dir(const std::filesystem::path& d);
// The entries of a run directory crush did not write (its checkpoints/ folder included).
std::vector<std::string> foreign_entries(const std::filesystem::path& d);
// How the run in a directory ended, from its summary.json ("status unknown" if unreadable).
std::string run_status_of(const std::filesystem::path& d);
// DIR for DIR.partial (a crashed run's staging directory), else the path itself.
std::string strip_partial(std::string d);

// An exclusive lock on DIR (DIR.lock, flock: released when the process ends, however it ends).
class RunLock {
 public:
  explicit RunLock(const std::filesystem::path& dir);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

// The directory one `crush run` writes: checked and locked when made; stage() makes DIR.partial
// (a restart carries its checkpoints and snapshots over); commit() swaps it in.
class RunDirectory {
 public:
  // `out` must be absent, empty, or a crush run directory holding nothing crush did not write
  // (DeckError otherwise, naming what is in the way); then it is locked.
  explicit RunDirectory(const std::string& out);
  // The staging directory with its marker. For a restart (src_dir not empty): the checkpoints up
  // to meta.cycle and the snapshots of rs carried over (rs.snaps keeps those found); src_dir and
  // ckpt are updated when the restart comes from DIR.partial itself. Returns the run's identity.
  std::string stage(std::filesystem::path& src_dir, std::string& ckpt, const std::string& deck_file,
                    const CheckpointMeta& meta, RunState& rs);
  const std::filesystem::path& staging() const { return stage_; }
  // Swap the staged run in (or, when it did not complete and a completed run is in DIR, keep it
  // beside as DIR.partial). Returns where the run now is; *kept_previous tells which.
  std::filesystem::path commit(const RunResult& R, bool restarted, bool* kept_previous);
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::string out_;
  std::filesystem::path dir_, stage_;
  std::unique_ptr<RunLock> lock_;
};

// The same rule for any other folder a crush command writes (a packing, ...): `dir` is crush's when
// it is absent, empty, or holds `marker` and nothing but the names in `own` (which include the
// marker); anything else is the user's and is refused (DeckError naming what is in the way). The
// new contents are written into a staging sibling crush itself created, then swapped in.
class OwnedFolder {
 public:
  OwnedFolder(const std::string& out, std::string marker, std::vector<std::string> own);
  // a fresh staging directory (beside the folder, a unique name) with the marker in it
  const std::filesystem::path& stage();
  // the staged folder in place of the old one (which is removed only after the swap)
  void commit();
  ~OwnedFolder();  // a staging directory not committed is removed (crush made it)
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::string out_, marker_;
  std::vector<std::string> own_;
  std::filesystem::path dir_, stage_;
  std::unique_ptr<RunLock> lock_;
};

// The normalised, absolute directory `out` names (trailing separators stripped); DeckError when it
// names none, or its name is too long for the siblings crush makes beside it.
std::filesystem::path normalised_run_dir(const std::string& out);

}  // namespace crush
