#!/usr/bin/env bash
# The sugar mesoscale case (inputs/sugar_mesoscale.yaml) over its first 3 us -- the flyer hits the
# face, the wave crosses the face and starts compacting the grains -- checked as the issue asks:
#  1. 1 vs 2 threads: gauges, final fields and dt history bit-identical;
#  2. restart from a middle checkpoint (on 1 thread) bit-identical to the uninterrupted run;
#  3. conservation: total energy (boundary and contact work included) to 1e-10 of the total, x
#     momentum to 1e-10 (nothing but contact acts along x), no overlap at any snapshot beyond the
#     deck's contact tolerance (summary.json "overlap", checked geometrically from the snapshots);
#  4. the wave has reached the grains: the input gauge has arrived and moves at 100-400 m/s;
#  5. at the deck's own resolution (5 x 5), to 6 us (the wave half across the specimen, grains
#     crushed into pores, reflex corners), every 0.5 us: no node deeper than a tenth of the contact
#     tolerance in another grain (0.53 um; the deepest is ~0.1 um). Before the projection knew a
#     vertex's angle, a node past a crushed grain's reflex corner read as outside (at 3 x 3:
#     1.0-1.8 um from 4 us, 9-25 um after 9 us).
set -uo pipefail
exe=$1; src=$2; work=$3
export OMP_PROC_BIND=false
rm -rf "$work"; mkdir -p "$work"
deck="$src/inputs/sugar_mesoscale.yaml"
# 1-4 at 3 x 3 zones a grain (the deck's is 5 x 5): the same kernels and code paths at less than
# half the cost; 5 at the deck's own
S=(--set time.end=3.0 --set "output.snapshot_times=[1.0,2.5,3.0]" --set mesh.layers.stack.sugar.zones_per_side=3)
fail=0
bad() { echo "FAIL $*"; fail=1; }
OMP_NUM_THREADS=2 "$exe" run "$deck" --out "$work/t2" --quiet "${S[@]}" --set checkpoint.every_cycles=250 \
  --set checkpoint.keep=100 >/dev/null || bad "2-thread run"
OMP_NUM_THREADS=1 "$exe" run "$deck" --out "$work/t1" --quiet "${S[@]}" >/dev/null || bad "1-thread run"
for f in gauges.csv final_zones.csv dt_history.csv; do
  cmp -s "$work/t1/$f" "$work/t2/$f" && echo "ok   1 vs 2 threads: $f identical" || bad "1 vs 2 threads: $f differs"
done
mapfile -t cks < <(ls "$work/t2/checkpoints/" 2>/dev/null | sort)
n=${#cks[@]}
if [ "$n" -ge 2 ]; then
  ck=${cks[$((n / 2))]}
  OMP_NUM_THREADS=1 "$exe" run --restart "$work/t2/checkpoints/$ck" --out "$work/r" --quiet >/dev/null 2>"$work/r.err" \
    || bad "restart from $ck: $(cat "$work/r.err")"
  for f in gauges.csv final_zones.csv dt_history.csv; do
    cmp -s "$work/r/$f" "$work/t2/$f" && echo "ok   restart from $ck: $f identical" || bad "restart from $ck: $f differs"
  done
else
  bad "only $n checkpoints"
fi
OMP_NUM_THREADS=2 "$exe" run "$deck" --out "$work/long" --quiet --set time.end=6.0 \
  --set "output.snapshot_times=[0.5,1,1.5,2,2.5,3,3.5,4,4.5,5,5.5,6]" >/dev/null || bad "6 us run"
/usr/bin/python3 - "$work/long/summary.json" <<'PY' || fail=1
import json, sys
o = json.load(open(sys.argv[1]))["overlap"]
worst = max(o["snapshots"], key=lambda s: s["max_depth_cm"])
ok = len(o["snapshots"]) >= 12 and o["max_depth_cm"] <= 0.1 * o["tolerance_cm"]
print(("ok   " if ok else "FAIL ") + f"to 6 us, {len(o['snapshots'])} snapshots: deepest overlap {o['max_depth_cm'] * 1e4:.3f} um "
      f"(t = {worst['t']}, node {worst['deepest']['node']} of body {worst['deepest']['body']} in body "
      f"{worst['deepest']['of_body']}) <= 0.1 x tolerance = {0.1 * o['tolerance_cm'] * 1e4:.3f} um")
sys.exit(0 if ok else 1)
PY
/usr/bin/python3 - "$work/t2/summary.json" <<'PY' || fail=1
import json, sys
s = json.load(open(sys.argv[1]))
ok = True
def check(cond, msg):
    global ok
    print(("ok   " if cond else "FAIL ") + msg)
    ok = ok and cond
check(abs(s["relative_energy_change"]) < 1e-10, f"total energy balanced: relative change {s['relative_energy_change']:.2e}")
check(abs(s["momentum_x_relative_change"]) < 1e-10, f"x momentum: relative change {s['momentum_x_relative_change']:.2e}")
o = s["overlap"]
check(len(o["snapshots"]) >= 3 and o["within_tolerance"],
      f"overlap at {len(o['snapshots'])} snapshots: deepest {o['max_depth_cm'] * 1e4:.3f} um <= {o['tolerance_cm'] * 1e4:.3f} um")
m = s["gauge_metrics"]["input"]
check(m["valid"] == "yes" and 100 < m["plateau_m_per_s"] < 400 and 2.0 < m["arrival_us"] < 2.8,
      f"input gauge: arrival {m['arrival_us']:.3f} us, {m['plateau_m_per_s']:.1f} m/s")
check(s["contact"]["max_active_pairs"] > 500, f"contact active: {s['contact']['max_active_pairs']} pairs pushed at once")
sys.exit(0 if ok else 1)
PY
exit $fail
