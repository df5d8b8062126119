// crush: command line.
//   crush run DECK [--out DIR] [--set key.path=value ...] [--quiet]
//   crush run --restart FILE|DIR [--out DIR] [--set time.end=... ...]   continue from a checkpoint
//   crush check DECK [--set ...]        validate a deck, write nothing
//   crush keys [--markdown]             every deck key: type, units, default, range, meaning
// Exit status: drivers/cli/exit_codes.hpp (`crush exit-codes`).
#include <Kokkos_Core.hpp>
#include <cstdio>
#include <new>
#include <optional>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <cstdio>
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

#include "deck/deck.hpp"
#include "setup/packing.hpp"
#include "setup/partition.hpp"
#include "setup/problem.hpp"
#include "io/checkpoint.hpp"
#include "io/h5io.hpp"
#include "io/io_error.hpp"
#include "run/run.hpp"
#include "cli/exit_codes.hpp"
#include "io/zone_columns.hpp"
#include "cli/tools.hpp"
#include "run/core_load.hpp"
#include "run/domain.hpp"
#include "mpi/comm.hpp"
#include "run/run_dir.hpp"

namespace fs = std::filesystem;
using namespace crush;

namespace {

// `crush CMD --help`: what the command does and its options (stdout, exit 0).
const char* command_help(const std::string& cmd) {
  if (cmd == "run")
    return "crush run DECK [--out DIR] [--set key.path=value ...] [--threads N] [--quiet]\n"
           "crush run --restart CHECKPOINT|RUN_DIR [--out DIR] [--set time.end=...] [--threads N] [--quiet]\n"
           "  Runs a deck into DIR (default runs/<deck name>): summary.json, gauges.csv, final_zones.csv,\n"
           "  dt_history.csv, snapshots with fields.xdmf for ParaView, histories.h5 (the deck's tracers),\n"
           "  checkpoints (docs/user-guide.md).\n"
           "  --out DIR       the run directory (written as DIR.partial, swapped in at the end)\n"
           "  --set k=v       override a deck key (a list element by index or name: boundaries.0.u=0.03)\n"
           "  --allow-new     let --set add a named entity the deck lacks (materials.<new>...); without it\n"
           "                  a name the deck does not have is refused with a did-you-mean\n"
           "  --restart X     continue a checkpoint (a file, or a run directory's newest) bit for bit\n"
           "  --threads N     OpenMP threads (default: OMP_NUM_THREADS, else every core that is free; on a shared\n"
           "                  machine use no more than the free cores: a busy core stalls every step)\n"
           "  --quiet         no progress lines\n";
  if (cmd == "check")
    return "crush check DECK [--set key.path=value ...] [--threads N] [--ranks N [--picture FILE.png]]\n"
           "  Validates a deck and its initial state (t = 0) without writing anything; exit 2 names file:line and key.\n"
           "  --ranks N       also print the partition over N ranks: zones, nodes and ghosts per rank, the imbalance\n"
           "  --picture F     and draw it: every zone coloured by its rank, into F (a new file: never overwritten)\n";
  if (cmd == "keys")
    return "crush keys [--markdown] [FILTER]\n"
           "  Every deck key (type, units, default, range, meaning), or only those whose path holds FILTER\n"
           "  (crush keys strength).\n";
  if (cmd == "fields") return "crush fields\n  Every state field: entity, units, checkpoint name, snapshot name, meaning.\n";
  if (cmd == "columns") return "crush columns\n  The columns of final_zones.csv, with units and meaning.\n";
  if (cmd == "exit-codes") return "crush exit-codes\n  What each exit status of every command means.\n";
  if (cmd == "verify")
    return "crush verify FILE ...\n"
           "  Reads every dataset of HDF5 files crush wrote (snapshots, checkpoints, histories.h5) and checks it\n"
           "  against the checksum the file carries; exit 2 naming the file and dataset on a mismatch.\n";
  if (cmd == "pack")
    return "crush pack SPEC [--out DIR]\n"
           "  A grain packing by simulated dry pluviation (Box2D): packing.csv, packing.json, packing.png in DIR\n"
           "  (default runs/packing_<spec name>; inputs/packing/ has a spec).\n";
  return nullptr;
}

void usage_to(std::FILE* to) {
  std::fprintf(to,
               "usage: crush run DECK [--out DIR] [--set key.path=value ...] [--threads N] [--quiet]\n"
               "       crush run --restart CHECKPOINT|RUN_DIR [--out DIR] [--set time.end=...] [--threads N] [--quiet]\n"
               "       crush check DECK [--set key.path=value ...] [--threads N] [--ranks N [--picture FILE.png]]\n"
               "       crush keys [--markdown] [FILTER]                (every deck key, or those whose path holds FILTER)\n"
               "       crush pack SPEC --out DIR                (a grain packing: packing.csv/json/png; see inputs/packing/)\n"
               "       crush fields                             (every state field: entity, units, checkpoint, snapshot)\n"
               "       crush sweep SPEC [--jobs N] [--out DIR]   (see inputs/sweeps/)\n"
               "       crush calibrate SPEC [--jobs N] [--out DIR]   (see inputs/calibrate/)\n"
               "       crush extract MESO_RUN [--ensemble RUN ...] [--out DIR]   (continuum parameters from a mesoscale run)\n"
               "       crush columns                            (the columns of final_zones.csv)\n"
               "       crush exit-codes                         (what each exit status means)\n"
               "       crush verify FILE ...                    (an HDF5 output's datasets against its checksums)\n"
               "       crush COMMAND --help                     (a command's options)\n");
  std::fprintf(to, "exit status:");
  int n = 0;
  const ExitCodeInfo* t = exit_code_table(&n);
  for (int i = 0; i < n; ++i) std::fprintf(to, "%s %d %s", i ? "," : "", t[i].code, t[i].name);
  std::fprintf(to, " (crush exit-codes)\n");
}

int usage(const char* msg = nullptr) {
  if (msg) std::fprintf(stderr, "crush: %s\n", msg);
  usage_to(stderr);
  return kExitBadInput;
}

// Keys that may change on a restart; anything else would make the continuation another problem.
bool restart_may_set(const std::string& assignment) {
  const std::string key = assignment.substr(0, assignment.find('='));
  for (const char* p : {"time.end", "time.max_cycles", "output.", "checkpoint."})
    if (key == p || (p[std::strlen(p) - 1] == '.' && key.rfind(p, 0) == 0)) return true;
  return false;
}

// The error being handled, said once, as its exit status (exit_codes.hpp). Over ranks a deck error
// is every rank's (each builds the same problem): rank 0 says it; any other error is one rank's,
// and ends every rank at once with its status, never leaving the others waiting.
int report_exception() {
  int code = kExitInternal;
  bool all_ranks = false;
  try {
    throw;
  } catch (const DeckError& e) {
    all_ranks = true;
    if (comm::rank() == 0) std::fprintf(stderr, "crush: error: %s\n", e.what());
    code = kExitBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr,
                 "crush: error: %s\ncrush: the run stopped there; what it had written is kept (an earlier "
                 "completed run in --out is untouched); free space or choose another --out, then rerun or "
                 "continue with --restart from the last checkpoint\n",
                 e.what());
    code = kExitOutput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "crush: error: out of memory: the problem needs more memory than this machine has "
                         "(make the mesh smaller, or see CRUSH_MAX_MEMORY_GB in docs/reliability.md)\n");
    code = kExitOutOfMemory;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crush: internal error (a bug: please report the deck and this message): %s\n", e.what());
    code = kExitInternal;
  }
  if (comm::distributed() && !all_ranks) comm::abort_all(code, "stopping every rank");
  return code;
}

