#!/usr/bin/env bash
# crush sweep: a failed run is a row with its error and does not stop the others.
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
"$exe" sweep "$work/spec.yaml" --out "$work/out"; rc=$?
[ $rc -eq 1 ] || { echo "expected exit 1 (one failed run), got $rc"; exit 1; }
csv="$work/out/sweep_metrics.csv"
cat "$csv"
[ "$(grep -c ',ok,' "$csv")" -eq 2 ] || { echo "expected two ok rows"; exit 1; }
grep -q "failed,2,.*out of range" "$csv" || { echo "the failed row lacks its error"; exit 1; }
[ -f "$work/out/P_c_overlay.png" ] || { echo "no overlay plot"; exit 1; }
echo ok
