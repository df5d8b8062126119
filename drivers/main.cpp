// crush: command line.
//   crush run DECK [--out DIR] [--set key.path=value ...] [--force] [--quiet]
//   crush check DECK [--set ...]        validate a deck, write nothing
//   crush keys [--markdown]             every deck key: type, units, default, range, meaning
// Exit status: 0 ok, 2 bad input (nothing written), 3 the run failed (a dump was written).
#include <Kokkos_Core.hpp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <unistd.h>
#include <iostream>
#include <string>
#include <vector>

#include "deck.hpp"
#include "problem.hpp"
#include "run.hpp"

namespace fs = std::filesystem;
using namespace crush;

namespace {

int usage(const char* msg = nullptr) {
  if (msg) std::fprintf(stderr, "crush: %s\n", msg);
  std::fprintf(stderr,
               "usage: crush run DECK [--out DIR] [--set key.path=value ...] [--force] [--quiet]\n"
               "       crush check DECK [--set key.path=value ...]\n"
               "       crush keys [--markdown]\n"
               "       crush sweep SPEC [--jobs N] [--out DIR]   (see inputs/sweeps/)\n"
               "exit status: 0 ok, 2 bad input (nothing written), 3 run failed (fields dumped)\n");
  return 2;
}

bool is_crush_run_dir(const fs::path& d) { return fs::exists(d / "summary.json") || fs::exists(d / "deck.yaml"); }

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
  if (cmd == "sweep") {  // the sweep driver is a Python script next to this source (drivers/sweep.py)
    const std::string script = std::string(CRUSH_SOURCE_DIR) + "/drivers/sweep.py";
    std::vector<std::string> a{"/usr/bin/python3", script, "--crush", fs::absolute(fs::path("/proc/self/exe")).string()};
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) a[3] = self.string();
    for (size_t i = 1; i < own.size(); ++i) a.push_back(own[i]);
    std::vector<char*> av;
    for (auto& s : a) av.push_back(s.data());
    av.push_back(nullptr);
    execv(av[0], av.data());
    std::perror("crush sweep: cannot start /usr/bin/python3");
    return 2;
  }
  if (cmd != "run" && cmd != "check") return usage(("unknown command '" + cmd + "'").c_str());
  std::string deck_file, out;
  std::vector<std::string> sets;
  bool force = false, quiet = false;
  for (size_t i = 1; i < own.size(); ++i) {
    const std::string& a = own[i];
    if (a == "--out" && i + 1 < own.size()) out = own[++i];
    else if (a == "--set" && i + 1 < own.size()) sets.push_back(own[++i]);
    else if (a.rfind("--set=", 0) == 0) sets.push_back(a.substr(6));
    else if (a == "--force") force = true;
    else if (a == "--quiet") quiet = true;
    else if (!a.empty() && a[0] == '-') return usage(("unknown option '" + a + "'").c_str());
    else if (deck_file.empty()) deck_file = a;
    else return usage("only one deck per run");
  }
  if (deck_file.empty()) return usage("no deck given");

  int kargc = static_cast<int>(kargv.size());
  Kokkos::initialize(kargc, kargv.data());
  int rc = 0;
  {
    try {
      const Deck deck = Deck::load(deck_file, sets);
      Problem P = build_problem(deck);
      if (cmd == "check") {
        std::printf("%s: ok (%d zones, %d nodes)\n", deck_file.c_str(), P.mesh.num_zones, P.mesh.num_nodes);
      } else {
        if (out.empty()) out = "runs/" + fs::path(deck_file).stem().string();
        const fs::path dir = fs::absolute(out);
        if (fs::exists(dir) && !fs::is_directory(dir)) throw DeckError("--out " + out + ": exists and is not a directory");
        if (fs::exists(dir) && !fs::is_empty(dir) && !is_crush_run_dir(dir) && !force)
          throw DeckError("--out " + out + ": exists, is not empty and is not a crush run directory; "
                          "choose another or pass --force");
        // write into a staging directory, then swap it in: an existing DIR is never half-overwritten
        const fs::path stage = dir.string() + ".partial";
        fs::remove_all(stage);
        fs::create_directories(stage);
        RunOptions opt;
        opt.dir = stage.string();
        opt.deck_file = deck_file;
        opt.quiet = quiet;
        const RunResult R = run_problem(P, deck, opt);
        if (fs::exists(dir)) {
          const fs::path old = dir.string() + ".old";
          fs::remove_all(old);
          fs::rename(dir, old);
          fs::rename(stage, dir);
          fs::remove_all(old);
        } else {
          fs::create_directories(dir.parent_path());
          fs::rename(stage, dir);
        }
        if (R.exit_code != 0) {
          std::fprintf(stderr, "crush: run FAILED: %s\ncrush: state at failure written to %s\n", R.message.c_str(),
                       dir.c_str());
        }
        std::printf("crush: %s %s: %lld cycles to t = %.6g in %.2f s (%.3g zone-cycles/s), energy change %.2e\n",
                    P.title.empty() ? deck_file.c_str() : P.title.c_str(), R.status.c_str(), R.cycles, R.t, R.wall,
                    R.zone_cycles_per_s, R.energy_rel_change);
        std::printf("crush: output in %s\n", dir.c_str());
        rc = R.exit_code;
      }
    } catch (const DeckError& e) {
      std::fprintf(stderr, "crush: error: %s\n", e.what());
      rc = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "crush: internal error: %s\n", e.what());
      rc = 4;
    }
  }
  Kokkos::finalize();
  return rc;
}
