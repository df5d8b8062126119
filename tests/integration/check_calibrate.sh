#!/usr/bin/env bash
# crush calibrate: recovery of known parameters from synthetic targets made by crush
# itself, honest uncertainties, a degenerate pair reported as undetermined, bad specs refused.
#   check_calibrate.sh CRUSH SOURCE_DIR SCRATCH
# The model: inputs/verification/mk_piston.yaml (400 zones, 4.5 us; ~0.06 s a run). Truth: MK
# P_c = 1.18e-3 Mbar, piston u = 0.02 cm/us; targets: the x02 gauge's arrival (sigma 0.01 us) and
# plateau (sigma 1 m/s).
# 1. exact targets, start 30% off: recovered within 2 reported sigma (in fact far closer)
# 2. 8 noisy target sets (fixed seeds): each within 3 sigma, and the scatter of the fits equals
#    the reported sigma within a factor 2
# 3. (P_c, v_ref, u) against three targets (arrival, onset, plateau): MK depends on P_c v_ref (and
#    on P_ref v_ref, 1000x smaller), so the pair is degenerate whatever the data: the undetermined
#    combination must be reported, ~ +-(log P_c - log v_ref), and neither gets a tight sigma
# 4. bad specs: exit 2 naming file:line and the key, nothing run
set -uo pipefail
exe=$1 src=$2 work=$3
export OMP_NUM_THREADS=1 OMP_PROC_BIND=false
py=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work"
cd "$work"
fail=0
bad() { echo "FAIL $*"; fail=1; }
deck=$src/inputs/verification/mk_piston.yaml
sets=(--set mesh.blocks.stack.sugar.nx=400 --set time.end=4.5)
"$exe" run "$deck" --out truth --quiet "${sets[@]}" >/dev/null || { echo "FAIL truth run"; exit 1; }
read -r arr plat onset < <($py -c "import json; m=json.load(open('truth/summary.json'))['gauge_metrics']['x02']; print(repr(m['arrival_us']), repr(m['plateau_m_per_s']), repr(m['onset_us']))")
spec() {  # name arrival plateau [degenerate]
  cat > "$1.yaml" <<SPEC
base: $deck
set: {mesh.blocks.stack.sugar.nx: 400, time.end: 4.5}
profiles: false
parameters:
  - {key: materials.sugar.porous.menikoff_kober.P_c, start: 1.534e-3, bounds: [2.0e-4, 1.0e-2], scale: log}
  - {key: boundaries.0.u, start: 0.026, bounds: [0.005, 0.05], scale: linear}
SPEC
  [ "${4:-}" = degenerate ] && echo "  - {key: materials.sugar.porous.menikoff_kober.v_ref, start: 0.82, bounds: [0.3, 2.0], scale: log}" >> "$1.yaml"
  [ "${4:-}" = degenerate ] && extra="  - {metric: gauge_metrics.x02.onset_us, value: $onset, sigma: 0.01}" || extra=""
  cat >> "$1.yaml" <<SPEC
targets:
$extra
  - {metric: gauge_metrics.x02.arrival_us, value: $2, sigma: 0.01}
  - {metric: gauge_metrics.x02.plateau_m_per_s, value: $3, sigma: 1.0}
SPEC
}
# ---- 1. exact targets ----
spec exact "$arr" "$plat"
"$exe" calibrate exact.yaml --out exact.out --no-plots > exact.log 2>&1 || { cat exact.log; bad "exact: calibrate failed"; }
$py - <<'PY' || bad "exact: not recovered"
import json
c = json.load(open("exact.out/calibration.json"))
truth = {"materials.sugar.porous.menikoff_kober.P_c": 1.18e-3, "boundaries.0.u": 0.02}
for k, v in truth.items():
    b, s = c["best"][k], c["std"][k]
    print(f"exact: {k} = {b:.6g} +- {s:.3g} (truth {v:g}; {abs(b - v) / s:.3f} sigma)")
    assert abs(b - v) < 2 * s, k
    assert s < 0.1 * v, f"{k}: sigma {s} is not a tight fit"
