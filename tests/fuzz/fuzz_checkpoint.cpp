// crush: libFuzzer target for the checkpoint reader and the restart that follows it.
//
// Seeds: real checkpoints (ci/fuzz_checkpoint.sh writes them with the crush it builds: a many-body
// contact case with strength and snapshots, a porous MK piston, an rz Sedov), named by
// CRUSH_FUZZ_CKPT (':'-separated). Each fuzz input picks a seed and a way to spoil it:
//   raw        byte patches and a truncation of the file itself: what a flipped bit, a torn copy or
//              a hand-edited file gives. The reader must refuse it (checksums) or, where the patch
//              missed every byte that matters, restart as from the seed.
//   structured the seed decoded into its datasets, then values overwritten (raw bits, NaN, inf,
//              huge, negative, zero), datasets resized, dropped or their text edited, and the file
//              written again WITH FRESH CHECKSUMS: a crafted checkpoint, which only the reader's
//              own validation of every value stands between and the run.
// Oracle (the issue's): exit 2 (DeckError) or a correct restart (run_problem returns: completed,
// max_cycles, or a clean failure report, exit 3), never a crash, a sanitizer report, another
// exception (which the CLI would turn into "internal error"), or a hang (-timeout).
// Built by ci/fuzz_checkpoint.sh with clang -fsanitize=fuzzer,address,undefined on a Serial Kokkos.
#include <Kokkos_Core.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "deck/deck.hpp"
#include "io/h5io.hpp"
#include "setup/problem.hpp"
#include "run/run.hpp"

namespace fs = std::filesystem;
using namespace crush;

namespace {

struct Dataset {
  std::string name;
  char type;                  // d i l c (h5io's codes)
  std::vector<size_t> dims;   // 1 or 2
  std::vector<unsigned char> bytes;
};
struct Seed {
  std::string path, dir;           // the checkpoint and the directory its deck's relative paths need
  std::vector<unsigned char> file; // its bytes (raw mode)
  std::vector<Dataset> sets;       // its datasets (structured mode)
};
std::vector<Seed> seeds;
std::string work;  // this process's scratch directory
long long n_refused = 0, n_restarted = 0, n_failed_cleanly = 0;

size_t tsize(char c) { return c == 'd' ? 8 : c == 'l' ? 8 : c == 'i' ? 4 : 1; }

std::vector<unsigned char> slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<unsigned char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

Seed decode(const std::string& path) {
  Seed s;
  s.path = fs::absolute(path).string();
  s.file = slurp(path);
  const H5In h(path);
  h.verify(false);  // the checksum list is not itself listed
  // the checksum list names every dataset with its type
  const std::string sums = h.text("checksums");
  size_t a = 0;
  while (a < sums.size()) {
    const size_t e = sums.find('\n', a);
    const std::string line = sums.substr(a, e - a);
    a = e == std::string::npos ? sums.size() : e + 1;
    const size_t s2 = line.rfind(' '), s1 = line.rfind(' ', s2 - 1);
    Dataset d;
    d.name = line.substr(0, s1);
    d.type = line[s1 + 1];
    d.dims = h.dims(d.name);
    h.verify(true);
    size_t n = 1;
    for (size_t x : d.dims) n *= x;
    d.bytes.resize(n * tsize(d.type));
    auto put = [&](const auto& v) { if (!v.empty()) std::memcpy(d.bytes.data(), v.data(), d.bytes.size()); };
    if (d.type == 'd') put(h.reals(d.name));
    else if (d.type == 'i') put(h.ints(d.name));
    else if (d.type == 'l') put(h.longs(d.name));
    else { const std::string t = h.text(d.name); d.bytes.assign(t.begin(), t.end()); }
    s.sets.push_back(std::move(d));
    h.verify(false);
  }
  return s;
}

// the input, read as a little stream of bytes
struct Bytes {
  const uint8_t* p;
  size_t n, i = 0;
  bool more() const { return i < n; }
  uint8_t u8() { return i < n ? p[i++] : 0; }
  uint32_t u32() { uint32_t v = 0; for (int k = 0; k < 4; ++k) v |= uint32_t(u8()) << (8 * k); return v; }
  uint64_t u64() { return uint64_t(u32()) | (uint64_t(u32()) << 32); }
};

void write_structured(const std::string& path, const std::vector<Dataset>& sets) {
  H5Out o(path);
  std::vector<std::string> groups;
  for (const auto& d : sets)
    for (size_t s = d.name.find('/'); s != std::string::npos; s = d.name.find('/', s + 1)) {
      const std::string g = d.name.substr(0, s);
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g), o.group(g);
    }
  for (const auto& d : sets) {
    const size_t n1 = d.dims.size() > 1 ? d.dims[1] : 0;
    const size_t n0 = d.dims.empty() ? 0 : d.dims[0];
    switch (d.type) {
      case 'd': o.reals(d.name, reinterpret_cast<const double*>(d.bytes.data()), n0, n1); break;
      case 'i': o.ints(d.name, reinterpret_cast<const int*>(d.bytes.data()), n0, n1); break;
      case 'l': o.longs(d.name, reinterpret_cast<const long long*>(d.bytes.data()), n0); break;
      default: o.text(d.name, std::string(d.bytes.begin(), d.bytes.end())); break;
    }
  }
  o.commit();
}