// crush pack SPEC --out DIR: a grain packing (drivers/setup/packing.hpp). DIR must not exist, be empty,
// or be a packing crush wrote (its .crush_packing marker and nothing else): written beside it, swapped in.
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
    // the folder: crush's only with its marker and nothing else (drivers/run/run_dir.hpp)
    OwnedFolder folder(out, ".crush_packing", {".crush_packing", "packing.csv", "packing.json", "packing.png"});
    std::fprintf(stderr, "[crush] packing %s: %.3g x %.3g cm, grains %.3g cm, target porosity %.4f (seed %u)\n",
                 spec_file.c_str(), spec.length, spec.width, spec.grain, spec.porosity, spec.seed);
    PackResult r;
    try {
      r = pack_grains(spec);
    } catch (const std::invalid_argument& e) {
      const std::string w = e.what();  // "key: why"
      const size_t c = w.find(": ");
      std::fprintf(stderr, "crush: error: %s: key '%s': %s\n", spec_file.c_str(), w.substr(0, c).c_str(),
                   c == std::string::npos ? "" : w.substr(c + 2).c_str());
      return kExitBadInput;
    }
    const fs::path stage = folder.stage();
    write_packing(r, spec, stage.string());
    std::string why;  // the picture, with an argv (no shell): a failure names its reason
    if (run_tool("plot_packing", {stage.string()}, why) != 0)
      std::fprintf(stderr, "[crush] packing.png not drawn: %s (the packing itself is written)\n", why.c_str());
    folder.commit();
    std::fprintf(stderr, "crush: packing: %zu grains, porosity %.4f (target %.4f; %.4f before thinning, %d removed), "
                 "%d floating, coordination %.2f -> %.2f (removed grains %.2f), %.1f s\n",
                 r.grains.size(), r.porosity, r.target, r.porosity_before_thinning, r.removed, r.floating,
                 r.mean_coordination_before, r.mean_coordination_after, r.mean_coordination_removed, r.wall_seconds);
    std::fprintf(stderr, "crush: output in %s (packing.csv, packing.json, packing.png)\n", folder.dir().c_str());
    return 0;
  } catch (...) {
    return report_exception();
  }
}

