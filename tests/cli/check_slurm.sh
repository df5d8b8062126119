#!/usr/bin/env bash
# crush sweep / calibrate through a real Slurm: a single-node cluster on this machine
# (ci/slurm-local.sh: munged, slurmctld, slurmd in a scratch folder), stopped at the end.
#  1. a continuum sweep (inputs/sweeps/sugar_shear_modulus.yaml, 4 us) gives the local scheduler's
#     sweep_metrics.csv byte for byte; so does a 2-iteration calibration its calibration.json;
#  2. a task killed with scancel mid-run is reported failed, submitted again and completes;
#  3. a sweep interrupted with SIGINT and run again finishes without redoing its finished runs;
#  4. a second sweep into a folder a live one is writing is refused.
# Without Slurm (it cannot be installed) the test fails, saying so: never a silent pass.
# usage: check_slurm.sh CRUSH SOURCE_DIR SCRATCH
set -u
exe=$1 src=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir"
cd "$dir"
ok() { echo "ok   $*"; }
fail() { echo "FAIL $*"; bash "$src/ci/slurm-local.sh" stop "$dir/cluster"; kill $(jobs -p) 2>/dev/null; exit 1; }
if ! conf=$(bash "$src/ci/slurm-local.sh" start "$dir/cluster" 2> cluster.err); then
  echo "SLURM UNAVAILABLE: no single-node cluster could be started here ($(tail -3 cluster.err | tr '\n' ' '))."
  echo "This test needs Debian's slurm-wlm and munge (bash ci/setup.sh installs them): FAILING, not skipping."
  exit 1
fi
eval "$conf"
trap 'bash "$src/ci/slurm-local.sh" stop "$dir/cluster"' EXIT
ok "a single-node Slurm: $(sinfo -h -o '%P %D nodes, %c CPUs, %t' | head -1)"
# 1. the same bytes as the local scheduler
# the shipped spec, its base made absolute, with a short end time
sed -e "s|^base: .*|base: $src/inputs/sugar_continuum.yaml\nset: {time.end: \"4.0\", output.snapshot_times: \"[]\"}|" \
  "$src/inputs/sweeps/sugar_shear_modulus.yaml" > sweep.yaml
grep -q '^set: {time.end: "4.0"' sweep.yaml || fail "could not shorten the sweep spec"
"$exe" sweep sweep.yaml --out local > local.log 2>&1 || fail "local sweep: $(tail -3 local.log)"
"$exe" sweep sweep.yaml --out slurm --scheduler slurm > slurm.log 2>&1 || fail "slurm sweep: $(tail -3 slurm.log)"
grep -q "slurm job" slurm.log || fail "the slurm sweep did not go through Slurm: $(head -5 slurm.log)"
cmp local/sweep_metrics.csv slurm/sweep_metrics.csv || fail "sweep_metrics.csv differs between local and slurm"
ok "sweep: sweep_metrics.csv byte-identical, local and slurm ($(($(wc -l < slurm/sweep_metrics.csv) - 1)) runs)"
cat > cal.yaml <<YAML
base: $src/inputs/sugar_continuum.yaml
set: {output.snapshot_times: "[]", time.end: "9.0"}
parameters:
  - {key: materials.sugar.porous.menikoff_kober.P_c, start: 1.0e-3, bounds: [1.0e-4, 1.0e-2], scale: log}
  - {key: materials.sugar.strength.shear_modulus, start: 0.1, bounds: [0.01, 1.0], scale: log}
targets:
  - {metric: gauge_metrics.transmitted.onset_us, value: 7.12, sigma: 0.05}
  - {metric: gauge_metrics.input.plateau_m_per_s, value: 240.0, sigma: 5.0}
max_iterations: 2
profiles: false
YAML
"$exe" calibrate cal.yaml --out cal_local --no-plots > cal_local.log 2>&1 || fail "local calibration: $(tail -3 cal_local.log)"
"$exe" calibrate cal.yaml --out cal_slurm --no-plots --scheduler slurm > cal_slurm.log 2>&1 || fail "slurm calibration: $(tail -3 cal_slurm.log)"
cmp cal_local/calibration.json cal_slurm/calibration.json || fail "calibration.json differs between local and slurm"
ok "calibrate: calibration.json byte-identical, local and slurm ($(grep -c "iteration  " cal_slurm.log) iterations)"
# 2. scancel mid-run: failed, submitted again, completed (a continuum run slowed to ~10 s by its CFL)
cat > long.yaml <<YAML
base: $src/inputs/sugar_continuum.yaml
set: {output.snapshot_times: "[]", hydro.cfl: "0.04"}
sweeps:
  - {name: slow, label: G, values: [0.1], set: {materials.sugar.strength.shear_modulus: "{v}"}}
