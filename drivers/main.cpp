// crush: command line.
//   crush run DECK [--out DIR] [--set key.path=value ...] [--force] [--quiet]
//   crush run --restart FILE|DIR [--out DIR] [--set time.end=... ...]   continue from a checkpoint
//   crush check DECK [--set ...]        validate a deck, write nothing
//   crush keys [--markdown]             every deck key: type, units, default, range, meaning
// Exit status: drivers/exit_codes.hpp (`crush exit-codes`).
#include <Kokkos_Core.hpp>
#include <cstdio>
#include <new>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <chrono>
#include <random>
#include <sys/file.h>
#include <fcntl.h>
#include <unistd.h>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deck.hpp"
#include "packing.hpp"
#include "problem.hpp"
#include "checkpoint.hpp"
#include "h5io.hpp"
#include "io_error.hpp"
#include "run.hpp"
#include "exit_codes.hpp"
#include "zone_columns.hpp"

namespace fs = std::filesystem;
using namespace crush;

namespace {

int usage(const char* msg = nullptr) {
  if (msg) std::fprintf(stderr, "crush: %s\n", msg);
  std::fprintf(stderr,
               "usage: crush run DECK [--out DIR] [--set key.path=value ...] [--force] [--quiet]\n"
               "       crush run --restart CHECKPOINT|RUN_DIR [--out DIR] [--set time.end=...] [--quiet]\n"
               "       crush check DECK [--set key.path=value ...]\n"
               "       crush keys [--markdown]\n"
               "       crush pack SPEC --out DIR                (a grain packing: packing.csv/json/png; see inputs/packing/)\n"
               "       crush fields                             (every state field: entity, units, checkpoint, snapshot)\n"
               "       crush sweep SPEC [--jobs N] [--out DIR]   (see inputs/sweeps/)\n"
               "       crush calibrate SPEC [--jobs N] [--out DIR]   (see inputs/calibrate/)\n"
               "       crush extract MESO_RUN [--ensemble RUN ...] [--out DIR]   (continuum parameters from a mesoscale run)\n"
               "       crush columns                            (the columns of final_zones.csv)\n"
               "       crush exit-codes                         (what each exit status means)\n");
  std::fprintf(stderr, "exit status:");
  int n = 0;
  const ExitCodeInfo* t = exit_code_table(&n);
  for (int i = 0; i < n; ++i) std::fprintf(stderr, "%s %d %s", i ? "," : "", t[i].code, t[i].name);
  std::fprintf(stderr, " (crush exit-codes)\n");
  return kExitBadInput;
}

// ---- run directories (docs/reliability.md): crush only ever replaces a directory it wrote, marked by
// kRunMarker (the run's identity), and in it only what it wrote; the previous completed run stays
// until a new one completes; one process at a time holds DIR.lock.
const char* const kRunMarker = ".crush_run";

// What crush writes into a run directory: a name not in this list is the user's.
bool crush_wrote(const fs::path& rel) {
  std::string n = rel.filename().string();
  if (n.size() > 4 && n.compare(n.size() - 4, 4, ".tmp") == 0) n.resize(n.size() - 4);  // a write cut short
  static const char* exact[] = {".crush_run", "deck.yaml", "deck_effective.yaml", "summary.json", "gauges.csv",
                                "final_zones.csv", "dt_history.csv", "fields.xdmf", "checkpoints"};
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
std::string run_identity_of(const fs::path& d) {
  std::ifstream in(d / kRunMarker);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("id: ", 0) == 0) return line.substr(4);
  return "";
}

// The run identity: a fresh one, or the one in the marker of the run a checkpoint continues.
std::string run_identity(const fs::path& continues) {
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
void write_marker(const fs::path& dir, const std::string& id, const std::string& deck) {
  std::ofstream(dir / kRunMarker) << "a crush run directory: crush may replace what it wrote here, nothing else\n"
                                  << "id: " << id << "\ndeck: " << deck << "\n";
}
// An exclusive lock on DIR (DIR.lock, flock: released when the process ends, however it ends).
class RunLock {
 public:
  explicit RunLock(const fs::path& dir) : path_(dir.string() + ".lock") {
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
  ~RunLock() {
    if (fd_ >= 0) {
      ::unlink(path_.c_str());
      ::close(fd_);
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
};

// Keys that may change on a restart; anything else would make the continuation another problem.
bool restart_may_set(const std::string& assignment) {
  const std::string key = assignment.substr(0, assignment.find('='));
  for (const char* p : {"time.end", "time.max_cycles", "output.", "checkpoint."})
    if (key == p || (p[std::strlen(p) - 1] == '.' && key.rfind(p, 0) == 0)) return true;
  return false;
}

std::string strip_partial(std::string d) {
  const std::string suf = ".partial";
  if (d.size() > suf.size() && d.compare(d.size() - suf.size(), suf.size(), suf) == 0) d.resize(d.size() - suf.size());
  return d;
}

// Put a file into the new run directory: a hard link where possible, else a copy.
void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

// crush pack SPEC --out DIR: a grain packing (drivers/packing.hpp). DIR must not exist, or be a
// packing crush wrote (packing.json present) -- nothing else is ever overwritten.
int pack_command(const std::vector<std::string>& own) {
  std::string spec_file, out;
  for (size_t i = 1; i < own.size(); ++i) {
    if (own[i] == "--out" && i + 1 < own.size()) out = own[++i];
    else if (own[i] == "--out") return usage("option '--out' needs a value");
    else if (!own[i].empty() && own[i][0] == '-') return usage(("unknown option '" + own[i] + "'").c_str());
    else if (spec_file.empty()) spec_file = own[i];
    else return usage("only one packing spec");
  }
  if (spec_file.empty()) return usage("crush pack: no SPEC given");
  if (out.empty()) out = "runs/packing_" + fs::path(spec_file).stem().string();
  try {
    const PackSpec spec = read_pack_spec(spec_file);
    if (fs::exists(out) && !fs::is_empty(out) && !fs::exists(fs::path(out) / "packing.json")) {
      std::fprintf(stderr, "crush: error: --out %s exists and is not a packing crush wrote; nothing was written\n", out.c_str());
      return kExitBadInput;
    }
    std::fprintf(stderr, "[crush] packing %s: %.3g x %.3g cm, grains %.3g cm, target porosity %.4f (seed %u)\n",
                 spec_file.c_str(), spec.length, spec.width, spec.grain, spec.porosity, spec.seed);
    PackResult r;
    try {
      r = pack_grains(spec);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "crush: error: %s: key '%s\n", spec_file.c_str(), e.what());
      return kExitBadInput;
    }
    fs::create_directories(out);
    write_packing(r, spec, out);
    std::fprintf(stderr, "crush: packing: %zu grains, porosity %.4f (target %.4f; %.4f before thinning, %d removed), "
                 "%d floating, coordination %.2f -> %.2f (removed grains %.2f), %.1f s\n",
                 r.grains.size(), r.porosity, r.target, r.porosity_before_thinning, r.removed, r.floating,
                 r.mean_coordination_before, r.mean_coordination_after, r.mean_coordination_removed, r.wall_seconds);
    const std::string plot = std::string("/usr/bin/python3 ") + CRUSH_SOURCE_DIR + "/drivers/plot_packing.py '" + out + "'";
    if (std::system(plot.c_str()) != 0) std::fprintf(stderr, "[crush] packing.png not drawn (matplotlib?)\n");
    std::fprintf(stderr, "crush: output in %s (packing.csv, packing.json, packing.png)\n", out.c_str());
    return 0;
  } catch (const DeckError& e) {
    std::fprintf(stderr, "crush: error: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  // Kokkos options (--kokkos-*) are passed through to Kokkos
  std::vector<std::string> own;
  std::vector<char*> kargv{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--kokkos", 8) == 0) kargv.push_back(argv[i]);
    else own.emplace_back(argv[i]);
  }
  if (own.empty()) return usage();
  const std::string cmd = own[0];
  if (cmd == "--version" || cmd == "version") {
    std::printf("crush %s (%s)\n", CRUSH_VERSION, CRUSH_GIT_HASH);
    return 0;
  }
  if (cmd == "keys") {
    const bool md = own.size() > 1 && own[1] == "--markdown";
    std::fputs(schema_text(md).c_str(), stdout);
    return 0;
  }
  if (cmd == "fields") {  // the field registry (kernels/fields.hpp) as a markdown table
    const char* ent[] = {"node", "zone", "corner"};
    std::printf("| field | entity | units | checkpoint | snapshot | meaning |\n|---|---|---|---|---|---|\n");
    for (const FieldInfo& f : field_table())
      std::printf("| `%s` | %s | %s | %s | %s | %s |\n", f.member, ent[static_cast<int>(f.entity)], f.units,
                  (f.flags & kCompare) ? "compared" : ((f.flags & kCkpt) ? f.ckpt : "no"), f.snap[0] ? f.snap : "no", f.doc);
    return 0;
  }
  if (cmd == "columns") {  // final_zones.csv's columns (drivers/zone_columns.hpp) as a markdown table
    std::printf("| column | units | meaning |\n|---|---|---|\n");
    for (const ZoneColumn& c : zone_columns()) std::printf("| `%s` | %s | %s |\n", c.name, c.units, c.meaning);
    return 0;
  }
  if (cmd == "exit-codes") {  // the exit statuses (drivers/exit_codes.hpp) as a markdown table
    int n = 0;
    const ExitCodeInfo* t = exit_code_table(&n);
    std::printf("| status | name | meaning |\n|---|---|---|\n");
    for (int i = 0; i < n; ++i) std::printf("| %d | %s | %s |\n", t[i].code, t[i].name, t[i].meaning);
    return 0;
  }
  if (cmd == "sweep" || cmd == "calibrate" || cmd == "extract") {  // Python drivers next to this source (drivers/<cmd>.py)
    const std::string script = std::string(CRUSH_SOURCE_DIR) + "/drivers/" + cmd + ".py";
    std::vector<std::string> a{"/usr/bin/python3", script, "--crush", fs::absolute(fs::path("/proc/self/exe")).string()};
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) a[3] = self.string();
    for (size_t i = 1; i < own.size(); ++i) a.push_back(own[i]);
    std::vector<char*> av;
    for (auto& s : a) av.push_back(s.data());
    av.push_back(nullptr);
    execv(av[0], av.data());
    std::perror(("crush " + cmd + ": cannot start /usr/bin/python3").c_str());
    return kExitBadInput;
  }
  if (cmd == "pack") return pack_command(own);
  if (cmd != "run" && cmd != "check") return usage(("unknown command '" + cmd + "'").c_str());
  std::string deck_file, out, restart_arg;
  std::vector<std::string> sets;
  bool quiet = false;
  for (size_t i = 1; i < own.size(); ++i) {
    const std::string& a = own[i];
    if (a == "--out" && i + 1 < own.size()) out = own[++i];
    else if (a == "--set" && i + 1 < own.size()) sets.push_back(own[++i]);
    else if (a.rfind("--set=", 0) == 0) sets.push_back(a.substr(6));
    else if (a == "--restart" && i + 1 < own.size() && cmd == "run") restart_arg = own[++i];
    else if (a == "--force") {
      // accepted for old scripts; it never lets crush delete what it did not write
    }
    else if (a == "--quiet") quiet = true;
    else if (a == "--out" || a == "--set" || (a == "--restart" && cmd == "run"))
      return usage(("option '" + a + "' needs a value").c_str());
    else if (!a.empty() && a[0] == '-') return usage(("unknown option '" + a + "'").c_str());
    else if (deck_file.empty()) deck_file = a;
    else return usage("only one deck per run");
  }
  if (!restart_arg.empty() && !deck_file.empty())
    return usage("--restart takes the deck from the checkpoint: give no DECK (change time.end etc. with --set)");
  if (deck_file.empty() && restart_arg.empty()) return usage("no deck given");

  // With neither OMP_PROC_BIND nor OMP_PLACES set, libgomp (which read the environment before
  // main) binds no thread: saying so changes nothing but keeps Kokkos from printing its four lines
  // of binding advice on every run. Binding stays the user's choice (ci/main.sh and ci/bench.sh
  // set spread/threads; two single-thread sweep jobs must not both be pinned to core 0).
  if (!std::getenv("OMP_PROC_BIND") && !std::getenv("OMP_PLACES")) setenv("OMP_PROC_BIND", "false", 0);
  int kargc = static_cast<int>(kargv.size());
  Kokkos::initialize(kargc, kargv.data());
  int rc = 0;
  {
    try {
      // restart: the deck, its overrides and the state come from the checkpoint
      std::string ckpt;
      CheckpointMeta meta;
      std::vector<std::string> all_sets = sets;
      if (!restart_arg.empty()) {
        ckpt = resolve_checkpoint(restart_arg);
        meta = read_checkpoint_meta(ckpt);
        for (const auto& a : sets)
          if (!restart_may_set(a))
            throw DeckError("--set " + a + ": on a restart only time.end, time.max_cycles, output.* and checkpoint.* "
                            "may change (anything else would continue a different problem)");
        all_sets = meta.overrides;
        all_sets.insert(all_sets.end(), sets.begin(), sets.end());
        deck_file = meta.deck_file;
      }
      const Deck deck = ckpt.empty() ? Deck::load(deck_file, all_sets)
                                     : Deck::from_string(meta.deck_text, meta.deck_file, all_sets);
      Problem P = build_problem(deck);
      RunState rs;
      fs::path src_dir;  // the run directory the checkpoint came from
      if (!ckpt.empty()) {
        read_checkpoint_state(ckpt, P, rs);
        const fs::path cp = fs::absolute(ckpt);
        src_dir = cp.parent_path().filename() == "checkpoints" ? cp.parent_path().parent_path() : cp.parent_path();
        if (out.empty() && cp.parent_path().filename() == "checkpoints") out = strip_partial(src_dir.string());
        std::fprintf(stderr, "crush: restarting from %s (cycle %lld, t = %.6g, written at %s)\n", ckpt.c_str(),
                     meta.cycle, meta.t, meta.reason.c_str());
        if (meta.git_hash != CRUSH_GIT_HASH)
          std::fprintf(stderr, "crush: warning: the checkpoint was written by build %s, this is %s: the continuation "
                               "is bit-identical only with the same build\n", meta.git_hash.c_str(), CRUSH_GIT_HASH);
      }
      if (cmd == "check") {
        // the initial state as the run's first step sees it: an inverted or tangled zone, or an EOS
        // out of range at t = 0, fails here rather than at cycle 0 of the run
        const DtVote v0 = zone_init(P.mesh, P.zs, P.hp);
        if (v0.dt < 0.0)
          throw DeckError(deck_file + ": the initial state fails at t = 0: " + failure_name(v0.cause) + " in zone " +
                          std::to_string(v0.id));
        std::printf("%s: ok (%d zones, %d nodes)\n", deck_file.c_str(), P.mesh.num_zones, P.mesh.num_nodes);
      } else {
        if (out.empty()) out = "runs/" + fs::path(deck_file).stem().string();
        const fs::path dir = fs::absolute(out);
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
              std::string id;  // unreadable (truncated) or without an identity: this run's leftover
              try {
                const H5In h(e.path().string());
                h.verify(false);
                if (h.has("meta/run_id")) id = h.text("meta/run_id");
              } catch (const std::exception&) {
              }
              if (!id.empty() && id != own)
                foreign.push_back("checkpoints/" + e.path().filename().string() + " (another run's)");
            }
          if (!foreign.empty()) {
            std::string l;
            for (size_t i = 0; i < foreign.size() && i < 8; ++i) l += (i ? ", " : "") + foreign[i];
            if (foreign.size() > 8) l += ", ...";
            throw DeckError("--out " + out + ": the run directory holds files crush did not write (" + l +
                            "): move them out first; crush replaces only a run directory of its own");
          }
        }
        const RunLock lock(dir);
        const fs::path stage_probe = dir.string() + ".partial";
        if (fs::exists(stage_probe) && !fs::is_empty(stage_probe) && !is_crush_run_dir(stage_probe) &&
            !(fs::exists(stage_probe / "summary.json") || fs::exists(stage_probe / "checkpoints")))
          throw DeckError("--out " + out + ": " + stage_probe.string() +
                          " exists and is not crush's staging directory: crush will not replace it");
        // write into a staging directory, then swap it in: an existing DIR is never half-overwritten
        const fs::path stage = dir.string() + ".partial";
        fs::path prev;  // a crashed run's staging directory we restart from, moved aside
        if (!src_dir.empty() && fs::exists(stage) && fs::equivalent(src_dir, stage)) {
          prev = dir.string() + ".partial.prev";
          fs::remove_all(prev);
          fs::rename(stage, prev);
          src_dir = prev;
          ckpt = (prev / "checkpoints" / fs::path(ckpt).filename()).string();
        }
        const std::string run_id = run_identity(src_dir);
        fs::remove_all(stage);
        fs::create_directories(stage);
        write_marker(stage, run_id, deck_file);
        if (!src_dir.empty()) {
          // carry over the checkpoints up to this one and the snapshots written so far
          fs::create_directories(stage / "checkpoints");
          const fs::path cdir = fs::absolute(ckpt).parent_path();
          for (const auto& e : fs::directory_iterator(cdir)) {
            const long long c = checkpoint_cycle_from_name(e.path().filename().string());
            if (c >= 0 && c <= meta.cycle) link_or_copy(e.path(), stage / "checkpoints" / e.path().filename());
          }
          std::vector<SnapshotWriter::Snap> kept;
          for (const auto& sn : rs.snaps) {
            if (fs::exists(src_dir / sn.file)) {
              link_or_copy(src_dir / sn.file, stage / sn.file);
              kept.push_back(sn);
            } else {
              std::fprintf(stderr, "crush: warning: snapshot %s not found next to the checkpoint; fields.xdmf will "
                                   "not list it\n", (src_dir / sn.file).c_str());
            }
          }
          rs.snaps = kept;
          if (!prev.empty()) fs::remove_all(prev);
        }
        RunOptions opt;
        opt.dir = stage.string();
        opt.deck_file = deck_file;
        opt.quiet = quiet;
        opt.overrides = all_sets;
        opt.run_id = run_id;
        const RunResult R = run_problem(P, deck, opt, ckpt.empty() ? nullptr : &rs);
        // a completed earlier run survives a new run that fails or is interrupted: the new one then
        // stays beside it (DIR.partial, from which --restart continues), named in the message
        const bool keep_previous = fs::exists(dir) && is_crush_run_dir(dir) && fs::exists(dir / "summary.json") &&
                                   R.exit_code != 0 && src_dir.empty();
        fs::path written = dir;
        if (keep_previous) {
          written = stage;
        } else if (fs::exists(dir)) {
          const fs::path old = dir.string() + ".old";
          fs::remove_all(old);
          fs::rename(dir, old);
          fs::rename(stage, dir);
          fs::remove_all(old);
        } else {
          fs::create_directories(dir.parent_path());
          fs::rename(stage, dir);
        }
        if (R.exit_code == kExitRunFailed) {
          std::fprintf(stderr, "crush: run FAILED: %s\ncrush: state at failure written to %s\n", R.message.c_str(),
                       written.c_str());
        } else if (R.exit_code > 128) {
          std::fprintf(stderr, "crush: %s; outputs so far in %s\ncrush: continue with: crush run --restart %s\n",
                       R.message.c_str(), written.c_str(), written.c_str());
        }
        if (keep_previous) {
          const std::string was = run_status_of(dir);
          std::fprintf(stderr, "crush: the previous run in %s (%s) is kept (this run did not complete)\n", dir.c_str(),
                       was.c_str());
        }
        const fs::path& dir_out = written;
        std::printf("crush: %s %s: %lld cycles to t = %.6g in %.2f s (%.3g zone-cycles/s), energy change %.2e (%.2e of %.2e %s)\n",
                    P.title.empty() ? deck_file.c_str() : P.title.c_str(), R.status.c_str(), R.cycles, R.t, R.wall,
                    R.zone_cycles_per_s, R.energy_rel_change, R.energy_change, R.energy_scale,
                    P.hp.geometry == kRz ? "Mbar cm^3 per radian" : "Mbar cm^3/cm");
        std::printf("crush: output in %s\n", dir_out.c_str());
        rc = R.exit_code;
      }
    } catch (const DeckError& e) {
      std::fprintf(stderr, "crush: error: %s\n", e.what());
      rc = kExitBadInput;
    } catch (const OutputError& e) {
      std::fprintf(stderr,
                   "crush: error: %s\ncrush: the run stopped there; what it had written is kept (an earlier "
                   "completed run in --out is untouched); free space or choose another --out, then rerun or "
                   "continue with --restart from the last checkpoint\n",
                   e.what());
      rc = kExitOutput;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "crush: error: out of memory: the problem needs more memory than this machine has "
                           "(make the mesh smaller, or see CRUSH_MAX_MEMORY_GB in docs/reliability.md)\n");
      rc = kExitOutOfMemory;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "crush: internal error (a bug: please report the deck and this message): %s\n", e.what());
      rc = kExitInternal;
    }
  }
  Kokkos::finalize();
  return rc;
}