// crush keys/fields/columns/exit-codes/version: what crush prints of its own tables; -1 if `cmd`
// is none of them.
int info_command(const std::string& cmd, const std::vector<std::string>& own) {
  if (cmd == "--version" || cmd == "version") {
    const std::string td = tools_dir();
    std::printf("crush %s (%s)\ntools: %s\n", CRUSH_VERSION, CRUSH_GIT_HASH, td.empty() ? "not found" : td.c_str());
    return 0;
  }
  if (cmd == "keys") {
    bool md = false;
    std::string filter;
    for (size_t i = 1; i < own.size(); ++i) {
      if (own[i] == "--markdown") md = true;
      else if (!own[i].empty() && own[i][0] == '-') return usage(("keys: unknown option '" + own[i] + "'").c_str());
      else if (filter.empty()) filter = own[i];
      else return usage("keys: one FILTER at most");
    }
    const std::string text = schema_text(md, filter);
    if (!filter.empty() && schema_text(false, filter).empty()) {
      std::fprintf(stderr, "crush keys: no deck key holds '%s'\n", filter.c_str());
      return kExitBadInput;
    }
    std::fputs(text.c_str(), stdout);
    return 0;
  }
  if (cmd == "verify") {  // every dataset of crush's HDF5 files against the checksums they carry
    if (own.size() < 2) return usage("verify: name the files to check (snapshots, checkpoints, histories.h5)");
    int bad = 0;
    for (size_t i = 1; i < own.size(); ++i) {
      const std::string& f = own[i];
      std::error_code ec;
      try {
        if (!fs::is_regular_file(f, ec)) throw std::runtime_error(f + ": not a regular file");
        H5In h(f);
        if (!h.has_checksums()) throw std::runtime_error(f + ": has no checksums (crush did not write it, or it was altered)");
        h.verify_all();
        std::printf("%s: ok\n", f.c_str());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "crush verify: %s\n", e.what());
        bad = 1;
      }
    }
    return bad ? kExitBadInput : 0;
  }
  if ((cmd == "fields" || cmd == "columns" || cmd == "exit-codes") && own.size() > 1)
    return usage((cmd + " takes no arguments ('" + own[1] + "')").c_str());
  if (cmd == "fields") {  // the field registry (kernels/mesh/fields.hpp) as a markdown table
    const char* ent[] = {"node", "zone", "corner"};
    std::printf("| field | entity | units | checkpoint | snapshot | meaning |\n|---|---|---|---|---|---|\n");
    for (const FieldInfo& f : field_table())
      std::printf("| `%s` | %s | %s | %s | %s | %s |\n", f.member, ent[static_cast<int>(f.entity)], f.units,
                  (f.flags & kCompare) ? "compared" : ((f.flags & kCkpt) ? f.ckpt : "no"), f.snap[0] ? f.snap : "no", f.doc);
    return 0;
  }
  if (cmd == "columns") {  // final_zones.csv's columns (drivers/io/zone_columns.hpp) as a markdown table
    std::printf("| column | units | meaning |\n|---|---|---|\n");
    for (const ZoneColumn& c : zone_columns()) std::printf("| `%s` | %s | %s |\n", c.name, c.units, c.meaning);
    return 0;
  }
  if (cmd == "exit-codes") {  // the exit statuses (drivers/cli/exit_codes.hpp) as a markdown table
    int n = 0;
    const ExitCodeInfo* t = exit_code_table(&n);
    std::printf("| status | name | meaning |\n|---|---|---|\n");
    for (int i = 0; i < n; ++i) std::printf("| %d | %s | %s |\n", t[i].code, t[i].name, t[i].meaning);
    return 0;
  }
  return -1;
}

