// crush: a file crush writes could not be written (the disk is full, the filesystem is read-only,
// no permission): its own error and exit status (6), naming the file, the system's reason and the
// free space left, never "internal error". The writer removes its half-written temporary; what was
// already complete (an earlier run, earlier snapshots and checkpoints) is left as it was.
#pragma once
#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace crush {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The error for `path`, from errno at the failure (0: the library gave none) and the free space of
// the filesystem holding it.
inline OutputError output_error(const std::string& what, const std::string& path, int err) {
  std::string reason = err != 0 ? std::strerror(err) : "the write failed";
  const std::string dir = std::filesystem::path(path).parent_path().string();
  struct statvfs s {};
  if (::statvfs(dir.empty() ? "." : dir.c_str(), &s) == 0) {
    const double free_mb = static_cast<double>(s.f_bavail) * static_cast<double>(s.f_frsize) / 1048576.0;
    char b[96];
    std::snprintf(b, sizeof b, "; %.3g MB free on that filesystem", free_mb);
    reason += b;
    if (err == 0 && free_mb < 1.0) reason = "no space left on the device" + std::string(b);
  }
  return OutputError(what + " " + path + ": " + reason);
}

}  // namespace crush
