#!/usr/bin/env bash
# Reliability II, resource bounds and misleading messages: a typo must not take the
# machine, and each refusal says what and why (exit 2, nothing written).
#   check_resource_bounds.sh CRUSH SOURCE_DIR SCRATCH
set -uo pipefail
exe=$1 src=$2 work=$3
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail=0
expect() {  # label expected-rc expected-text command...
  local label=$1 want=$2 text=$3; shift 3
  local out rc
  out=$(timeout 20 "$@" 2>&1); rc=$?
  if [ "$rc" != "$want" ]; then echo "FAIL $label: exit $rc, expected $want: $out" | head -3; fail=1; return; fi
  if ! grep -q -- "$text" <<< "$out"; then echo "FAIL $label: no '$text' in: $out" | head -3; fail=1; return; fi
  echo "ok   $label: $(grep -m1 -- "$text" <<< "$out")"
}
sod=$src/inputs/verification/sod.yaml
expect "a device is not a deck (used to read /dev/zero forever)" 2 "not a regular file" "$exe" check /dev/zero
expect "a directory is not a deck (used to say 'the deck is empty')" 2 "is a directory, not a deck file" "$exe" check "$work"
truncate -s 70M huge.yaml
expect "a deck over 64 MB is refused before reading" 2 "larger than a deck may be (64 MB)" "$exe" check huge.yaml
expect "a mesh larger than the machine is refused at check time" 2 "zones need ~" \
  "$exe" check "$sod" --set mesh.blocks.ny=1000000 --set mesh.blocks.stack.0.nx=10000000
expect "CRUSH_MAX_MEMORY_GB caps it" 2 "(CRUSH_MAX_MEMORY_GB)" env CRUSH_MAX_MEMORY_GB=0.0001 "$exe" check "$sod"
/usr/bin/python3 - "$sod" <<'PY'
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
d.setdefault("output", {})["snapshot_times"] = [i * 1e-5 for i in range(10001)]
yaml.safe_dump(d, open("many_snapshots.yaml", "w"))
PY
expect "10001 snapshot times are refused" 2 "10001 snapshot times: more than the 10000" "$exe" check many_snapshots.yaml
expect "--out without a value says so (used to say 'unknown option')" 2 "option '--out' needs a value" "$exe" run "$sod" --out
expect "--set without a value says so" 2 "option '--set' needs a value" "$exe" check "$sod" --set
expect "an energy deposit outside the mesh is refused (used to go to the nearest zone)" 2 "is outside the mesh" \
  "$exe" check "$src/inputs/verification/sedov.yaml" --set initial.energy_deposits.0.x=5.0
[ -e "$work/huge" ] || [ -e runs ] && { echo "FAIL something was written"; fail=1; }
[ $fail = 0 ] && echo "PASS: resource bounds and messages"
exit $fail