// The options of crush run / crush check.
struct RunArgs {
  std::string cmd, deck_file, out, restart_arg;
  std::vector<std::string> sets;
  bool quiet = false;
  bool allow_new = false;  // --allow-new: a --set may create a named entity the deck lacks
  int threads = 0;  // --threads (0: Kokkos' default, OMP_NUM_THREADS or every core)
  int ranks = 0;    // crush check --ranks N: print the partition over N ranks
  std::string picture;  // crush check --picture FILE: and draw it
};

// A whole number in [1, most], all of v; false otherwise.
bool parse_count(const std::string& v, long most, int& out) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || n < 1 || n > most) return false;
  out = static_cast<int>(n);
  return true;
}

// Parse crush run/check's options; 0, or the usage's exit status after its message.
int parse_run_args(const std::vector<std::string>& own, RunArgs& r) {
  r.cmd = own[0];
  for (size_t i = 1; i < own.size(); ++i) {
    const std::string& a = own[i];
    if (a == "--out" && i + 1 < own.size()) r.out = own[++i];
    else if (a == "--set" && i + 1 < own.size()) r.sets.push_back(own[++i]);
    else if (a.rfind("--set=", 0) == 0) r.sets.push_back(a.substr(6));
    else if (a == "--restart" && i + 1 < own.size() && r.cmd == "run") r.restart_arg = own[++i];
    else if (a == "--force")
      return usage("'--force' is not an option: crush replaces a run directory of its own without it, and never "
                   "one it did not write (drop --force)");
    else if (a == "--quiet") r.quiet = true;
    else if (a == "--allow-new") r.allow_new = true;
    else if (a == "--threads" && i + 1 < own.size()) {
      if (!parse_count(own[++i], 1024, r.threads)) return usage(("--threads " + own[i] + ": a number of threads from 1 to 1024").c_str());
    }
    else if (a == "--ranks" && i + 1 < own.size() && r.cmd == "check") {
      if (!parse_count(own[++i], 1000000, r.ranks)) return usage(("--ranks " + own[i] + ": a number of ranks from 1 to 1000000").c_str());
    }
    else if (a == "--picture" && i + 1 < own.size() && r.cmd == "check") r.picture = own[++i];
    else if (a == "--out" || a == "--set" || a == "--threads" || (a == "--restart" && r.cmd == "run") ||
             ((a == "--ranks" || a == "--picture") && r.cmd == "check"))
      return usage(("option '" + a + "' needs a value").c_str());
    else if (!a.empty() && a[0] == '-') return usage(("unknown option '" + a + "'").c_str());
    else if (r.deck_file.empty()) r.deck_file = a;
    else return usage("only one deck per run");
  }
  if (!r.restart_arg.empty() && !r.deck_file.empty())
    return usage("--restart takes the deck from the checkpoint: give no DECK (change time.end etc. with --set)");
  if (r.deck_file.empty() && r.restart_arg.empty()) return usage("no deck given");
  if (!r.picture.empty() && r.ranks == 0) return usage("--picture draws the partition: give --ranks N as well");
  if (!r.picture.empty() && fs::exists(r.picture))
    return usage(("--picture " + r.picture + ": the file exists; crush does not overwrite it (remove it, or name "
                  "another)").c_str());
  return 0;
}

