#!/usr/bin/env bash
# Checkpoint / restart: a run stopped at any cycle and restarted gives gauge histories, final
# fields, the dt history and the snapshot series bit-identical to the uninterrupted run.
#   check_restart.sh CRUSH SRC WORK
# 1. for verification problems and the porous / strength cases: checkpoints every ~1/5 of the
#    run, restart from the first, a middle and the last one; compare byte for byte
# 2. SIGINT mid-run: exit 130, checkpoint + outputs so far, `--restart DIR` completes identically
# 3. SIGKILL (a crash) mid-run: restart from DIR.partial's newest checkpoint, identical
# 4. refusals (exit 2, nothing run): other crush version, other deck schema, not a checkpoint,
#    --set of a physics key, DECK together with --restart
# 5. extending a finished run: checkpoint.at_end + --restart --set time.end=...
set -uo pipefail
exe=$1; src=$2; work=$3
export OMP_PROC_BIND=false
rm -rf "$work"; mkdir -p "$work"
fail=0
py=/usr/bin/python3
say() { echo "$@"; }
bad() { echo "FAIL $*"; fail=1; }

same_run() {  # ref-dir test-dir label
  local f
  for f in gauges.csv final_zones.csv dt_history.csv fields.xdmf; do
    cmp -s "$1/$f" "$2/$f" || { bad "$3: $f differs from the uninterrupted run"; return 1; }
  done
  # snapshot contents (HDF5 files carry object timestamps, so compare the datasets)
  $py - "$1" "$2" <<'PY' || { bad "$3: snapshot fields differ"; return 1; }
import sys, glob, os, h5py, numpy as np
a, b = sys.argv[1], sys.argv[2]
fa = sorted(os.path.basename(p) for p in glob.glob(a + "/snap_*.h5"))
fb = sorted(os.path.basename(p) for p in glob.glob(b + "/snap_*.h5"))
assert fa == fb, (fa, fb)
for f in fa:
    with h5py.File(os.path.join(a, f)) as x, h5py.File(os.path.join(b, f)) as y:
        assert sorted(x) == sorted(y)
        for k in x:
            assert np.array_equal(x[k][()], y[k][()]), (f, k)
PY
  return 0
}

# ---- 1. restart from several cycles ----
for deck in verification/sod verification/saltzman verification/mk_piston \
            verification/palpha_piston verification/ep_piston verification/contact_impact \
            verification/contact_grains verification/sedov_spherical sugar_continuum sugar_continuum_relaxed; do
  name=$(basename $deck)
  d="$src/inputs/$deck.yaml"
  OMP_NUM_THREADS=2 "$exe" run "$d" --out "$work/$name.full" --quiet >/dev/null || { bad "$name: full run"; continue; }
  cycles=$($py -c "import json,sys; print(json.load(open(sys.argv[1]))['cycles'])" "$work/$name.full/summary.json")
  every=$(( cycles / 5 > 0 ? cycles / 5 : 1 ))
  OMP_NUM_THREADS=2 "$exe" run "$d" --out "$work/$name.ck" --quiet --set checkpoint.every_cycles=$every \
    --set checkpoint.keep=100 >/dev/null || { bad "$name: checkpointing run"; continue; }
  same_run "$work/$name.full" "$work/$name.ck" "$name (checkpoints written)" || continue
  mapfile -t cks < <(ls "$work/$name.ck/checkpoints/" | sort)
  n=${#cks[@]}
  [ "$n" -ge 3 ] || { bad "$name: only $n checkpoints"; continue; }
  for ck in "${cks[0]}" "${cks[$((n / 2))]}" "${cks[$((n - 1))]}"; do
    c=$(echo "$ck" | sed 's/^ckpt_0*\([0-9][0-9]*\)\.h5$/\1/')
    # restart on 1 thread: the continuation must not depend on the thread count either
    OMP_NUM_THREADS=1 "$exe" run --restart "$work/$name.ck/checkpoints/$ck" --out "$work/$name.r$c" --quiet \
      >/dev/null 2>"$work/$name.r$c.err" || { bad "$name: restart at cycle $c: $(cat "$work/$name.r$c.err")"; continue; }
    same_run "$work/$name.full" "$work/$name.r$c" "$name restarted at cycle $c of $cycles" &&
      say "ok   $name: restart at cycle $c of $cycles is bit-identical"
  done
done

# ---- 2. SIGINT ----
deck="$src/inputs/sugar_continuum.yaml"
ref="$work/sugar_continuum.full"
wait_for() {  # file pattern, pid: wait until the file has the pattern or the process ends
  for _ in $(seq 1 600); do
    grep -q "$2" "$1" 2>/dev/null && return 0
    kill -0 "$3" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}
OMP_NUM_THREADS=1 "$exe" run "$deck" --out "$work/sigint" --set output.progress_interval=0.3 \
  >"$work/sigint.out" 2>"$work/sigint.err" &
pid=$!
if wait_for "$work/sigint.err" "cycle" $pid; then
  kill -INT $pid; wait $pid; rc=$?
  if [ $rc -ne 130 ]; then bad "SIGINT: exit $rc, expected 130"
  elif ! grep -q '"status": "interrupted"' "$work/sigint/summary.json"; then bad "SIGINT: summary not marked interrupted"
  elif ! ls "$work/sigint/checkpoints/"ckpt_*.h5 >/dev/null 2>&1; then bad "SIGINT: no checkpoint"
  elif ! [ -s "$work/sigint/gauges.csv" ]; then bad "SIGINT: gauges so far not written"
  else
    at=$(ls "$work/sigint/checkpoints/")
    OMP_NUM_THREADS=2 "$exe" run --restart "$work/sigint" --quiet >/dev/null 2>"$work/sigint.r.err" || bad "SIGINT: restart failed"
    same_run "$ref" "$work/sigint" "SIGINT ($at) + restart" && say "ok   SIGINT: exit 130, $at, restart bit-identical"
  fi
else
  wait $pid; bad "SIGINT: the run ended before it could be interrupted"
fi

# ---- 3. SIGKILL: the crash leaves DIR.partial with its checkpoints ----
OMP_NUM_THREADS=1 "$exe" run "$deck" --out "$work/crash" --quiet --set checkpoint.every_cycles=700 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -n "$(ls "$work/crash.partial/checkpoints/" 2>/dev/null | grep -v tmp)" ] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.05
done
kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null
if [ -d "$work/crash" ]; then bad "SIGKILL: the run finished before it was killed"
else
  at=$(ls "$work/crash.partial/checkpoints/" | grep -v tmp | tail -1)
  OMP_NUM_THREADS=2 "$exe" run --restart "$work/crash" --quiet >/dev/null 2>"$work/crash.err" || bad "SIGKILL: restart failed: $(cat "$work/crash.err")"
  [ -d "$work/crash.partial" ] && bad "SIGKILL: crash.partial left behind"
  same_run "$ref" "$work/crash" "SIGKILL ($at) + restart" && say "ok   SIGKILL: restart from $at in crash.partial is bit-identical"
