#!/usr/bin/env bash
# Runs over MPI ranks (mpirun -np N crush run DECK) against the one-process run:
#  1. gauges.csv, final_zones.csv and dt_history.csv byte-identical on 1 (mpirun -np 1), 2, 3 and 4
#     (and summary.json the same but its timings: energies, works, momentum, gauge metrics)
#     ranks: a shock tube, a blast, Saltzman's piston, an elastic-plastic piston, the polar Noh
#     mesh with the edge viscosity (two ghost layers), contact (flyer on plate, the 10 x 10 grains),
#     the sugar continuum cell (planar and rz) with its tracers, and the mesoscale case to 2 us;
#     on 3 ranks a spherical blast (rz), a pressure-loaded sphere and the flyer plate in rz (the
#     divided contact's rz state);
#     the contact divided: each rank holds less than the whole surface, chosen again as grains move,
#     and crush check --ranks foresees what it holds;
#  2. a checkpoint written on 2 ranks restarts on 3 ranks and on one process, byte-identical;
#  3. a failure that one rank finds (a NaN in one zone) ends every rank with exit 3, the zone
#     named once, the failure record the one-process run's; a contact failure (candidate overflow)
#     gives the one-process message;
#  4. what does not run over ranks yet (the penalty contact) is exit 2 with one message, nothing run;
#  5. a rank killed from outside ends the run in bounded time.
set -uo pipefail
exe=$1; src=$2; work=$3; mpirun=${4:-mpirun}
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
rm -rf "$work"; mkdir -p "$work"
fail=0
bad() { echo "FAIL $*"; fail=1; }
ok() { echo "ok   $*"; }
mpi=("$mpirun" --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
one() { "$exe" run "$@" --threads 1 --quiet >/dev/null 2>&1; }
ranks() { local n=$1; shift; timeout 300 "${mpi[@]}" -np "$n" "$exe" run "$@" --threads 1 --quiet >/dev/null 2>&1; }
same3() {  # same3 DIR_A DIR_B: the three byte-identical outputs
  for f in gauges.csv final_zones.csv dt_history.csv; do cmp -s "$1/$f" "$2/$f" || return 1; done
}
same() {  # same DIR_A DIR_B: the three outputs, and summary.json but its timings
  same3 "$1" "$2" || return 1
  python3 - "$1/summary.json" "$2/summary.json" <<'PY' || return 1
import json, sys
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items()
                if "second" not in k and k not in ("threads", "ranks", "deck", "last_checkpoint", "restarts", "restarted_at_cycle")}
    return [strip(v) for v in o] if isinstance(o, list) else o
a, b = (strip(json.load(open(f))) for f in sys.argv[1:])
sys.exit(0 if a == b else 1)
PY
}

# 1. byte-identical on 1-4 ranks (and on 3 for two more kinds: rz, a pressure load); the mesoscale
#    case at 3 x 3 zones a grain (its deck's 5 x 5 has the same code paths at 2x the cost)
for spec in verification/sod verification/sedov verification/saltzman verification/ep_piston \
            verification/noh_cylindrical verification/contact_impact verification/contact_grains \
            sugar_continuum:time.end=2.0 sugar_continuum_rz:time.end=2.0 sugar_mesoscale:time.end=2.0:mesh.layers.stack.sugar.zones_per_side=3 \
            verification/sedov_spherical@3 verification/lame_sphere@3 verification/contact_impact:geometry=rz@3; do
  counts="1 2 3 4"; case $spec in *@*) counts=${spec#*@}; spec=${spec%@*} ;; esac
  d=${spec%%:*}; sets=()
  if [ "$d" != "$spec" ]; then IFS=':' read -ra kv <<< "${spec#*:}"; for x in "${kv[@]}"; do sets+=(--set "$x"); done; fi
  name=$(basename "$d"); case "$spec" in *geometry=rz*) name=${name}_rz ;; esac
  one "$src/inputs/$d.yaml" --out "$work/${name}_one" "${sets[@]}" || { bad "$name: the one-process run failed"; continue; }
  line=""
  for n in $counts; do
    ranks "$n" "$src/inputs/$d.yaml" --out "$work/${name}_$n" "${sets[@]}"; rc=$?
    if [ $rc -ne 0 ]; then line="$line np$n:rc$rc"; continue; fi
    same "$work/${name}_one" "$work/${name}_$n" && line="$line np$n:same" || line="$line np$n:DIFFERENT"
  done
  case "$line" in *rc*|*DIFF*) bad "$name:$line" ;; *) ok "$name:$line" ;; esac