assert not c["undetermined"], c["undetermined"]
PY
# ---- 2. noisy targets ----
for seed in 1 2 3 4 5 6 7 8; do
  read -r a p < <($py -c "import numpy as np; r=np.random.default_rng($seed); print(repr($arr + 0.01 * r.standard_normal()), repr($plat + 1.0 * r.standard_normal()))")
  spec "noisy$seed" "$a" "$p"
  "$exe" calibrate "noisy$seed.yaml" --out "noisy$seed.out" --no-plots > "noisy$seed.log" 2>&1 || { tail -3 "noisy$seed.log"; bad "noisy $seed: calibrate failed"; }
done
$py - <<'PY' || bad "noisy: the reported sigma does not describe the scatter"
import json
import numpy as np
truth = {"materials.sugar.porous.menikoff_kober.P_c": 1.18e-3, "boundaries.0.u": 0.02}
cs = [json.load(open(f"noisy{s}.out/calibration.json")) for s in range(1, 9)]
for k, v in truth.items():
    b = np.array([c["best"][k] for c in cs])
    s = np.array([c["std"][k] for c in cs])
    for bi, si in zip(b, s):
        assert abs(bi - v) < 3 * si, (k, bi, si)
    ratio = b.std(ddof=1) / s.mean()
    print(f"noisy: {k}: scatter of 8 fits {b.std(ddof=1):.3g}, mean reported sigma {s.mean():.3g}, ratio {ratio:.2f}")
    assert 0.5 <= ratio <= 2.0, ratio
PY
# ---- 3. the degenerate pair ----
spec degenerate "$arr" "$plat" degenerate
"$exe" calibrate degenerate.yaml --out degenerate.out --no-plots > degenerate.log 2>&1 || { tail -3 degenerate.log; bad "degenerate: calibrate failed"; }
$py - <<'PY' || bad "degenerate: the undetermined pair was not reported"
import json
c = json.load(open("degenerate.out/calibration.json"))
u = c["undetermined"]
print("degenerate: undetermined", u, "std (scaled)", c["std_scaled"])
assert len(u) == 1, u
comb = u[0]["combination"]
pc, vr = comb.get("materials.sugar.porous.menikoff_kober.P_c", 0), comb.get("materials.sugar.porous.menikoff_kober.v_ref", 0)
assert abs(abs(pc) - 1) < 0.05 and abs(abs(vr) - 1) < 0.05 and pc * vr < 0, comb  # log P_c - log v_ref
assert abs(comb.get("boundaries.0.u", 0)) < 0.05, comb
for k in ("materials.sugar.porous.menikoff_kober.P_c", "materials.sugar.porous.menikoff_kober.v_ref"):
    s = c["std_scaled"][k]
    assert s is None or s > 1.0, (k, s)  # no finite sigma, or more than a decade: not a tight fit
assert c["std_scaled"]["boundaries.0.u"] < 0.2  # the piston speed stays determined (to ~5%: the near-null direction leaks into it)
PY
# ---- 3b. a gauge-history target (P_c alone from the x02 velocity history, noise 2.5% of up) ----
$py - <<'PY'
import numpy as np
g = np.genfromtxt("truth/gauges.csv", delimiter=",", names=True)
t = np.arange(2.0, 4.4, 0.01)
u = np.interp(t, g["time"], g["x02_u"]) + 5e-4 * np.random.default_rng(11).standard_normal(t.size)
np.savetxt("history.csv", np.c_[t, u], delimiter=",", header="time,u", comments="", fmt="%.10g")
PY
cat > history.yaml <<SPEC
base: $deck
set: {mesh.blocks.stack.sugar.nx: 400, time.end: 4.5}
profiles: false
parameters:
  - {key: materials.sugar.porous.menikoff_kober.P_c, start: 1.534e-3, bounds: [2.0e-4, 1.0e-2], scale: log}
