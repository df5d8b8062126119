#!/usr/bin/python3
"""crush calibrate where a finite-difference step lands in a region where the model fails: the
Jacobian column takes the step the other way, not the failed run's penalty. The model (the
continuum case) is run through a wrapper that fails every run with P_c above a threshold just past
the start, so the forward step fails; the fitted slope must be the backward difference quotient
of the two runs that completed, read back from their own summary.json files."""
import json
import math
import os
import shutil
import stat
import subprocess
import sys

exe, src, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
key = "materials.sugar.porous.menikoff_kober.P_c"
wrap = os.path.join(out, "crush_failing_above")
open(wrap, "w").write(f"""#!/bin/bash
# fails (exit 3, a run that stops) where {key} > 1.1e-3, else the real crush
for a in "$@"; do
  case "$a" in {key}=*) v="${{a#*=}}"; if python3 -c "import sys; sys.exit(0 if float('$v') > 1.1e-3 else 1)"; then
      echo "crush: the model failed here (a test wrapper)" >&2; exit 3; fi;; esac
done
exec {exe} "$@"
""")
os.chmod(wrap, os.stat(wrap).st_mode | stat.S_IXUSR)
spec = os.path.join(out, "spec.yaml")
open(spec, "w").write(f"""base: {src}/inputs/sugar_continuum.yaml
set: {{output.snapshot_times: "[]", time.end: "9.0", mesh.blocks.stack.sugar.nx: "150"}}
parameters:
  - {{key: {key}, start: 1.0e-3, bounds: [1.0e-4, 1.0e-2], scale: log}}
targets:
  - {{metric: gauge_metrics.transmitted.onset_us, value: 7.12, sigma: 0.02}}
fd_step: 0.1
max_iterations: 1
profiles: false
""")
cal = os.path.join(out, "cal")
p = subprocess.run([sys.executable, os.path.join(src, "tools", "crush_tools", "calibrate.py"), "--crush", wrap, spec,
                    "--out", cal, "--no-plots"], capture_output=True, text=True)
assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
assert "backward difference instead" in p.stdout, p.stdout[-2000:]
c = json.load(open(os.path.join(cal, "calibration.json")))
best = c["best"][key]
# every completed run, by its P_c
done = json.load(open(os.path.join(cal, "runs_done.json")))
onset = {}
for d, rec in done.items():
    v = [a.split("=", 1)[1] for a in rec["argv"] if a.startswith(key + "=")]
    s = json.load(open(os.path.join(d if os.path.isabs(d) else os.path.join(os.getcwd(), d), "summary.json")))
    onset[float(v[-1])] = s["gauge_metrics"]["transmitted"]["onset_us"]
assert all(v <= 1.1e-3 for v in onset), f"a failed run was read as completed: {sorted(onset)}"
near = lambda x: min(onset, key=lambda v: abs(math.log10(v) - math.log10(x)))
x0, xb = near(best), near(best * 10 ** -0.1)
assert abs(math.log10(x0) - math.log10(best)) < 1e-9 and abs(math.log10(xb) - math.log10(best) + 0.1) < 1e-9, \
    (best, sorted(onset))
slope = abs(onset[x0] - onset[xb]) / 0.02 / 0.1  # |d r / d log10 P_c|, r = (onset - 7.12) / sigma
sv = c["singular_values"][0]
assert slope > 1.0, f"the two runs do not differ ({onset[x0]}, {onset[xb]}): no slope to check"
assert abs(sv - slope) < 1e-9 * slope, (sv, slope)
print(f"calibrate backward step ok: forward step failed, slope {sv:.6g} per decade from "
      f"P_c {x0:.4g} and {xb:.4g} (onsets {onset[x0]:.4f}, {onset[xb]:.4f} us)")