// What a run starts from: the deck (with its overrides) and, on a restart, the checkpoint's state.
struct RunInput {
  std::string ckpt;             // the checkpoint a restart continues ("" for a fresh run)
  CheckpointMeta meta;
  std::vector<std::string> all_sets;  // the deck's overrides (a restart's: the checkpoint's, then these)
  fs::path src_dir;             // the run directory the checkpoint came from
};

// The deck a run or check reads, and a restart's checkpoint (its state goes into P and rs).
Deck load_input(RunArgs& a, RunInput& in) {
  in.all_sets = a.sets;
  if (!a.restart_arg.empty()) {
    in.ckpt = resolve_checkpoint(a.restart_arg);
    in.meta = read_checkpoint_meta(in.ckpt);
    for (const auto& s : a.sets)
      if (!restart_may_set(s))
        throw DeckError("--set " + s + ": on a restart only time.end, time.max_cycles, output.* and checkpoint.* "
                        "may change (anything else would continue a different problem)");
    in.all_sets = in.meta.overrides;
    in.all_sets.insert(in.all_sets.end(), a.sets.begin(), a.sets.end());
    a.deck_file = in.meta.deck_file;
  }
  // a restart re-applies overrides that were accepted once: new entities among them are allowed
  return in.ckpt.empty() ? Deck::load(a.deck_file, in.all_sets, a.allow_new)
                         : Deck::from_string(in.meta.deck_text, in.meta.deck_file, in.all_sets, true);
}

void read_restart_state(RunArgs& a, RunInput& in, Problem& P, RunState& rs) {
  read_checkpoint_state(in.ckpt, P, rs);
  if (P.t_end < rs.t * (1.0 - 1e-14)) {  // would "complete" at once, having done nothing asked of it
    char b[200];
    std::snprintf(b, sizeof b, "time.end %.6g us is before the checkpoint's t = %.6g us: give a later time.end to continue",
                  P.t_end, rs.t);
    throw DeckError("--restart " + in.ckpt + ": " + b);
  }
  const fs::path cp = fs::absolute(in.ckpt);
  in.src_dir = cp.parent_path().filename() == "checkpoints" ? cp.parent_path().parent_path() : cp.parent_path();
  if (a.out.empty() && cp.parent_path().filename() == "checkpoints") a.out = strip_partial(in.src_dir.string());
  std::fprintf(stderr, "crush: restarting from %s (cycle %lld, t = %.6g, written at %s)\n", in.ckpt.c_str(),
               in.meta.cycle, in.meta.t, in.meta.reason.c_str());
  if (in.meta.git_hash != CRUSH_GIT_HASH)
    std::fprintf(stderr, "crush: warning: the checkpoint was written by build %s, this is %s: the continuation "
                         "is bit-identical only with the same build\n", in.meta.git_hash.c_str(), CRUSH_GIT_HASH);
}