done

# 1b. the contact is divided: on 2 and 4 ranks of the 10 x 10 grains each rank holds fewer boundary
#     nodes than the whole surface has, and the held surfaces were chosen again as the grains moved
#     (the same bytes as the one-process run above, through the re-choice)
for n in 2 4; do
  python3 - "$work/contact_grains_$n/summary.json" <<'PY' \
    && ok "contact_grains over $n ranks: the contact divided, its surfaces chosen again" || bad "contact_grains over $n ranks: the contact not divided"
import json, sys
s = json.load(open(sys.argv[1]))
per = s["ranks"]["per_rank"]
held = [r["contact"]["boundary_nodes_held"] for r in per]
ghosts = [r["contact"]["of_them_other_ranks"] for r in per]
owned = sum(h - g for h, g in zip(held, ghosts))
ok = all(h < owned for h in held) and max(r["contact"]["surface_choices"] for r in per) >= 2
sys.exit(0 if ok else 1)
PY
done

# 1c. crush check --ranks 2 foresees what the divided contact holds: its mean held boundary nodes
#     within 2% of the 2-rank mesoscale run's (which chose its surfaces once)
est=$("$exe" check "$src/inputs/sugar_mesoscale.yaml" --set mesh.layers.stack.sugar.zones_per_side=3 --ranks 2 2>/dev/null \
      | sed -n 's/.*held a rank (at its first search): \([0-9.]*\) boundary nodes on average.*/\1/p')
python3 - "$work/sugar_mesoscale_2/summary.json" "${est:-0}" <<'PY' \
  && ok "crush check --ranks 2 foresees the contact's held surfaces ($est boundary nodes a rank)" || bad "crush check's held estimate ($est) against the run"
import json, sys
per = json.load(open(sys.argv[1]))["ranks"]["per_rank"]
run = sum(r["contact"]["boundary_nodes_held"] for r in per) / len(per)
est = float(sys.argv[2])
print("held a rank: run", run, "estimate", est)
sys.exit(0 if est > 0 and abs(est - run) <= 0.02 * run and all(r["contact"]["surface_choices"] == 1 for r in per) else 1)
PY

# 1d. a contact failure over ranks is the one-process failure: a search every 12 cycles overflows a
#     node's candidate slots at cycle 13 (the margin grows with 1.2^12), with the same message (the
#     fastest boundary node of the whole problem named), exit 3 on every rank
g=$src/inputs/verification/contact_grains.yaml
"$exe" run "$g" --out "$work/overflow_one" --threads 1 --quiet --set contact.search_every=12 >"$work/overflow_one.log" 2>&1; rc1=$?
timeout 300 "${mpi[@]}" -np 2 "$exe" run "$g" --out "$work/overflow_2" --threads 1 --quiet --set contact.search_every=12 >"$work/overflow_2.log" 2>&1; rc2=$?
m1=$(grep "run FAILED" "$work/overflow_one.log"); m2=$(grep "run FAILED" "$work/overflow_2.log")
if [ $rc1 -eq 3 ] && [ $rc2 -eq 3 ] && [ -n "$m1" ] && [ "$m1" = "$m2" ] && echo "$m1" | grep -q "candidate segments"; then
  ok "a contact failure over 2 ranks: exit 3, the one-process message"
else bad "a contact failure over 2 ranks: rc $rc1 / $rc2; '$m1' / '$m2'"; fi

