#!/usr/bin/python3
"""The overlap check's tolerance (summary.json "overlap") is contact.overlap_tolerance x the shortest
boundary segment at t = 0, whatever snapshots the run writes: the grain compaction deck run with a
snapshot at t = 0 and without one (its only snapshot late, when the grains are crushed and their
shortest segment is shorter) gives the same tolerance, equal to the one computed here from the t = 0
snapshot's own boundary edges. (The tolerance used to come from the first snapshot: a sweep writing
only a late one measured the overlap against a crushed segment, 2.5x too strict.)"""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

exe, src, work = sys.argv[1:4]
deck = os.path.join(src, "inputs/verification/contact_grains.yaml")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
FRACTION = 0.1  # contact.overlap_tolerance: the deck leaves it at its default


def run(name, times):
    out = os.path.join(work, name)
    subprocess.run([exe, "run", deck, "--out", out, "--quiet", "--set", "time.end=2.0",
                    "--set", f"output.snapshot_times={times}"], check=True, stdout=subprocess.DEVNULL)
    return out, json.load(open(os.path.join(out, "summary.json")))


def shortest_boundary_segment(snap):
    with h5py.File(snap, "r") as h:
        xy, conn = h["coordinates"][:], h["connectivity"][:]
    e = np.stack([conn, np.roll(conn, -1, axis=1)], axis=2).reshape(-1, 2)
    key = np.sort(e, axis=1)
    _, inv, count = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    b = e[count[inv.ravel()] == 1]  # an edge of one zone only: on a body's surface
    return np.hypot(*(xy[b[:, 1]] - xy[b[:, 0]]).T).min()


late_dir, late = run("late_only", "[2.0]")
both_dir, both = run("with_t0", "[0.0,2.0]")
snaps = sorted(f for f in os.listdir(both_dir) if f.startswith("snap_"))
h0 = shortest_boundary_segment(os.path.join(both_dir, snaps[0]))
h1 = shortest_boundary_segment(os.path.join(both_dir, snaps[-1]))
tol_late, tol_both = late["overlap"]["tolerance_cm"], both["overlap"]["tolerance_cm"]
ok = True


def check(cond, msg):
    global ok
    print(("ok   " if cond else "FAIL ") + msg)
    ok = ok and cond


check(h1 < 0.999 * h0, f"the crushed grains' shortest segment at 2 us ({h1:.4e} cm) is shorter than at t = 0 "
      f"({h0:.4e} cm): the test can tell the two apart")
check(tol_late == tol_both, f"tolerance with only a late snapshot {tol_late:.6e} cm = with one at t = 0 {tol_both:.6e} cm")
check(abs(tol_late - FRACTION * h0) <= 1e-12 * h0,
      f"tolerance {tol_late:.6e} cm = {FRACTION} x the t = 0 shortest segment ({FRACTION * h0:.6e} cm; "
      f"x the late one: {FRACTION * h1:.6e} cm)")
sys.exit(0 if ok else 1)