// crush check --picture: every zone's corners and rank into a scratch folder, drawn by the Python
// tool plot_partition (tools/crush_tools), the scratch folder removed after. A picture not drawn
// (no Python, no matplotlib) is said, and the check still passes: the table is printed.
void draw_partition(const Problem& P, const Partition& part, const std::string& out) {
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.node_x);
  auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.node_y);
  auto hz = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.zone_nodes);
  auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), P.mesh.zone_body);
  char tmpl[] = "/tmp/crush_partition_XXXXXX";
  const char* dir = mkdtemp(tmpl);
  if (!dir) {
    std::fprintf(stderr, "[crush] partition picture not drawn: no scratch folder in /tmp\n");
    return;
  }
  const fs::path d(dir);
  std::FILE* f = std::fopen((d / "zones.csv").c_str(), "w");
  std::FILE* m = std::fopen((d / "partition.json").c_str(), "w");
  if (!f || !m) {
    if (f) std::fclose(f);
    if (m) std::fclose(m);
    std::fprintf(stderr, "[crush] partition picture not drawn: cannot write its data in %s\n", dir);
    std::error_code ec;
    fs::remove_all(d, ec);
    return;
  }
  {
    std::fprintf(f, "x0,y0,x1,y1,x2,y2,x3,y3,rank,body\n");
    for (int z = 0; z < P.mesh.num_zones; ++z) {
      for (int k = 0; k < 4; ++k) std::fprintf(f, "%.6g,%.6g,", hx(hz(z, k)), hy(hz(z, k)));
      std::fprintf(f, "%d,%d\n", part.zone_rank[z], static_cast<int>(hb(z)));
    }
    std::fclose(f);
    double ghosts = 0.0;
    for (const auto& sh : part.share) ghosts += static_cast<double>(sh.ghost_zones);
    std::fprintf(m, "{\"ranks\": %d, \"imbalance\": %.6g, \"contact_imbalance\": %.6g, \"contact\": %s, "
                    "\"split_bodies\": %d, \"ghost_percent\": %.6g, \"zones\": %d}\n",
                 part.ranks, part.imbalance, part.contact_imbalance, part.contact ? "true" : "false", part.split_bodies,
                 P.mesh.num_zones > 0 ? 100.0 * ghosts / P.mesh.num_zones : 0.0, P.mesh.num_zones);
    std::fclose(m);
  }
  std::string why;
  if (run_tool("plot_partition", {d.string(), out}, why) != 0)
    std::fprintf(stderr, "[crush] partition picture not drawn: %s\n", why.c_str());
  else
    std::printf("  the partition drawn in %s\n", out.c_str());
  std::error_code ec;
  fs::remove_all(d, ec);
}

// crush check: the initial state as the run's first step sees it (an inverted or tangled zone, or
// an EOS out of range at t = 0, fails here rather than at cycle 0 of the run).
int check_problem(const RunArgs& a, Problem& P) {
  const DtVote v0 = zone_init(P.mesh, P.zs, P.hp);
  if (v0.dt < 0.0)
    throw DeckError(a.deck_file + ": the initial state fails at t = 0: " + failure_name(v0.cause) + " in zone " +
                    std::to_string(v0.id));
  std::printf("%s: ok (%d zones, %d nodes)\n", a.deck_file.c_str(), P.mesh.num_zones, P.mesh.num_nodes);
  if (a.ranks > 0) {  // the domain decomposition a run over that many ranks would use
    const Partition part = partition_of(P, a.ranks);
    std::fputs(partition_table(part).c_str(), stdout);
    if (P.contact_on) {  // what the divided contact would hold on each rank
      const ContactHold h = estimate_contact_hold(P, part);
      long long most = 0, sum = 0, others = 0, total = P.surface.num_boundary_nodes;
      for (size_t r = 0; r < h.held.size(); ++r) most = std::max(most, h.held[r]), sum += h.held[r], others += h.others[r];
      std::printf("  the contact's surfaces held a rank (at its first search): %.0f boundary nodes on average, %lld at "
                  "most, of %lld in all; %.1f%% of those held are other ranks' (work done twice, as ghost zones' is)\n",
                  static_cast<double>(sum) / part.ranks, most, total, sum > 0 ? 100.0 * others / sum : 0.0);
    }
    if (!a.picture.empty()) draw_partition(P, part, a.picture);
  }
  return 0;
}


