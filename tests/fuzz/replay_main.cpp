// crush: a main() for a libFuzzer target without libFuzzer (any compiler, any build): replays the
// files named on the command line, then `--random N SEED` inputs of up to 96 pseudo-random bytes
// (a fixed xorshift stream: the same inputs on every machine). ctest runs the checkpoint target so
// in the ordinary build (Fuzz.CheckpointReaderReplay); ci/fuzz_checkpoint.sh runs it under libFuzzer.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  LLVMFuzzerInitialize(&argc, &argv);
  long files = 0, randoms = 0;
  const char* tmp = std::getenv("TMPDIR");
  const std::string last = std::string(tmp && *tmp ? tmp : "/tmp") + "/last_random_input";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--random" && i + 2 < argc) {
      const long n = std::atol(argv[i + 1]);
      uint64_t s = std::strtoull(argv[i + 2], nullptr, 10) * 0x9E3779B97F4A7C15ull + 1;
      i += 2;
      for (long k = 0; k < n; ++k) {
        auto next = [&] { s ^= s << 13; s ^= s >> 7; s ^= s << 17; return s; };
        std::vector<uint8_t> in(8 + next() % 89);
        for (auto& b : in) b = static_cast<uint8_t>(next() >> 56);
        // kept until the next input: after a crash it is the input that crashed (add it to the regressions)
        std::ofstream(last, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(in.data()), in.size());
        LLVMFuzzerTestOneInput(in.data(), in.size());
        ++randoms;
      }
      continue;
    }
    std::ifstream f(a, std::ios::binary);
    if (!f) { std::fprintf(stderr, "replay: cannot read %s\n", a.c_str()); return 1; }
    const std::vector<uint8_t> in((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(in.data(), in.size());
    ++files;
  }
  std::remove(last.c_str());
  std::printf("replay: %ld files and %ld random inputs, none crashed\n", files, randoms);
  return 0;
}
