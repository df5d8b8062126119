#!/usr/bin/env bash
# Ctrl-C on crush sweep and crush calibrate: exit 130, one line (no traceback), every crush run it
# started ended, and the partial results written (sweep_metrics.csv with the finished runs and
# 'not run' rows; iterations.csv). Usage: check_tool_interrupt.sh CRUSH SOURCE_DIR SCRATCH
set -u
exe=$1 src=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir"
fail() { echo "FAIL: $*"; kill $(jobs -p) 2>/dev/null; exit 1; }
# a sweep of 6 continuum runs, one at a time
cat > "$dir/spec.yaml" <<YAML
base: $src/inputs/sugar_continuum.yaml
jobs: 1
set: {output.snapshot_times: "[]"}
sweeps:
  - name: G
    label: G
    values: [0.05, 0.07, 0.1, 0.14, 0.2, 0.28]
    set: {materials.sugar.strength.shear_modulus: "{v}"}
YAML
interrupt() {  # NAME OUT WAIT_FOR_PATTERN CMD...
  local name=$1 out=$2 pat=$3; shift 3
  "$@" > "$dir/$name.out" 2> "$dir/$name.err" &
  local pid=$!
  ( sleep 300; kill -KILL "$pid" ) >/dev/null 2>&1 &  # a watchdog: never a hung test
  local dog=$!
  for _ in $(seq 600); do grep -q "$pat" "$dir/$name.out" 2>/dev/null && break; sleep 0.1; done
  grep -q "$pat" "$dir/$name.out" || fail "$name: never printed '$pat': $(cat "$dir/$name.err")"
  kill -INT "$pid"
  wait "$pid"; local rc=$?
  kill "$dog" 2>/dev/null
  [ "$rc" = 130 ] || fail "$name: exit $rc after SIGINT, not 130: $(cat "$dir/$name.err")"
  grep -q Traceback "$dir/$name.err" && fail "$name: a traceback: $(cat "$dir/$name.err")"
  [ "$(grep -c . "$dir/$name.err")" = 1 ] || fail "$name: not one line on stderr: $(cat "$dir/$name.err")"
  grep -q "interrupted" "$dir/$name.err" || fail "$name: the line does not say interrupted"
  local left=""
  for _ in $(seq 30); do  # the tool waited for its runs; allow a process table a moment to catch up
    left=$(pgrep -af -- "crush run .*--out $out/runs" || true)
    [ -z "$left" ] && break
    sleep 0.1
  done
  [ -z "$left" ] || fail "$name: crush runs left running: $left"
}
interrupt sweep "$dir/sw" "\[1/6\]" "$exe" sweep "$dir/spec.yaml" --out "$dir/sw"
csv=$dir/sw/sweep_metrics.csv
[ -f "$csv" ] || fail "sweep: no sweep_metrics.csv after the interrupt"
ok=$(grep -c ",ok," "$csv"); notrun=$(grep -c ",not run," "$csv")
[ "$ok" -ge 1 ] || fail "sweep: the finished run is not in sweep_metrics.csv"
[ $((ok + notrun)) -ge 5 ] || fail "sweep: rows missing: $(cat "$csv")"
echo "sweep: exit 130, one line ($(cat "$dir/sw.err" 2>/dev/null || cat "$dir/sweep.err")), $ok ok and $notrun not run"
# a calibration, interrupted after its first iteration
cp "$src/inputs/calibrate/sugar_continuum.yaml" "$dir/cal.yaml"
sed -i "s|^base: .*|base: $src/inputs/sugar_continuum.yaml|" "$dir/cal.yaml"
interrupt calibrate "$dir/cal" "iteration  1" "$exe" calibrate "$dir/cal.yaml" --out "$dir/cal" --jobs 2
[ -f "$dir/cal/iterations.csv" ] || fail "calibrate: no iterations.csv after the interrupt"
[ "$(wc -l < "$dir/cal/iterations.csv")" -ge 2 ] || fail "calibrate: iterations.csv has no iteration"
ls "$dir"/cal/runs/*/snap_00000.h5 >/dev/null 2>&1 && fail "calibrate: a run kept its snapshots (only summary and gauges are kept)"
echo "calibrate: exit 130, one line ($(cat "$dir/calibrate.err")), iterations.csv kept, runs trimmed"
echo "tool interrupt ok"
