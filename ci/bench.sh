#!/usr/bin/env bash
# crush: run the benchmarks on 1 and 2 threads (OMP_PROC_BIND/OMP_PLACES set), write Google
# Benchmark JSON, and print one table with zone-cycles/s and ns per zone-cycle.
# Then compares with the results stored under benchmarks/results/ (same machine class): prints the
# speed-up over the previous one and fails when a rate drops more than 10% below the best stored.
# The machine is a shared VM whose speed moves in phases of minutes: every benchmark runs in
# --rounds rounds (default 2), each round 1 thread then 2 threads, and the best rate of each
# benchmark and thread count is kept (benchmarks/best_of.py), so both columns see the same phases.
# A benchmark that falls more than 10% below the best stored runs --confirm more rounds (default 2;
# only the flagged ones) before the comparison is final: a phase of the VM that hit one benchmark
# passes, a real regression stays below. Only the final comparison stores (--store) or fails.
# (the default filter leaves out BM_Case_SugarMesoscale, ~4 min a round: --filter BM_ runs it too)
# Before every round the load of other processes is read: a round on a busy machine is reported,
# and the script stores nothing and exits 3.
# usage: bash ci/bench.sh [--filter REGEX] [--out DIR] [--min-time S] [--rounds N] [--confirm N] [--store]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
filter="-BM_Case_SugarMesoscale" out="build/bench" mt=0.3 rounds=2 confirm=2 store=""
while [ $# -gt 0 ]; do
  case "$1" in
    --filter) filter=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --min-time) mt=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --confirm) confirm=$2; shift 2 ;;
    --store) store=--store; shift ;;
    *) echo "unknown option $1"; exit 2 ;;
  esac
done
bash ci/setup.sh openmp
cmake --preset openmp >/dev/null
cmake --build --preset openmp --target crush_bench
mkdir -p "$out"
bench_run() {  # THREADS FILTER OUT.json
  OMP_NUM_THREADS=$1 OMP_PROC_BIND=spread OMP_PLACES=threads ./build/openmp/benchmarks/crush_bench \
    --benchmark_filter="$2" --benchmark_min_time="$mt" --benchmark_out="$3" --benchmark_out_format=json >/dev/null
}
# A figure measured while another process holds a core is not this machine's speed (a 2-thread
# run waits on the busy core at every barrier): the load of other processes is read before each
# round, and a busy round is said, written into busy.txt, and keeps --store from storing.
rm -f "$out/busy.txt"
others_load() {  # the cores' worth of CPU other processes use over 0.5 s
  /usr/bin/python3 -c 'import sys; sys.path.insert(0, "tools"); from crush_tools.common import free_cores; c, f = free_cores(0.5); print(c - f)'
}
for r in $(seq "$rounds"); do
  for t in 1 2; do
    busy=$(others_load)
    if [ "$busy" != 0 ]; then
      echo "[crush bench] WARNING: $busy of $(nproc) cores busy with other processes before round $r ($t thread(s)): its figures are not this machine's" | tee -a "$out/busy.txt"
      uptime | tee -a "$out/busy.txt"
    fi
    echo "[crush bench] round $r of $rounds, $t thread(s)"
    bench_run "$t" "$filter" "$out/bench_t${t}_r$r.json"
  done
done
for t in 1 2; do
  /usr/bin/python3 benchmarks/best_of.py "$out/bench_t$t.json" $(seq -f "$out/bench_t${t}_r%g.json" "$rounds")
done
# drops below the stored best: run those again (--confirm rounds) and keep the best of all rounds
rm -f "$out"/bench_t*_c*.json
if [ "$confirm" -gt 0 ] &&
  ! /usr/bin/python3 benchmarks/track.py "$out/bench_t1.json" "$out/bench_t2.json" --flagged "$out/flagged.txt" \
    >"$out/track_first.txt"; then
  echo "[crush bench] below the stored best: $(tr '\n' ' ' <"$out/flagged.txt")-- $confirm more round(s) of those"
  for r in $(seq "$confirm"); do
    for t in 1 2; do
      names=$(sed -n "s/@$t\$//p" "$out/flagged.txt")
      [ -n "$names" ] || continue
      regex=$(/usr/bin/python3 -c 'import re,sys; print("^(" + "|".join(re.escape(n) for n in sys.argv[1:]) + ")(/real_time)?$")' $names)
      bench_run "$t" "$regex" "$out/bench_t${t}_c$r.json"
    done
  done
  for t in 1 2; do
    extra=$(ls "$out"/bench_t${t}_c*.json 2>/dev/null || true)
    [ -z "$extra" ] || /usr/bin/python3 benchmarks/best_of.py "$out/bench_t$t.json" "$out/bench_t$t.json" $extra
  done
fi
/usr/bin/python3 benchmarks/report.py "$out/bench_t1.json" "$out/bench_t2.json"
if [ -s "$out/busy.txt" ]; then
  echo "[crush bench] MEASURED ON A BUSY MACHINE (see $out/busy.txt): not stored, not a regression verdict"
  [ -z "$store" ] || echo "[crush bench] --store refused: rerun on an idle machine"
  exit 3
fi
/usr/bin/python3 benchmarks/track.py "$out/bench_t1.json" "$out/bench_t2.json" $store
