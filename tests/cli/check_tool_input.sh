#!/usr/bin/env bash
# The Python commands on bad input: exit 2 (6 for an output that cannot be written) with one line
# naming the file and the key, never a traceback and never a hang: malformed sweep specs, a
# calibrate spec that is /dev/zero or has a key twice, a history reference with a NaN, a misspelt
# target metric, revolve writing over its own snapshot, and post-processors given truncated,
# crafted or edited snapshots (checksums). Usage: check_tool_input.sh CRUSH SOURCE_DIR SCRATCH
set -u
exe=$1 src=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
fail=0
bad() { echo "FAIL $*"; fail=1; }
expect() {  # NAME RC CMD... : exit RC, no traceback, within 60 s
  local name=$1 want=$2; shift 2
  timeout 60 "$@" > "$name.out" 2>&1; local rc=$?
  if [ $rc != "$want" ] || grep -q Traceback "$name.out"; then bad "$name: exit $rc (want $want): $(tail -2 "$name.out")"
  else echo "ok   $name: $(grep -v '^$' "$name.out" | tail -1 | cut -c1-160)"; fi
}
base=$src/inputs/verification/sod.yaml
one="{name: a, label: a, values: [1], set: {hydro.q2: '{v}'}}"
spec() { local n=$1; shift; printf '%s\n' "$@" > "$n.yaml"; }
spec labels "base: $base" "sweeps: [{name: a, label: a, values: [1, 2, 3], labels: [x], set: {hydro.q2: '{v}'}}]"
spec cases_no_name "base: $base" "sweeps: [{cases: [{label: x, set: {hydro.q2: 1}}]}]"
spec sweeps_number "base: $base" "sweeps: 5"
spec seeds_text "base: $base" "ensemble: {key: hydro.q1, seeds: [a]}" "sweeps: [$one]"
spec base_number "base: 5" "sweeps: [$one]"
spec twice "base: $base" "sweeps: [$one]" "sweeps: [$one]"
spec count_huge "base: $base" "ensemble: {key: hydro.q1, count: 1000000000}" "sweeps: [$one]"
printf 'base: \xff\xfe\n' > not_utf8.yaml
/usr/bin/python3 -c "print('base: $base'); print('sweeps: [{name: a, label: a, values: [1], set: {hydro.q2: \"' + '-' * 200000 + '{v}\"}}]')" > minus.yaml
for n in labels cases_no_name sweeps_number seeds_text base_number twice count_huge not_utf8 minus; do
  expect "sweep_$n" 2 "$exe" sweep "$n.yaml" --out "o_$n"
done
expect sweep_dev_zero 2 "$exe" sweep /dev/zero --out o_z
expect calibrate_dev_zero 2 "$exe" calibrate /dev/zero --out c_z
cal() {  # NAME EXTRA-TARGET-LINES...
  local n=$1; shift
  { echo "base: $src/inputs/sugar_continuum.yaml"
    echo 'set: {time.end: "3.0", output.snapshot_times: "[]"}'
    echo "parameters:"
    echo "  - {key: materials.sugar.strength.shear_modulus, start: 0.1, bounds: [0.01, 1.0]}"
    echo "targets:"
    printf '%s\n' "$@"
    echo "max_iterations: 1"
    echo "profiles: false"; } > "$n.yaml"
}
cal cal_twice "  - {metric: gauge_metrics.input.onset_us, value: 2.5, sigma: 0.1}" "max_iterations: 2"
expect calibrate_key_twice 2 "$exe" calibrate cal_twice.yaml --out c_twice --no-plots
printf 'time,u\n2.0,0.02\n2.5,nan\n3.0,0.024\n' > ref.csv
cal cal_nan "  - {history: ref.csv, gauge: input, noise: 0.001}"
expect calibrate_nan_reference 2 "$exe" calibrate cal_nan.yaml --out c_nan --no-plots
grep -q "ref.csv:3" calibrate_nan_reference.out || bad "the NaN row is not named (ref.csv:3)"
cal cal_typo "  - {metric: gauge_metrics.input.onset_ux, value: 2.5, sigma: 0.1}"
expect calibrate_misspelt_metric 2 "$exe" calibrate cal_typo.yaml --out c_typo --no-plots
grep -q "onset_ux" calibrate_misspelt_metric.out || bad "the misspelt target is not named"
# snapshots: revolve over its own input, truncated and crafted files
"$exe" run "$src/inputs/verification/lame_sphere.yaml" --out rz --quiet --set time.end=0.05 --set "output.snapshot_times=[0.02]" >/dev/null 2>&1 \
  || bad "the rz run for the snapshot tests failed"
snap=rz/snap_00000.h5
cp "$snap" before.h5
expect revolve_over_itself 2 /usr/bin/python3 "$src/tools/crush_tools/revolve.py" "$snap" --out "${snap%.h5}.xdmf" --force
cmp -s "$snap" before.h5 || bad "revolve wrote over the snapshot it read"
expect revolve_missing_folder 2 /usr/bin/python3 "$src/tools/crush_tools/revolve.py" "$snap" --out nodir/x.xdmf
head -c 3000 "$snap" > truncated.h5
mkdir -p trunc && cp rz/summary.json rz/gauges.csv trunc/ && cp truncated.h5 trunc/snap_00000.h5
sed 's|snap_00000.h5|snap_00000.h5|' rz/fields.xdmf > trunc/fields.xdmf
expect plot_run_truncated 2 /usr/bin/python3 "$src/tools/crush_tools/plot_run.py" trunc --times 0.02
expect revolve_truncated 2 /usr/bin/python3 "$src/tools/crush_tools/revolve.py" truncated.h5 --out t.xdmf
/usr/bin/python3 - "$snap" crafted.h5 <<'PY'
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as h:
    c = h["connectivity"][:]
    c[0, 0] = -7
    del h["connectivity"]
    h["connectivity"] = c
    del h["p"]
    h.create_dataset("p", shape=(4_000_000_000,), dtype="f8", chunks=(1024,))  # declared, never written
PY
expect revolve_crafted 2 /usr/bin/python3 "$src/tools/crush_tools/revolve.py" crafted.h5 --out c.xdmf
# one value of a snapshot edited, every shape as it was: its checksum says so (crush verify, which the
# post-processors call), and the intact snapshot passes
/usr/bin/python3 - "$snap" edited.h5 <<'PY'
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as h:
    h["p"][0] = h["p"][0] + 1.0e-3
PY
expect verify_edited 2 "$exe" verify edited.h5
grep -q "dataset 'p' fails its checksum" verify_edited.out || bad "crush verify on an edited snapshot: $(tail -1 verify_edited.out)"
expect verify_intact 0 "$exe" verify "$snap"
expect revolve_edited 2 env CRUSH_EXE="$exe" /usr/bin/python3 "$src/tools/crush_tools/revolve.py" edited.h5 --out e.xdmf
grep -q "fails its checksum" revolve_edited.out || bad "revolve on an edited snapshot: $(tail -1 revolve_edited.out)"
expect revolve_intact 0 env CRUSH_EXE="$exe" /usr/bin/python3 "$src/tools/crush_tools/revolve.py" "$snap" --out intact.xdmf
[ $fail = 0 ] && echo "tool input ok"
exit $fail
