#!/usr/bin/python3
"""crush extract against a synthetic 'mesoscale run' whose answer is known.

A lattice of square grains (one zone each, 1.58 g/cc) is compacted uniformly in x snapshot by
snapshot; each grain's pressure follows the MK law with P_c = 1.5e-3 Mbar from the lattice's own
solid fraction, and its deviator gives (3/2)|s| = 4e-4 Mbar. crush extract must find chi_ref = the
lattice's initial solid fraction, P_c = 1.5e-3 to 1e-6 relative, and the bulk Y(P) = solid fraction
x 4e-4 (voids carry no stress) within 3% at every state.
usage: check_extract.py CRUSH SOURCE_DIR SCRATCH
"""
import json
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
import yaml

exe, src, work = sys.argv[1:4]
os.environ["OMP_NUM_THREADS"] = "1"  # (the one continuum run it makes is small)
shutil.rmtree(work, ignore_errors=True)
run = os.path.join(work, "meso")
os.makedirs(run)
a, py_, px0 = 0.01, 0.0125, 0.0135  # grain side, pitch in y, initial pitch in x
nx, ny = 36, 8
width = ny * py_
phi0 = a * a / (px0 * py_)
rho, Pc, Pref, Y = 1.58, 1.5e-3, 1e-6, 4e-4
vref = 1 / rho
times = np.linspace(0.0, 3.0, 16)
for k, t in enumerate(times):
    px = px0 - (px0 - 1.001 * a) * t / times[-1] * 0.9  # the lattice closes up toward full density
    xy, conn, body = [], [], []
    for i in range(nx):
        for j in range(ny):
            x0, y0 = i * px, j * py_ + 0.5 * (py_ - a)
            n = len(xy)
            xy += [(x0, y0), (x0 + a, y0), (x0 + a, y0 + a), (x0, y0 + a)]
            conn.append((n, n + 1, n + 2, n + 3))
            body.append(1 + i * ny + j)
    phi = a * a / (px * py_)
    psvs = Pref * vref - Pc * vref * math.log((1 - phi) / (1 - phi0))
    p = np.full(len(conn), psvs / vref)
    sxx = np.full(len(conn), -2.0 / 3.0 * Y if t > 0 else 0.0)
    with h5py.File(os.path.join(run, f"snap_{k:05d}.h5"), "w") as h:
        h["coordinates"] = np.array(xy)
        h["connectivity"] = np.array(conn)
        h["body"] = np.array(body, dtype=float)
        h["p"], h["q"], h["s_xx"], h["sigma_xx"] = p, np.zeros_like(p), sxx, -p + sxx
        h["rho"] = np.full(len(conn), rho)
        h["time"] = [t]
deck = {"mesh": {"layers": {"width": width, "stack": [{"name": "sugar", "region": "grains"}]}},
        "regions": {"grains": {"material": "g"}},
        "materials": {"g": {"eos": {"mie_gruneisen": {"rho0": rho, "c0": 0.304, "s": 2.0, "gamma0": 1.04}}}}}
yaml.safe_dump(deck, open(os.path.join(run, "deck_effective.yaml"), "w"))
json.dump({"bodies": {"sugar": {"first": 1, "last": nx * ny, "count": nx * ny}}, "analysis_time_zero": 0.0},
          open(os.path.join(run, "summary.json"), "w"))
with open(os.path.join(run, "gauges.csv"), "w") as f:
    f.write("time,input_u,input_v,transmitted_u,transmitted_v\n0,0,0,0,0\n12,0.02,0,0.015,0\n")
out = os.path.join(work, "out")
pr = subprocess.run([exe, "extract", run, "--out", out, "--slabs", "6"], capture_output=True, text=True)
print(pr.stdout[-1500:], pr.stderr[-1500:])
assert pr.returncode == 0, pr.returncode
r = json.load(open(os.path.join(out, "extract.json")))["extracted"]
print(f"chi_ref {r['chi_ref']:.6f} (lattice {phi0:.6f}); P_c {r['P_c_Mbar']:.6g} (1.5e-3); "
      f"R^2 {r['P_c_fit_R2']:.8f}")
assert abs(r["chi_ref"] - phi0) < 1e-9, r["chi_ref"]
assert abs(r["P_c_Mbar"] - Pc) < 1e-6 * Pc, r["P_c_Mbar"]
assert r["P_c_fit_R2"] > 0.999999
ys = r["yield_pressure_sigmoid"]
# the fitted Y(P) at the bulk pressures of the loading states (the data say nothing beyond them)
Pb, Yb = [], []  # (the bulk deviator is the grains' times the solid fraction: voids carry none)
for t in times[1:]:
    px = px0 - (px0 - 1.001 * a) * t / times[-1] * 0.9
    phi = a * a / (px * py_)
    Pb.append(phi * (Pref * vref - Pc * vref * math.log((1 - phi) / (1 - phi0))) / vref)
    Yb.append(phi * Y)
Pb, Yb = np.array(Pb), np.array(Yb)
Yfit = ys["a"] + ys["b"] / (1 + np.exp(-(Pb - ys["c"]) / ys["d"]))
print(f"fitted Y at the states' pressures: {Yfit.min():.4g}..{Yfit.max():.4g} (solid fraction x 4e-4: "
      f"{Yb.min():.4g}..{Yb.max():.4g})")
assert np.all(np.abs(Yfit - Yb) < 0.03 * Yb), (Yfit, Yb)
# bad input: not a run directory, and a run without snapshots, exit 2
for bad in (os.path.join(work, "nothing"), work):
    pb = subprocess.run([exe, "extract", bad, "--out", os.path.join(work, "bad")], capture_output=True, text=True)
    assert pb.returncode == 2 and "crush extract: error" in pb.stderr, (bad, pb.returncode, pb.stderr)
# a user's non-empty directory as --out is refused and left as it was
own = os.path.join(work, "thesis")
os.makedirs(own)
open(os.path.join(own, "extract.json"), "w").write("mine")
pb = subprocess.run([exe, "extract", run, "--out", own, "--slabs", "6"], capture_output=True, text=True)
assert pb.returncode == 2 and "is not an extraction crush wrote" in pb.stderr, (pb.returncode, pb.stderr)
assert open(os.path.join(own, "extract.json")).read() == "mine" and os.listdir(own) == ["extract.json"]
# a rerun into its own output is fine
assert subprocess.run([exe, "extract", run, "--out", out, "--slabs", "6"], capture_output=True).returncode == 0
print("PASS: crush extract recovers the synthetic compaction law and yield")
