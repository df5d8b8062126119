#!/usr/bin/env bash
# Gauges and final fields must be bit-identical on 1 and 2 OpenMP threads.
set -euo pipefail
exe=$1; work=$2; shift 2
rm -rf "$work"; mkdir -p "$work"
fail=0
for deck in "$@"; do
  name=$(basename "$deck" .yaml)
  for t in 1 2; do
    OMP_NUM_THREADS=$t OMP_PROC_BIND=false "$exe" run "$deck" --out "$work/$name.t$t" --quiet >/dev/null
  done
  for f in gauges.csv final_zones.csv; do
    if cmp -s "$work/$name.t1/$f" "$work/$name.t2/$f"; then echo "identical: $name/$f"
    else echo "DIFFERENT: $name/$f (1 vs 2 threads)"; fail=1; fi
  done
done
exit $fail
