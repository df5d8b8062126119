#!/usr/bin/env bash
# benchmarks/track.py and best_of.py on synthetic Google Benchmark JSON: a rate more than 10% below
# the best stored on the same machine class fails and is listed in --flagged; one within 10% passes;
# another machine class is not compared; best_of keeps the higher rate; --store writes a result.
# usage: check_bench_track.sh SOURCE_DIR SCRATCH_DIR
set -euo pipefail
src=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir/results"
py=/usr/bin/python3
bench() {  # FILE MHZ RATE_A RATE_B
  cat >"$1" <<JSON
{"context": {"num_cpus": 2, "mhz_per_cpu": $2, "kokkos_backend": "OpenMP"},
 "benchmarks": [{"name": "BM_A/real_time", "zone_cycles_per_s": $3},
                {"name": "BM_B/640/real_time", "zone_cycles_per_s": $4}]}
JSON
}
echo '{"machine": "2cpu-1000MHz-OpenMP", "date": "d", "commit": "c", "rates": {"BM_A@1": 100.0, "BM_A@2": 200.0, "BM_B/640@1": 50.0, "BM_B/640@2": 90.0}}' \
  >"$dir/results/20000101-0000_c.json"
fail() { echo "FAIL: $*"; exit 1; }

# within 10% everywhere: exit 0, nothing flagged
bench "$dir/t1.json" 1000 95 48; bench "$dir/t2.json" 1000 185 85
$py "$src/benchmarks/track.py" "$dir/t1.json" "$dir/t2.json" --results "$dir/results" --flagged "$dir/f.txt" >/dev/null ||
  fail "rates within 10% of the best were called a regression"
[ ! -s "$dir/f.txt" ] || fail "flagged file not empty: $(cat "$dir/f.txt")"

# BM_B/640 on 2 threads 20% below: exit 1, flagged exactly that one
bench "$dir/t2.json" 1000 185 72
if $py "$src/benchmarks/track.py" "$dir/t1.json" "$dir/t2.json" --results "$dir/results" --flagged "$dir/f.txt" >/dev/null; then
  fail "a 20% drop passed"
fi
[ "$(cat "$dir/f.txt")" = "BM_B/640@2" ] || fail "flagged: '$(cat "$dir/f.txt")', expected BM_B/640@2"

# best_of keeps the better of two runs: the confirmation round recovers the rate
bench "$dir/t2_c1.json" 1000 150 88
$py "$src/benchmarks/best_of.py" "$dir/t2.json" "$dir/t2.json" "$dir/t2_c1.json"
$py "$src/benchmarks/track.py" "$dir/t1.json" "$dir/t2.json" --results "$dir/results" >/dev/null ||
  fail "after best_of the 88 (2% below) still failed"

# another machine class is not compared with these results
bench "$dir/o1.json" 3000 1 1; bench "$dir/o2.json" 3000 1 1
$py "$src/benchmarks/track.py" "$dir/o1.json" "$dir/o2.json" --results "$dir/results" >/dev/null ||
  fail "a different machine class was compared"

# --store writes one more result of this class
$py "$src/benchmarks/track.py" "$dir/t1.json" "$dir/t2.json" --results "$dir/results" --store >/dev/null
[ "$(ls "$dir/results" | wc -l)" -eq 2 ] || fail "--store did not write one result"
grep -l '"BM_B/640@2": 88' "$dir/results"/*.json | grep -qv 20000101-0000_c ||
  fail "the stored result lacks the merged rate"
echo "ok"
