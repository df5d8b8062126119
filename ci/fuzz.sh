#!/usr/bin/env bash
# crush: fuzz the deck loader with libFuzzer (clang from Debian) + ASan + UBSan.
#   bash ci/fuzz.sh [SECONDS]        (default 60)
# Seeds: every shipped deck (inputs/) and the bad-deck corpus (tests/data/bad_decks/); a dictionary
# of every schema key and enum choice. Crashing inputs land in build/fuzz/crashes/: add each one
# to tests/data/bad_decks/ (or tests/fuzz/regressions/) after fixing it. The regression inputs in
# tests/fuzz/regressions/ are replayed first, so a fixed crash stays fixed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
secs="${1:-60}"
if ! command -v clang++ >/dev/null; then
  sudo -n apt-get install -y clang >/dev/null 2>&1 || apt-get install -y clang >/dev/null
fi
out=build/fuzz
mkdir -p "$out/corpus" "$out/crashes"
flags="-std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -Idrivers"
if [ ! -x "$out/fuzz_deck" ] || [ -n "$(find drivers/deck/deck.cpp drivers/deck/schema.cpp drivers/deck/deck.hpp tests/fuzz/fuzz_deck.cpp -newer "$out/fuzz_deck")" ]; then
  echo "[fuzz] building $out/fuzz_deck"
  clang++ $flags tests/fuzz/fuzz_deck.cpp drivers/deck/deck.cpp drivers/deck/schema.cpp -lyaml-cpp -o "$out/fuzz_deck"
fi
# seeds
for f in $(find inputs tests/data/bad_decks -name '*.yaml'); do cp "$f" "$out/corpus/seed_$(echo "$f" | tr '/' '_')"; done
# dictionary: every key name and enum choice of the schema
/usr/bin/python3 - "$out/deck.dict" <<'PY'
import re, sys
src = open("drivers/deck/schema.cpp").read()
words = set()
for p in re.findall(r'\(\s*"([a-z_\[\]\.\*0-9]+)"', src):
    for w in re.split(r'[\.\[\]\*]+', p):
        if w: words.add(w + ":")
for c in re.findall(r'"([a-z_0-9]+(?:\|[a-z_0-9\-]+)+)"', src):
    words.update(c.split("|"))
with open(sys.argv[1], "w") as f:
    for w in sorted(words): f.write('"%s"\n' % w)
    for t in ['"\\x0a  "', '"- "', '"{"', '"}"', '"["', '"]"', '"#set "', '"="', '"1e300"', '"-1"', '"0"', '"nan"', '".inf"', '"&a"', '"*a"', '"!!str"', '"<<:"']:
        f.write(t + "\n")
PY
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1
if [ -d tests/fuzz/regressions ] && [ -n "$(ls tests/fuzz/regressions)" ]; then
  echo "[fuzz] replaying tests/fuzz/regressions"
  "$out/fuzz_deck" tests/fuzz/regressions/* 2>&1 | grep -c "^Executed" | sed "s/^/[fuzz] replayed /"
fi
echo "[fuzz] fuzzing for ${secs}s"
"$out/fuzz_deck" "$out/corpus" -dict="$out/deck.dict" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
  -max_len=8192 -artifact_prefix="$out/crashes/" -print_final_stats=1 2>&1 | tee "$out/fuzz.log" | grep -E "^#[0-9]+.*(pulse|DONE)|ERROR|SUMMARY|stat::" || true
if ls "$out/crashes/"* >/dev/null 2>&1; then
  echo "[fuzz] FAILED: crashing inputs in $out/crashes/"; ls "$out/crashes/"; exit 1
fi
echo "[fuzz] ok: no crash, hang or sanitizer report in ${secs}s (log: $out/fuzz.log)"
# the spec files of crush sweep and crush calibrate, the same number of seconds (tests/fuzz/fuzz_specs.py)
/usr/bin/python3 tests/fuzz/fuzz_specs.py "$PWD" "$out/specs" --seconds "$secs"