void mutate_structured(Bytes& in, std::vector<Dataset>& sets) {
  static const double reals[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(), 0.0, -0.0, -1.0, 1e300, -1e300, 1e-300,
                                 std::numeric_limits<double>::denorm_min(), 0.5, 2.0};
  static const long long ints[] = {0, -1, 1, -2147483648LL, 2147483647LL, 4294967296LL,
                                   std::numeric_limits<long long>::max(), std::numeric_limits<long long>::min(), 7, 1000000000};
  static const char* texts[] = {"../../etc/passwd", "snap_00001.h5", "/tmp/x.h5", "", "\n\n", "snap_0000a.h5",
                                "velocity\n", "\xff\xfe", "snap_99999999999999999999.h5"};
  const int nops = 1 + in.u8() % 4;
  for (int k = 0; k < nops && in.more() && !sets.empty(); ++k) {
    Dataset& d = sets[in.u8() % sets.size()];
    const size_t w = tsize(d.type), n = d.bytes.size() / w;
    const uint8_t op = in.u8() % 7;
    const uint32_t pos = in.u32();
    if (std::getenv("CRUSH_FUZZ_SAY"))  // which spoiling an input makes (to read a crash)
      std::fprintf(stderr, "[fuzz_checkpoint] %s: op %d at %u\n", d.name.c_str(), op, pos);
    if (op == 0 && n) {  // raw bits of one element
      const uint64_t v = in.u64();
      std::memcpy(&d.bytes[(pos % n) * w], &v, w);
    } else if (op == 1 && n) {  // a special value
      const uint8_t c = in.u8();
      unsigned char* e = &d.bytes[(pos % n) * w];
      if (d.type == 'd') std::memcpy(e, &reals[c % (sizeof reals / sizeof *reals)], 8);
      else if (d.type == 'l') std::memcpy(e, &ints[c % (sizeof ints / sizeof *ints)], 8);
      else if (d.type == 'i') { const int v = static_cast<int>(ints[c % (sizeof ints / sizeof *ints)]); std::memcpy(e, &v, 4); }
      else *e = static_cast<unsigned char>(in.u8());
    } else if (op == 2) {  // resize (the first extent), zero-filled
      const size_t rows = d.dims.empty() ? 0 : d.dims[0], cols = d.dims.size() > 1 ? std::max<size_t>(d.dims[1], 1) : 1;
      const size_t r = pos % (2 * rows + 3);
      d.dims[0] = r;
      d.bytes.resize(r * cols * w, 0);
    } else if (op == 3) {  // drop it
      sets.erase(sets.begin() + (&d - sets.data()));
    } else if (op == 4 && d.type == 'c') {  // replace its text
      const std::string t = texts[pos % (sizeof texts / sizeof *texts)];
      d.bytes.assign(t.begin(), t.end());
      d.dims = {d.bytes.size()};
    } else if (op == 5 && d.type == 'c' && n) {  // edit a line of its text
      d.bytes[pos % n] = static_cast<unsigned char>(in.u8());
    } else if (op == 6) {  // a whole field set to one value
      const uint8_t c = in.u8();
      for (size_t i = 0; i < n; ++i) {
        unsigned char* e = &d.bytes[i * w];
        if (d.type == 'd') std::memcpy(e, &reals[c % (sizeof reals / sizeof *reals)], 8);
        else if (d.type == 'l') std::memcpy(e, &ints[c % (sizeof ints / sizeof *ints)], 8);
        else if (d.type == 'i') { const int v = static_cast<int>(ints[c % (sizeof ints / sizeof *ints)]); std::memcpy(e, &v, 4); }
      }
    }
  }
}