// crush run: into a staging directory of the run directory, swapped in at the end. Over ranks rank 0
// keeps the directory and writes every output; the others step their part.
int run_into_directory(RunArgs& a, RunInput& in, const Deck& deck, Problem& P, RunState& rs) {
  if (a.out.empty()) a.out = "runs/" + fs::path(a.deck_file).stem().string();
  if (comm::distributed())
    if (const std::string why = distributed_unsupported(P); !why.empty())
      throw DeckError(a.deck_file + ": runs over ranks do not support " + why + " yet: run this deck as one "
                      "process (crush run without mpirun); docs/user-guide.md, \"Runs over ranks\"");
  std::optional<RunDirectory> rundir;
  RunOptions opt;
  int staged = 0;
  if (comm::rank() == 0) {
    try {
      rundir.emplace(a.out);
      opt.run_id = rundir->stage(in.src_dir, in.ckpt, a.deck_file, in.meta, rs);
      opt.dir = rundir->staging().string();
    } catch (...) {
      if (!comm::distributed()) throw;
      staged = report_exception();  // a deck error here is rank 0's alone: the others hear below
    }
  }
  if (comm::distributed() && (staged = static_cast<int>(comm::max_all(staged))) != 0) return staged;
  opt.deck_file = a.deck_file;
  opt.quiet = a.quiet;
  opt.overrides = in.all_sets;
  const RunResult R = run_problem(P, deck, opt, in.ckpt.empty() ? nullptr : &rs);
  if (comm::rank() != 0) return R.exit_code;  // the same on every rank: the failure is decided together
  bool keep_previous = false;
  const fs::path written = rundir->commit(R, !in.src_dir.empty(), &keep_previous);
  if (R.exit_code == kExitRunFailed) {
    std::fprintf(stderr, "crush: run FAILED: %s\ncrush: state at failure written to %s\n", R.message.c_str(),
                 written.c_str());
  } else if (R.exit_code > 128) {
    std::fprintf(stderr, "crush: %s; outputs so far in %s\ncrush: continue with: crush run --restart %s\n",
                 R.message.c_str(), written.c_str(), written.c_str());
  }
  if (keep_previous)
    std::fprintf(stderr, "crush: the previous run in %s (%s) is kept (this run did not complete)\n",
                 rundir->dir().c_str(), run_status_of(rundir->dir()).c_str());
  std::printf("crush: %s %s: %lld cycles to t = %.6g in %.2f s (%.3g zone-cycles/s), energy change %.2e (%.2e of %.2e %s)\n",
              P.title.empty() ? a.deck_file.c_str() : P.title.c_str(), R.status.c_str(), R.cycles, R.t, R.wall,
              R.zone_cycles_per_s, R.energy_rel_change, R.energy_change, R.energy_scale,
              P.hp.geometry == kRz ? "Mbar cm^3 per radian" : "Mbar cm^3/cm");
  std::printf("crush: output in %s\n", written.c_str());
  if (!R.overlap_message.empty() && R.exit_code == 0) {  // the outputs stand, but the contact did not hold
    std::fprintf(stderr, "crush: run FAILED its overlap check: %s\n", R.overlap_message.c_str());
    return kExitRunFailed;
  }
  return R.exit_code;
}

// crush run / crush check, with every error mapped to its exit status (exit_codes.hpp).
int run_or_check(RunArgs& a) {
  try {
    RunInput in;
    const Deck deck = load_input(a, in);
    Problem P = build_problem(deck);
    RunState rs;
    if (!in.ckpt.empty()) read_restart_state(a, in, P, rs);
    return a.cmd == "check" ? check_problem(a, P) : run_into_directory(a, in, deck, P, rs);
  } catch (...) {
    return report_exception();
  }
}

}  // namespace

