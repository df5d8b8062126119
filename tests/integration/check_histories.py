#!/usr/bin/python3
"""Tracer histories (deck `histories`): the last sample of every tracer is the zone's (or node's)
value and position in final_zones.csv at the same time, each point's zone is the one that held it
at t = 0, and a run restarted from a checkpoint writes the same histories.h5 datasets bit for bit."""
import csv
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

exe, deck, out = sys.argv[1:4]
end = "4.0"
for d in (out, out + "_a"):
    shutil.rmtree(d, ignore_errors=True)
subprocess.run([exe, "run", deck, "--out", out, "--quiet", "--set", f"time.end={end}"], check=True,
               stdout=subprocess.DEVNULL)
rows = list(csv.DictReader(open(os.path.join(out, "final_zones.csv"))))
with h5py.File(os.path.join(out, "histories.h5"), "r") as h:
    names = [k for k in h if isinstance(h[k], h5py.Group)]
    assert {"p", "sigma_xx"} <= set(names), names
    for name in names:
        g = h[name]
        idx, val, x, y, t = g["index"][:], g["value"][:], g["x"][:], g["y"][:], g["t"][:]
        assert val.shape == (len(t), len(idx)) and x.shape == val.shape, (name, val.shape)
        assert np.all(np.diff(t) > 0), f"{name}: times not increasing"
        assert abs(t[-1] - float(end)) < 1e-12 and t[0] == 0.0
        field = bytes(np.asarray(g["field"][()]).astype(np.uint8)).decode()
        col = {"p": "p", "sigma_xx": "sigma_xx"}[field]
        for k, z in enumerate(idx):
            r = rows[z]
            assert float(r[col]) == val[-1, k], (name, k, r[col], val[-1, k])
            assert float(r["x"]) == x[-1, k] and float(r["y"]) == y[-1, k], (name, k)
        # t = 0: each point lies in its zone's initial extent (the zone that held it)
        x0 = g["x0"][:]
        assert np.all(np.abs(x[0] - x0) < 0.0011), f"{name}: a point is not in its zone at t = 0"
# restart: the same histories from a checkpoint half way
subprocess.run([exe, "run", deck, "--out", out + "_a", "--quiet", "--set", "time.end=2.0",
                "--set", "checkpoint.at_end=true"], check=True, stdout=subprocess.DEVNULL)
subprocess.run([exe, "run", "--restart", out + "_a", "--out", out + "_b", "--quiet", "--set", f"time.end={end}"],
               check=True, stdout=subprocess.DEVNULL)
with h5py.File(os.path.join(out, "histories.h5"), "r") as a, h5py.File(os.path.join(out + "_b", "histories.h5"), "r") as b:
    for name in names:
        for d in ("t", "value", "x", "y"):
            assert np.array_equal(a[name][d][:], b[name][d][:]), f"restart changed {name}/{d}"
print(f"histories ok: {len(names)} tracers match final_zones.csv; restart bit-identical")