# 2. restart from 2 ranks onto 3, and onto one process: a periodic checkpoint (cycle 200) of a run
#    over 2 ranks, continued to the end (the contact's search cadence and state are rebuilt; its
#    counters in summary.json are the continuation's, as on one process)
for spec in verification/sedov verification/contact_grains:time.end=1.0; do
  d=${spec%%:*}; sets=(); [ "$d" != "$spec" ] && sets=(--set "${spec#*:}")
  name=$(basename "$d")
  one "$src/inputs/$d.yaml" --out "$work/${name}_full" "${sets[@]}"
  ranks 2 "$src/inputs/$d.yaml" --out "$work/${name}_ck" "${sets[@]}" --set checkpoint.every_cycles=100 --set checkpoint.keep=9
  ck="$work/${name}_ck/checkpoints/ckpt_000000200.h5"
  if [ -f "$ck" ] && ranks 3 --restart "$ck" --out "$work/${name}_r3" && same3 "$work/${name}_full" "$work/${name}_r3"; then
    ok "$name: a checkpoint of 2 ranks goes on over 3 ranks, byte-identical"
  else bad "$name: restart 2 -> 3 ranks differs or failed"; fi
  if [ -f "$ck" ] && one --restart "$ck" --out "$work/${name}_r1" && same3 "$work/${name}_full" "$work/${name}_r1"; then
    ok "$name: a checkpoint of 2 ranks goes on as one process, byte-identical"
  else bad "$name: restart 2 ranks -> one process differs or failed"; fi
done
deck="$src/inputs/verification/sedov.yaml"

# 3. a NaN in one zone: every rank stops, exit 3, the zone named once
nan=(--set debug.inject_nan_cycle=50 --set debug.inject_nan_field=zone_e --set debug.inject_nan_index=1000)
"$exe" run "$deck" --out "$work/nan_one" --threads 1 "${nan[@]}" >/dev/null 2>&1
timeout 120 "${mpi[@]}" -np 3 "$exe" run "$deck" --out "$work/nan3" --threads 1 "${nan[@]}" >"$work/nan3.log" 2>&1; rc=$?
named=$(grep -c "run FAILED: NaN or Inf in the zone state at cycle 51, t = 0.00775576, zone 1000" "$work/nan3.log")
record() { python3 -c "import json,sys;print(json.load(open(sys.argv[1]))['failure'])" "$1/summary.json"; }
if [ $rc -eq 3 ] && [ "$named" -eq 1 ] && [ -s "$work/nan3/summary.json" ] \
   && [ "$(record "$work/nan_one")" = "$(record "$work/nan3")" ]; then
  ok "a failure one rank finds: exit 3, zone 1000 named once, the one-process failure record"
else bad "failure over ranks: rc $rc, named $named times: $(grep crush "$work/nan3.log" | head -3)"; fi

# 4. not yet over ranks: one message, exit 2
timeout 120 "${mpi[@]}" -np 2 "$exe" run "$src/inputs/verification/contact_impact.yaml" --out "$work/contact" \
  --threads 1 --set contact.method=penalty >"$work/contact.log" 2>&1; rc=$?
said=$(grep -c "runs over ranks do not support the penalty contact" "$work/contact.log")
[ $rc -eq 2 ] && [ "$said" -eq 1 ] && [ ! -e "$work/contact/summary.json" ] \
  && ok "the penalty contact over ranks: exit 2, said once, nothing run" || bad "penalty over ranks: rc $rc, said $said times"

# 5. a rank killed from outside: the run ends in bounded time (mpirun ends the others)
long="$src/inputs/sugar_continuum.yaml"  # to 150 us: ~15 s on 2 ranks
timeout 120 "${mpi[@]}" -np 2 "$exe" run "$long" --out "$work/killed" --threads 1 --set time.end=150 >"$work/killed.log" 2>&1 &
launcher=$!
victim=""
for _ in $(seq 200); do  # a crush rank (not the launcher, not mpirun: their arguments say the same)
  for p in $(pgrep -f "crush run $long --out $work/killed"); do [ "$(ps -o comm= -p "$p")" = crush ] && victim=$p; done
  [ -n "$victim" ] && break; sleep 0.1
done
sleep 1
t0=$(date +%s)
[ -n "$victim" ] && kill -9 "$victim"
wait $launcher; rc=$?
dt=$(( $(date +%s) - t0 ))
if [ -n "$victim" ] && [ $rc -ne 0 ] && [ $dt -le 30 ]; then ok "a rank killed with SIGKILL ends the run in ${dt} s (rc $rc)"
else bad "killed rank: victim '${victim}', rc $rc after ${dt} s"; fi
exit $fail