int main(int argc, char** argv) {
  comm::init(&argc, &argv);  // only when started by mpirun / srun with more than one process
  // Kokkos options (--kokkos-*) are passed through to Kokkos
  std::vector<std::string> own;
  std::vector<char*> kargv{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--kokkos", 8) == 0) kargv.push_back(argv[i]);
    else own.emplace_back(argv[i]);
  }
  if (own.empty()) return usage();
  const std::string cmd = own[0];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    if (cmd == "help" && own.size() > 1 && command_help(own[1])) {
      std::fputs(command_help(own[1]), stdout);
      return 0;
    }
    usage_to(stdout);
    return 0;
  }
  const bool wants_help = std::find(own.begin() + 1, own.end(), std::string("--help")) != own.end() ||
                          std::find(own.begin() + 1, own.end(), std::string("-h")) != own.end();
  if (wants_help && command_help(cmd)) {
    std::fputs(command_help(cmd), stdout);
    return 0;
  }
  if (const int rc = info_command(cmd, own); rc >= 0) return rc;
  if (cmd == "sweep" || cmd == "calibrate" || cmd == "extract") {  // the Python tools (tools/crush_tools/<cmd>.py)
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    std::vector<std::string> a{"--crush", ec ? std::string(argv[0]) : self.string()};
    for (size_t i = 1; i < own.size(); ++i) a.push_back(own[i]);
    return exec_tool(cmd, a);
  }
  if (cmd == "pack") return pack_command(own);
  if (cmd != "run" && cmd != "check") return usage(("unknown command '" + cmd + "'").c_str());
  RunArgs args;
  if (const int rc = parse_run_args(own, args); rc != 0) return rc;
  // With neither OMP_PROC_BIND nor OMP_PLACES set, libgomp (which read the environment before
  // main) binds no thread: saying so changes nothing but keeps Kokkos from printing its four lines
  // of binding advice on every run. Binding stays the user's choice (ci/main.sh and ci/bench.sh
  // set spread/threads; two single-thread sweep jobs must not both be pinned to core 0).
  if (!std::getenv("OMP_PROC_BIND") && !std::getenv("OMP_PLACES")) setenv("OMP_PROC_BIND", "false", 0);
  // Threads on a shared machine: with none asked for (no --threads, no OMP_NUM_THREADS), a run
  // takes the cores that are free; asked for more than are free, it says so (the results are the
  // same on any thread count, only the time differs).
  const char* omp_env = std::getenv("OMP_NUM_THREADS");
  const int asked = args.threads > 0 ? args.threads : (omp_env && *omp_env ? std::atoi(omp_env) : 0);
  if (args.cmd == "run" && comm::distributed()) {
    // over ranks: with no threads asked for, the ranks on this machine share its cores evenly (each
    // rank taking them all would oversubscribe them; the free-core reading would race the others)
    if (asked <= 0) {
      int here = 0;
      for (const char* v : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE"})
        if (const char* e = std::getenv(v); e && std::atoi(e) > 0 && here == 0) here = std::atoi(e);
      if (here <= 0) here = comm::size();
      const int cores = std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
      const int mine = CoreLoad().cores();  // the cores this rank may run on (the launcher's binding)
      args.threads = std::max(1, std::min(mine, cores / here));
      if (comm::rank() == 0)
        std::fprintf(stderr, "[crush] %d ranks, %d on this machine (%d cores): %d thread%s each (--threads N to choose)\n",
                     comm::size(), here, cores, args.threads, args.threads > 1 ? "s" : "");
    }
  } else if (args.cmd == "run") {
    if (asked != 1) {
      CoreLoad load;
      const int cores = load.cores();
      const double others = cores > 1 ? load.others_over(0.1) : 0.0;
      if (asked <= 0 && others >= 0.0) {
        const int free = std::max(1, static_cast<int>(std::floor(cores - others + 0.5)));
        if (free < cores) {
          args.threads = free;
          std::fprintf(stderr,
                       "[crush] %d of the %d cores %s busy with other processes (%.1f cores' worth): running on %d "
                       "thread%s (--threads %d to take them all; the results are the same)\n",
                       cores - free, cores, cores - free == 1 ? "is" : "are", others, free, free > 1 ? "s" : "", cores);
        }
      } else if (const std::string advice = busy_core_advice(asked, cores, others); !advice.empty()) {
        std::fprintf(stderr, "crush: warning: %s\n", advice.c_str());
      }
    }
  }
  std::string threads_arg;  // --threads N as Kokkos' own option (its name changed in Kokkos 3.7)
  if (args.threads > 0) {
#if KOKKOS_VERSION >= 30700
    threads_arg = "--kokkos-num-threads=" + std::to_string(args.threads);
#else
    threads_arg = "--kokkos-threads=" + std::to_string(args.threads);
#endif
    kargv.push_back(threads_arg.data());
  }
  int kargc = static_cast<int>(kargv.size());
  Kokkos::initialize(kargc, kargv.data());
  const int rc = run_or_check(args);
  Kokkos::finalize();
  comm::finalize();
  return rc;
}
