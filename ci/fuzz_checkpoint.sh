#!/usr/bin/env bash
# crush: fuzz the checkpoint reader and the restart that follows it, with libFuzzer + ASan + UBSan.
#   bash ci/fuzz_checkpoint.sh [SECONDS]        (default 60; the recorded run is a 600 s run)
# Builds all of crush with clang on a Serial Kokkos (ci/setup.sh clang-serial, ~3 min once) into
# build/fuzz-ckpt, writes seed checkpoints with that crush (a many-body contact case with strength
# and snapshots, a porous MK piston, an rz Sedov), replays tests/fuzz/ckpt_regressions/, then
# fuzzes (tests/fuzz/fuzz_checkpoint.cpp says how the inputs spoil a checkpoint and what the
# oracle is). Crashing inputs land in build/fuzz-ckpt/crashes/: add each one to
# tests/fuzz/ckpt_regressions/ after fixing it. The last line says how many inputs ran and how each
# ended; the whole log is build/fuzz-ckpt/fuzz.log.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
secs="${1:-60}"
bash ci/setup.sh clang-serial
out=build/fuzz-ckpt
cmake -S . -B "$out" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCRUSH_KOKKOS_PREFIX="$PWD/.deps/kokkos-serial-clang" \
  -DCMAKE_CXX_FLAGS="-O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCRUSH_FUZZ=ON -DCRUSH_BUILD_TESTS=OFF -DCRUSH_BUILD_BENCHMARKS=OFF >"$out.cmake.log" 2>&1 \
  || { tail -20 "$out.cmake.log"; exit 1; }
echo "[fuzz-ckpt] building $out (clang, ASan + UBSan + libFuzzer coverage)"
cmake --build "$out" --target crush fuzz_checkpoint -j"$(nproc)" >"$out.build.log" 2>&1 || { tail -30 "$out.build.log"; exit 1; }

export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 OMP_PROC_BIND=false
# seed checkpoints, written by the sanitized crush itself (paths relative to the repository root,
# where the fuzzer runs: the decks' placements files resolve as in a real restart)
seeds=$out/seeds
rm -rf "$seeds"; mkdir -p "$seeds"
mkseed() {  # name deck --set...
  local name=$1 deck=$2; shift 2
  "$out/crush" run "$deck" --out "$seeds/$name" --quiet --set checkpoint.at_end=true "$@" >/dev/null
  ls "$seeds/$name"/checkpoints/ckpt_*.h5 | tail -1
}
list=$(mkseed grains inputs/verification/contact_grains.yaml --set time.end=0.3 --set "output.snapshot_times=[0.1, 0.2]")
list+=:$(mkseed mk inputs/verification/mk_piston.yaml --set mesh.blocks.stack.0.nx=60 --set time.end=0.5)
list+=:$(mkseed rz inputs/verification/sedov_spherical.yaml --set mesh.blocks.ny=12 --set mesh.blocks.stack.0.nx=12 --set time.end=0.05)
export CRUSH_FUZZ_CKPT=$list
echo "[fuzz-ckpt] seeds: ${list//:/ }"

mkdir -p "$out/corpus" "$out/crashes"
# a few starting inputs: each seed untouched, both modes
for i in 0 1 2 3 4 5; do printf "\\x$(printf %02x $i)\\x00\\x00\\x00\\x00\\x00\\x00" > "$out/corpus/start_$i"; done
if [ -d tests/fuzz/ckpt_regressions ] && [ -n "$(ls tests/fuzz/ckpt_regressions)" ]; then
  echo "[fuzz-ckpt] replaying tests/fuzz/ckpt_regressions"
  "$out/fuzz_checkpoint" tests/fuzz/ckpt_regressions/* 2>&1 | grep -c "^Executed" | sed "s/^/[fuzz-ckpt] replayed /"
fi
echo "[fuzz-ckpt] fuzzing for ${secs}s"
rc=0
"$out/fuzz_checkpoint" "$out/corpus" -max_total_time="$secs" -timeout=30 -rss_limit_mb=4096 -max_len=256 -len_control=0 \
  -artifact_prefix="$out/crashes/" -print_final_stats=1 >"$out/fuzz.log" 2>&1 || rc=$?
grep -E "ERROR|SUMMARY|stat::number_of_executed_units|stat::new_units_added|\[fuzz_checkpoint\]|^#[0-9]+.*DONE" "$out/fuzz.log" || true
if [ "$rc" -ne 0 ] || ls "$out/crashes/"* >/dev/null 2>&1; then
  tail -20 "$out/fuzz.log"
  echo "[fuzz-ckpt] FAILED (exit $rc): crashing inputs in $out/crashes/ (log: $out/fuzz.log)"; ls "$out/crashes/" || true; exit 1
fi
n=$(grep -o "stat::number_of_executed_units: [0-9]*" "$out/fuzz.log" | awk '{print $2}' || true)
echo "[fuzz-ckpt] ok: ${n:-?} inputs in ${secs}s, no crash, hang, leak or sanitizer report (log: $out/fuzz.log)"