targets:
  - {history: history.csv, gauge: x02, window: [2.0, 4.4], noise: 5.0e-4}
SPEC
"$exe" calibrate history.yaml --out history.out > history.log 2>&1 || { tail -3 history.log; bad "history: calibrate failed"; }
$py - <<'PY' || bad "history: P_c not recovered from the gauge history"
import json
c = json.load(open("history.out/calibration.json"))
k = "materials.sugar.porous.menikoff_kober.P_c"
b, s = c["best"][k], c["std"][k]
print(f"history: P_c = {b:.6g} +- {s:.3g} (truth 1.18e-3; {abs(b - 1.18e-3) / s:.2f} sigma)")
assert abs(b - 1.18e-3) < 2 * s and s < 0.1 * 1.18e-3
PY
# ---- 3c. a run that cannot give the metric is a penalty, not a crash ----
# (every run stops with exit 3: a porous solve held to 1 iteration cannot converge)
spec penalty "$arr" "$plat"
sed -i 's/time.end: 4.5}/time.end: 4.5, materials.sugar.porous.menikoff_kober.max_iterations: 1, materials.sugar.porous.menikoff_kober.tolerance: 1.0e-15}/' penalty.yaml
# every run fails here: each is a penalty (never a crash), and with no run succeeding nothing is
# fitted: exit 3, "converged": false, the reason said
"$exe" calibrate penalty.yaml --out penalty.out --no-plots > penalty.log 2>&1; rc=$?
[ $rc = 3 ] && grep -q "no run succeeded" penalty.log || { tail -3 penalty.log; bad "penalty: exit $rc, not 3 with 'no run succeeded'"; }
grep -q "penalty)" penalty.log && [ -f penalty.out/calibration.json ] || bad "penalty: no penalty reported"
/usr/bin/python3 -c "import json,sys; d=json.load(open('penalty.out/calibration.json')); sys.exit(d['converged'] is not False)" \
  || bad "penalty: calibration.json says converged with no run succeeding"
echo "penalty: $(grep -m1 'penalty)' penalty.log)"
# ---- 4. bad specs ----
check_bad() {  # name expected-text
  if "$exe" calibrate "$1.yaml" --out "$1.out" > "$1.log" 2>&1; then bad "$1: accepted"; return; fi
  rc=$(tail -c 0 "$1.log"; "$exe" calibrate "$1.yaml" --out "$1.out" >/dev/null 2>&1; echo $?)
  [ "$rc" = 2 ] || bad "$1: exit $rc, not 2"
  grep -q -- "$2" "$1.log" || { cat "$1.log"; bad "$1: the message does not name '$2'"; }
  [ -d "$1.out/runs" ] && bad "$1: runs were made"
  echo "bad spec $1: $(grep error "$1.log" | head -1)"
}
spec bad_key "$arr" "$plat"; sed -i 's/bounds: \[0.005/bound: [0.005/' bad_key.yaml
check_bad bad_key "bad_key.yaml:6: key 'parameters\[1\].bound'"
spec bad_start "$arr" "$plat"; sed -i 's/start: 0.026/start: 0.9/' bad_start.yaml
check_bad bad_start "key 'parameters\[1\].start': 0.9 is outside the bounds"
spec bad_sigma "$arr" "$plat"; sed -i 's/sigma: 0.01}/sigma: -1}/' bad_sigma.yaml
check_bad bad_sigma "key 'targets\[0\].sigma': must be positive"
spec bad_deck_key "$arr" "$plat"; sed -i 's/boundaries.0.u,/boundaries.0.speed,/' bad_deck_key.yaml
check_bad bad_deck_key "bad_deck_key.yaml:6: key 'parameters\[1\].key': the deck refuses it: .*speed"
[ $fail = 0 ] && echo "PASS: crush calibrate"
exit $fail
