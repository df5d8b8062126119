#!/usr/bin/python3
"""crush calibrate with an ensemble: every evaluation runs each member (here three mesh
resolutions of the continuum case, an ensemble whose members differ as packings do), the model
value of a target is the members' mean, and its sigma adds the ensemble's standard error to the
measurement's in quadrature. Checked against the members' own summary.json files."""
import json
import math
import os
import shutil
import subprocess
import sys

exe, src, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
spec = os.path.join(out, "spec.yaml")
open(spec, "w").write(f"""base: {src}/inputs/sugar_continuum.yaml
set: {{output.snapshot_times: "[]", time.end: "9.0"}}
ensemble: {{key: mesh.blocks.stack.sugar.nx, seeds: [150, 200, 250]}}
parameters:
  - {{key: materials.sugar.porous.menikoff_kober.P_c, start: 1.0e-3, bounds: [1.0e-4, 1.0e-2], scale: log}}
targets:
  - {{metric: gauge_metrics.transmitted.onset_us, value: 7.12, sigma: 0.02}}
max_iterations: 2
profiles: false
""")
p = subprocess.run([exe, "calibrate", spec, "--out", os.path.join(out, "cal"), "--no-plots"], capture_output=True, text=True)
assert p.returncode == 0, p.stderr[-2000:]
c = json.load(open(os.path.join(out, "cal", "calibration.json")))
t = c["targets"][0]
onset = lambda d: json.load(open(os.path.join(d, "summary.json")))["gauge_metrics"]["transmitted"]["onset_us"]
start = [onset(os.path.join(out, "cal", "runs", f"eval_0001_seed{s}")) for s in (150, 200, 250)]
mean = sum(start) / 3
se = math.sqrt(sum((x - mean) ** 2 for x in start) / 2) / math.sqrt(3)
assert abs(t["sigma_ensemble"] - se) < 1e-12, (t["sigma_ensemble"], se)
assert t["sigma_ensemble"] > 0, "the members do not differ: no ensemble"
assert abs(t["sigma"] - math.sqrt(0.02 ** 2 + se ** 2)) < 1e-12, t
best = os.path.join(out, "cal", c["best_run"])
members = [best[: -len("seed150")] + f"seed{s}" for s in (150, 200, 250)]
fitted = sum(onset(m) for m in members) / 3
assert abs(t["fitted"] - fitted) < 1e-12, (t["fitted"], fitted)
assert "packing-to-packing" in p.stdout, p.stdout[-500:]
print(f"calibrate ensemble ok: sigma {t['sigma']:.4g} = {t['sigma_measurement']:g} (+) {se:.4g}; "
      f"fitted mean of 3 members {fitted:.4f} us")
