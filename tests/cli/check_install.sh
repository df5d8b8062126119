#!/usr/bin/env bash
# An installed crush works without the source checkout: `cmake --install` into a temporary prefix,
# then, from another folder, crush finds its Python tools in PREFIX/share/crush/tools (not the
# source tree) and runs a sweep (the installed sugar shear-modulus spec, as shipped) and a
# two-parameter calibration (a small MK piston spec against targets made by the installed crush).
#   check_install.sh CRUSH BUILD_DIR SCRATCH
set -uo pipefail
exe=$1 build=$2 work=$3
export OMP_NUM_THREADS=1 OMP_PROC_BIND=false
unset CRUSH_TOOLS_DIR
rm -rf "$work" && mkdir -p "$work/elsewhere"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" 2>&1 || { cat "$work/install.log"; echo "FAIL install"; exit 1; }
crush=$work/prefix/bin/crush share=$work/prefix/share/crush
[ -x "$crush" ] && [ -f "$share/tools/crush_tools/sweep.py" ] && [ -f "$share/inputs/sugar_continuum.yaml" ] \
  || { echo "FAIL the installed tree lacks bin/crush, the tools or the inputs"; ls -R "$work/prefix" | head -30; exit 1; }
cd "$work/elsewhere"
tools=$("$crush" --version | sed -n 's/^tools: //p')
[ "$tools" = "$share/tools" ] || { echo "FAIL the installed crush takes its tools from '$tools', not $share/tools"; exit 1; }
fail=0
"$crush" sweep "$share/inputs/sweeps/sugar_shear_modulus.yaml" --out sweep --jobs 2 >sweep.log 2>&1 \
  || { tail -20 sweep.log; echo "FAIL installed crush sweep"; fail=1; }
n=$(($(wc -l < sweep/sweep_metrics.csv 2>/dev/null || echo 0) - 1))
[ "$n" -eq 4 ] || { echo "FAIL sweep_metrics.csv has $n rows, not 4"; fail=1; }
# calibration: targets from the installed crush's own run, start 30% off
deck=$share/inputs/verification/mk_piston.yaml
"$crush" run "$deck" --out truth --quiet --set mesh.blocks.stack.sugar.nx=200 --set time.end=4.5 >/dev/null 2>&1 \
  || { echo "FAIL truth run"; exit 1; }
read -r arr plat < <(/usr/bin/python3 -c "import json; m=json.load(open('truth/summary.json'))['gauge_metrics']['x02']; print(repr(m['arrival_us']), repr(m['plateau_m_per_s']))")
cat > calib.yaml <<SPEC
base: $deck
set: {mesh.blocks.stack.sugar.nx: 200, time.end: 4.5}
profiles: false
parameters:
  - {key: materials.sugar.porous.menikoff_kober.P_c, start: 1.534e-3, bounds: [2.0e-4, 1.0e-2], scale: log}
  - {key: boundaries.0.u, start: 0.026, bounds: [0.005, 0.05], scale: linear}
targets:
  - {metric: gauge_metrics.x02.arrival_us, value: $arr, sigma: 0.01}
  - {metric: gauge_metrics.x02.plateau_m_per_s, value: $plat, sigma: 1.0}
SPEC
"$crush" calibrate calib.yaml --out calib --no-plots >calib.log 2>&1 || { tail -20 calib.log; echo "FAIL installed crush calibrate"; fail=1; }
/usr/bin/python3 - calib/calibration.json <<'PY' || { echo "FAIL the installed calibration did not recover the truth"; fail=1; }
import json, sys
c = json.load(open(sys.argv[1]))
truth = {"materials.sugar.porous.menikoff_kober.P_c": 1.18e-3, "boundaries.0.u": 0.02}
for k, v in truth.items():
    b, s = c["best"][k], c["std"][k]
    print(f"installed calibrate: {k} = {b:.6g} +- {s:.3g} (truth {v:g})")
    assert abs(b - v) < 2 * s and s < 0.1 * v, k
PY
[ $fail -eq 0 ] && echo "the installed tree ran a sweep and a calibration from $work/elsewhere"
exit $fail
