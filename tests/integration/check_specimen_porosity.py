#!/usr/bin/python3
"""The specimen porosity in summary.json (grain area against the area the deformed face and backing
enclose) against an independent computation from the snapshots: at t = 0 from the packing's own
numbers (grain count x grain area over the gap between the plates x the width), and at the end
from the final snapshot's polygons (every grain zone's area by the shoelace formula; the outline
from the face's and backing's nodes that started on their facing edges)."""
import json
import os
import subprocess
import sys

import h5py
import numpy as np

exe, deck, out = sys.argv[1:4]
end = 3.0
subprocess.run([exe, "run", deck, "--out", out, "--quiet", "--set", f"time.end={end}",
                "--set", "output.snapshot_times=[0.0]"], check=True, stdout=subprocess.DEVNULL)
s = json.load(open(os.path.join(out, "summary.json")))
sp = s["specimen_porosity"]["sugar"]
bodies = s["bodies"]
g0, g1 = bodies["sugar"]["first"], bodies["sugar"]["last"]
face, back = bodies["face"]["first"], bodies["backing"]["first"]


def load(f):
    with h5py.File(f, "r") as h:
        return h["coordinates"][:], h["connectivity"][:], h["body"][:].astype(int)


snaps = sorted(f for f in os.listdir(out) if f.startswith("snap_"))
xy0, conn, body = load(os.path.join(out, snaps[0]))
xy1, _, _ = load(os.path.join(out, snaps[-1]))
node_body = np.full(len(xy0), -1)
node_body[conn.ravel()] = np.repeat(body, 4)
fn = np.nonzero(node_body == face)[0]
bn = np.nonzero(node_body == back)[0]
fn = fn[np.isclose(xy0[fn, 0], xy0[fn, 0].max())]  # the face's x-max edge at t = 0
bn = bn[np.isclose(xy0[bn, 0], xy0[bn, 0].min())]
fn = fn[np.argsort(-xy0[fn, 1])]  # top to bottom
bn = bn[np.argsort(xy0[bn, 1])]   # bottom to top
grain = (body >= g0) & (body <= g1)


def porosity(xy):
    P = xy[conn[grain]]
    a = 0.5 * np.sum(P[:, :, 0] * np.roll(P[:, :, 1], -1, 1) - np.roll(P[:, :, 0], -1, 1) * P[:, :, 1], axis=1)
    O = xy[np.concatenate([bn, fn])]
    enclosed = 0.5 * np.sum(O[:, 0] * np.roll(O[:, 1], -1) - np.roll(O[:, 0], -1) * O[:, 1])
    return 1.0 - a.sum() / enclosed


# t = 0: from the packing's numbers alone
n = g1 - g0 + 1
side = np.sqrt(np.abs(0.5 * np.sum(xy0[conn[grain]][:, :, 0] * np.roll(xy0[conn[grain]][:, :, 1], -1, 1)
                                   - np.roll(xy0[conn[grain]][:, :, 0], -1, 1) * xy0[conn[grain]][:, :, 1])).sum() / n)
gap = xy0[bn, 0].min() - xy0[fn, 0].max()
width = xy0[fn, 1].max() - xy0[fn, 1].min()
p0 = 1.0 - n * side ** 2 / (gap * width)
assert abs(sp["initial"] - p0) < 1e-12, (sp["initial"], p0)
assert abs(sp["initial"] - 0.27) < 0.002, sp["initial"]  # the packing's target (thinned to it)
# the end: the final snapshot's geometry
p1 = porosity(xy1)
assert abs(sp["final"] - p1) < 1e-12, (sp["final"], p1)
assert sp["t_us"][-1] == end - s["analysis_time_zero"], sp["t_us"][-1]
# the compaction wave has entered the bed by 3 us: the porosity has fallen, and stays physical
assert sp["final"] < sp["initial"] - 0.01, sp
assert min(sp["porosity"]) >= 0.0, min(sp["porosity"])
assert all(b <= a + 1e-9 for a, b in zip(sp["porosity"], sp["porosity"][1:])), "porosity rose during compaction"
print(f"specimen porosity ok: {sp['initial']:.6f} at t = 0 (independent {p0:.6f}), {sp['final']:.6f} at {end} us "
      f"(from the snapshot {p1:.6f}), {len(sp['t_us'])} samples")