// The restart as `crush run --restart FILE` does it, continued for a few cycles into a scratch dir.
void restart_from(const std::string& ckpt, const Seed& seed) {
  const std::string here = fs::current_path().string();
  fs::current_path(seed.dir);  // the deck's relative paths (placements files) resolve as in a real run
  const std::string out = work + "/run";
  std::error_code ec;
  fs::remove_all(out, ec);
  fs::create_directories(out);
  try {
    const CheckpointMeta meta = read_checkpoint_meta(ckpt);
    std::vector<std::string> sets = meta.overrides;
    // a few cycles past the checkpoint's (a restart may change time.max_cycles)
    sets.push_back("time.max_cycles=" + std::to_string(meta.cycle >= 0 && meta.cycle < 1000000000 ? meta.cycle + 6 : 6));
    const Deck deck = Deck::from_string(meta.deck_text, meta.deck_file, sets);
    Problem P = build_problem(deck);
    RunState rs;
    read_checkpoint_state(ckpt, P, rs);
    RunOptions opt;
    opt.dir = out;
    opt.quiet = true;
    opt.deck_file = meta.deck_file;
    const RunResult r = run_problem(P, deck, opt, &rs);
    if (r.exit_code == 0) ++n_restarted;
    else if (r.exit_code == 3) ++n_failed_cleanly;
    else {
      std::fprintf(stderr, "restart returned exit %d (%s): %s\n", r.exit_code, r.status.c_str(), r.message.c_str());
      std::abort();
    }
  } catch (const DeckError&) {
    ++n_refused;  // exit 2: refused, with a message
  } catch (const std::exception& e) {
    std::fprintf(stderr, "an exception other than a refusal escaped (the CLI would say 'internal error'): %s\n", e.what());
    std::abort();
  }
  fs::current_path(here);
}

void report() {
  std::fprintf(stderr, "[fuzz_checkpoint] outcomes: refused (exit 2) %lld, restarted %lld, restarted then failed "
                       "cleanly (exit 3) %lld\n", n_refused, n_restarted, n_failed_cleanly);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  (void)argc, (void)argv;
  setenv("OMP_PROC_BIND", "false", 0);
  Kokkos::initialize();
  std::atexit([] { report(); Kokkos::finalize(); });
  const char* list = std::getenv("CRUSH_FUZZ_CKPT");
  if (!list || !*list) {
    std::fprintf(stderr, "fuzz_checkpoint: set CRUSH_FUZZ_CKPT to seed checkpoints (ci/fuzz_checkpoint.sh does)\n");
    std::exit(1);
  }
  std::string l = list;
  for (size_t a = 0; a <= l.size();) {
    size_t e = l.find(':', a);
    if (e == std::string::npos) e = l.size();
    if (e > a) {
      Seed s = decode(l.substr(a, e - a));
      const char* dirs = std::getenv("CRUSH_FUZZ_DECKDIR");
      s.dir = dirs ? dirs : fs::current_path().string();
      seeds.push_back(std::move(s));
    }
    a = e + 1;
  }
  work = (fs::temp_directory_path() / ("crush_fuzz_ckpt_" + std::to_string(getpid()))).string();
  fs::create_directories(work);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return -1;
  Bytes in{data, size};
  const uint8_t head = in.u8();
  const Seed& seed = seeds[(head >> 1) % seeds.size()];
  const std::string path = work + "/ckpt_000000001.h5";
  if (head & 1) {  // raw: byte patches, then maybe a truncation
    std::vector<unsigned char> f = seed.file;
    const int npatch = in.u8() % 16;
    for (int k = 0; k < npatch && in.more(); ++k) {
      const uint32_t at = in.u32();
      f[at % f.size()] = in.u8();
    }
    if (in.u8() % 4 == 0) f.resize(in.u32() % (f.size() + 1));
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(f.data()), f.size());
  } else {  // structured: a crafted file with valid checksums
    std::vector<Dataset> sets = seed.sets;
    mutate_structured(in, sets);
    try {
      write_structured(path, sets);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz_checkpoint: cannot write the crafted file: %s\n", e.what());
      std::abort();
    }
  }
  restart_from(path, seed);
  std::error_code ec;
  fs::remove(path, ec);
  return 0;
}
