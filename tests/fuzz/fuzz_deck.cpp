// crush: libFuzzer target for the deck loader (YAML parse, --set overrides, schema validation).
// Input: a deck; lines starting with "#set " at the top are applied as --set overrides.
// Oracles: the loader either accepts the deck or throws DeckError (anything else escaping is a
// bug, and libFuzzer reports it as a crash); an accepted deck dumps to YAML that loads again
// and dumps to the same text (the effective deck written into every run directory is faithful).
// Built by ci/fuzz.sh with clang -fsanitize=fuzzer,address,undefined; needs no Kokkos.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

#include "deck/deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return -1;  // decks are small; keep the fuzzer on structure, not bulk
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> sets;
  size_t pos = 0;
  while (text.compare(pos, 5, "#set ") == 0) {
    const size_t eol = text.find('\n', pos);
    const size_t end = eol == std::string::npos ? text.size() : eol;
    sets.push_back(text.substr(pos + 5, end - pos - 5));
    pos = eol == std::string::npos ? text.size() : eol + 1;
  }
  try {
    const crush::Deck d = crush::Deck::from_string(text, "fuzz.yaml", sets);
    const std::string once = d.dump();
    std::string twice;
    try {
      twice = crush::Deck::from_string(once, "dump.yaml").dump();
    } catch (const crush::DeckError& e) {
      std::fprintf(stderr, "accepted deck dumps to a rejected one: %s\n--- dump ---\n%s\n", e.what(), once.c_str());
      std::abort();
    }
    if (twice != once) {
      std::fprintf(stderr, "dump is not a fixed point\n--- first ---\n%s\n--- second ---\n%s\n", once.c_str(),
                   twice.c_str());
      std::abort();
    }
  } catch (const crush::DeckError&) {
    // a clear, expected rejection
  }
  return 0;
}