YAML
"$exe" sweep long.yaml --out cancel --scheduler slurm > cancel.log 2>&1 &
pid=$!
for _ in $(seq 300); do squeue -h -o %T 2>/dev/null | grep -q RUNNING && break; sleep 0.1; done
sleep 2
job=$(squeue -h -o %i | head -1)
[ -n "$job" ] || fail "scancel: no running task to cancel"
scancel "$job"
wait $pid; rc=$?
[ $rc = 0 ] || fail "scancel: the sweep ended $rc: $(tail -5 cancel.log)"
grep -q "failed: ended by Slurm" cancel.log || fail "scancel: the cancelled task was not reported failed: $(cat cancel.log)"
grep -q "submitted again (1 of 2)" cancel.log || fail "scancel: the task was not submitted again"
grep -q ",ok," cancel/sweep_metrics.csv || fail "scancel: the resubmitted run did not complete"
ok "scancel of task $job mid-run: reported failed, submitted again, completed"
# 3. SIGINT, then the same command: the finished runs are not run again
sed -e 's|values: \[0.1\]|values: [0.05, 0.1, 0.2, 0.3]|' -e 's|hydro.cfl: "0.04"|hydro.cfl: "0.3"|' long.yaml > four.yaml
"$exe" sweep four.yaml --out resume --scheduler slurm --jobs 1 > resume1.log 2>&1 &
pid=$!
for _ in $(seq 600); do grep -q "\[1/4\]" resume1.log && break; sleep 0.1; done
grep -q "\[1/4\]" resume1.log || fail "SIGINT: no run finished: $(cat resume1.log)"
kill -INT $pid; wait $pid; rc=$?
[ $rc = 130 ] || fail "SIGINT: exit $rc, not 130"
sleep 1
[ -z "$(squeue -h -o %i)" ] || fail "SIGINT: the job array was left in the queue: $(squeue)"
done1=$(grep -c '"rc": 0' resume/runs_done.json)
first=$(ls resume/runs | head -1)
stamp=$(stat -c %Y.%i "resume/runs/$first/summary.json" 2>/dev/null || echo none)
"$exe" sweep four.yaml --out resume --scheduler slurm > resume2.log 2>&1 || fail "resume: $(tail -3 resume2.log)"
grep -q "$done1 runs finished before; $((4 - done1)) to run" resume2.log || fail "resume: did not say what it kept: $(head -5 resume2.log)"
[ "$(grep -c ',ok,' resume/sweep_metrics.csv)" = 4 ] || fail "resume: not all 4 runs ok"
if [ -f "resume/runs/$first/summary.json" ] && grep -q "runs/$first" <(python3 -c "import json;d=json.load(open('resume/runs_done.json'));print('\n'.join(d))"); then
  [ "$(stat -c %Y.%i "resume/runs/$first/summary.json")" = "$stamp" ] || fail "resume: a finished run was run again"
fi
ok "SIGINT after $done1 finished run(s), exit 130, the job cancelled; the rerun ran only the other $((4 - done1))"
# 4. a second sweep into a folder a live one writes is refused
"$exe" sweep long.yaml --out locked --scheduler slurm > lock1.log 2>&1 &
pid=$!
for _ in $(seq 100); do [ -f locked/.crush_lock ] && grep -q pid locked/.crush_lock && break; sleep 0.1; done
"$exe" sweep long.yaml --out locked --scheduler slurm > lock2.log 2>&1; rc=$?
kill -INT $pid; wait $pid
[ $rc = 2 ] && grep -q "is writing into it now" lock2.log || fail "lock: the second sweep was not refused ($rc): $(cat lock2.log)"
ok "a second sweep into a folder a live sweep writes: refused (exit 2)"
echo "slurm ok"
