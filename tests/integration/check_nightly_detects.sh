#!/usr/bin/env bash
# The nightly must catch a real change of the gauge histories: run it with a perturbed deck and
# require exit 1 AND a **FAIL** row in its report (a crash, a missing reference or a deck that
# failed to run must not pass as a detected regression).
set -uo pipefail
exe=$1; root=$2; out=$3
/usr/bin/python3 "$root/ci/nightly.py" --quick --no-plots --crush "$exe" --out "$out" --set hydro.q1=0.9; rc=$?
report="$out/report.md"
[ "$rc" -eq 1 ] || { echo "FAIL: nightly exit $rc, expected 1 (a regression)"; exit 1; }
[ -f "$report" ] || { echo "FAIL: no report at $report"; exit 1; }
if grep -q "FAILED TO RUN\|NO REFERENCE" "$report"; then echo "FAIL: a deck did not run or had no reference:"; grep "FAILED TO RUN\|NO REFERENCE" "$report"; exit 1; fi
rows=$(grep -c '\*\*FAIL\*\*' "$report")
[ "$rows" -ge 1 ] || { echo "FAIL: exit 1 but no **FAIL** row in the report"; exit 1; }
echo "ok: the perturbed run is a regression ($rows metric rows FAIL)"