fi

# ---- 3b. wall-clock checkpoints, checkpoint.keep ----
OMP_NUM_THREADS=1 "$exe" run "$deck" --out "$work/wall" --quiet --set checkpoint.every_seconds=0.25 \
  --set checkpoint.keep=2 >/dev/null 2>&1 || bad "every_seconds: run failed"
nw=$(ls "$work/wall/checkpoints/" 2>/dev/null | grep -c '^ckpt_.*\.h5$')
if [ "$nw" -lt 1 ] || [ "$nw" -gt 2 ]; then bad "every_seconds/keep=2: $nw checkpoints kept"
else
  first=$(ls "$work/wall/checkpoints/" | head -1)
  OMP_NUM_THREADS=2 "$exe" run --restart "$work/wall/checkpoints/$first" --out "$work/wall.r" --quiet >/dev/null 2>&1 ||
    bad "every_seconds: restart failed"
  same_run "$ref" "$work/wall.r" "wall-clock checkpoint $first + restart" &&
    say "ok   every_seconds: $nw checkpoint(s) kept (keep=2), restart from $first bit-identical"
fi

# ---- 4. refusals ----
ck=$(ls "$work/sod.ck/checkpoints/"* | head -1)
refuse() {  # label expected-message args...
  local label=$1 msg=$2; shift 2
  "$exe" run "$@" --out "$work/refused" --quiet >/dev/null 2>"$work/refuse.err"; local rc=$?
  if [ $rc -ne 2 ]; then bad "refuse $label: exit $rc, expected 2"
  elif ! grep -qF -- "$msg" "$work/refuse.err"; then bad "refuse $label: message '$msg' missing: $(cat "$work/refuse.err")"
  elif [ -e "$work/refused" ] || [ -e "$work/refused.partial" ]; then bad "refuse $label: something was written"
  else say "ok   refused $label: $(head -1 "$work/refuse.err")"; fi
}
cp "$ck" "$work/other_version.h5"; cp "$ck" "$work/other_schema.h5"
$py - "$work/other_version.h5" "$work/other_schema.h5" <<'PY'
import sys, h5py, numpy as np
for f, key, val in [(sys.argv[1], "meta/crush_version", b"0.0.1"), (sys.argv[2], "meta/schema_hash", b"0123456789abcdef")]:
    with h5py.File(f, "r+") as h:
        del h[key]
        h[key] = np.frombuffer(val, dtype=np.int8)
PY
echo "not hdf5" > "$work/garbage.h5"
refuse "other version" "written by crush 0.0.1" --restart "$work/other_version.h5"
refuse "other schema" "another deck schema" --restart "$work/other_schema.h5"
refuse "not a checkpoint" "garbage.h5" --restart "$work/garbage.h5"
refuse "missing file" "no such checkpoint" --restart "$work/nothing_here.h5"
refuse "physics key" "only time.end, time.max_cycles" --restart "$ck" --set hydro.q1=0.2
refuse "deck and restart" "--restart takes the deck from the checkpoint" "$src/inputs/verification/sod.yaml" --restart "$ck"

# ---- 5. extend a finished run ----
sod="$src/inputs/verification/sod.yaml"
OMP_NUM_THREADS=2 "$exe" run "$sod" --out "$work/extend" --quiet --set time.end=0.1 --set checkpoint.at_end=true >/dev/null
OMP_NUM_THREADS=2 "$exe" run --restart "$work/extend" --quiet --set time.end=0.2 >/dev/null 2>"$work/extend.err" || bad "extend: restart failed: $(cat "$work/extend.err")"
ft=$($py -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['final_time'], s['restarts'])" "$work/extend/summary.json")
[ "$ft" = "0.2 1" ] && say "ok   extended a finished run from t = 0.1 to 0.2" || bad "extend: final_time/restarts = $ft"

[ $fail -eq 0 ] && echo "restart: all checks passed"
exit $fail
