#!/usr/bin/env bash
# Gauges and final fields must be bit-identical on 1 and 2 OpenMP threads, and so must every
# diagnostic of summary.json but the timings and the thread count (the energy balance, the works,
# the momentum, the gauge metrics, the contact statistics).
set -euo pipefail
exe=$1; work=$2; shift 2
rm -rf "$work"; mkdir -p "$work"
fail=0
for deck in "$@"; do
  name=$(basename "$deck" .yaml)
  for t in 1 2; do
    OMP_NUM_THREADS=$t OMP_PROC_BIND=false "$exe" run "$deck" --out "$work/$name.t$t" --quiet >/dev/null
  done
  for f in gauges.csv final_zones.csv dt_history.csv; do
    if cmp -s "$work/$name.t1/$f" "$work/$name.t2/$f"; then echo "identical: $name/$f"
    else echo "DIFFERENT: $name/$f (1 vs 2 threads)"; fail=1; fi
  done
  if python3 - "$work/$name.t1/summary.json" "$work/$name.t2/summary.json" <<'PY'
import json, sys
timing = {"wall_seconds", "wall_seconds_total", "zone_cycles_per_second", "threads", "search_seconds", "enforce_seconds"}
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in timing}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
a, b = (strip(json.load(open(p))) for p in sys.argv[1:3])
if a != b:
    for k in a:
        if a.get(k) != b.get(k):
            print(f"  {k}: {a.get(k)!r:.80} vs {b.get(k)!r:.80}")
    sys.exit(1)
PY
  then echo "identical: $name/summary.json (but timings)"
  else echo "DIFFERENT: $name/summary.json (1 vs 2 threads)"; fail=1; fi
done
exit $fail
