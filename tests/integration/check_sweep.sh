#!/usr/bin/env bash
# crush sweep: a failed run is a row with its error and does not stop the others; the runs at a
# time share the cores (each gets cores / jobs OpenMP threads unless OMP_NUM_THREADS is set: every
# run taking every core oversubscribed the machine, ~6x slower).
set -uo pipefail
exe=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
cat > "$work/spec.yaml" <<SPEC
base: $src/inputs/verification/mk_piston.yaml
sweeps:
  - name: P_c
    values: [1.18e-3, -1.0, 2.36e-3]
    set:
      materials.sugar.porous.menikoff_kober.P_c: "{v}"
      time.end: "0.5 + 0 * {v}"
SPEC
env -u OMP_NUM_THREADS "$exe" sweep "$work/spec.yaml" --out "$work/out"; rc=$?
[ $rc -eq 1 ] || { echo "expected exit 1 (one failed run), got $rc"; exit 1; }
csv="$work/out/sweep_metrics.csv"
cat "$csv"
[ "$(grep -c ',ok,' "$csv")" -eq 2 ] || { echo "expected two ok rows"; exit 1; }
grep -q "failed,2,.*out of range" "$csv" || { echo "the failed row lacks its error"; exit 1; }
[ -f "$work/out/P_c_overlay.png" ] || { echo "no overlay plot"; exit 1; }
want=$(( $(nproc) / 2 )); [ "$want" -ge 1 ] || want=1
for s in "$work"/out/runs/*/summary.json; do
  t=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1])).get('threads'))" "$s")
  [ "$t" = "$want" ] || { echo "$s: ran on $t threads, want $want (cores $(nproc) / 2 runs at a time)"; exit 1; }
done
echo "ok   each run on $want thread(s)"
echo ok
