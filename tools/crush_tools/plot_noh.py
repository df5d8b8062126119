#!/usr/bin/env python3
"""Density against radius for Noh runs (cylindrical or spherical), beside the exact solution and an
independent 1D Lagrangian code with the same viscosity form and radial zoning (the reference of
tests/verification/exact/lagrange1d.hpp, written again here for the picture).

  /usr/bin/python3 tools/crush_tools/plot_noh.py RUN_DIR[=LABEL] [RUN_DIR[=LABEL] ...] --out FILE.png
      [--geometry spherical|cylindrical] [--t 0.6] [--nr 100] [--q1 0.1] [--q2 1.0]
      [--band 0.10] (the shaded band below the exact density)
      [--pennant]   (mark LANL PENNANT's measured profile: 22 / 54 / 55-58, spherical only)

Each RUN_DIR is a crush run directory (its final_zones.csv: zone centres x, y and rho). Never
replaces an existing FILE without --force.
"""
import argparse
import csv
import math
import os
import sys

import numpy as np
if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def lagrange_1d(geom, nr, t_end, gamma=5.0 / 3.0, q1=0.1, q2=1.0, q_gamma=5.0 / 3.0, cfl=0.5):
    """1D staggered Lagrangian Noh (geom 1 cylindrical, 2 spherical): zone centres and densities."""
    cf = 0.25 * (q_gamma + 1.0)
    r = np.linspace(0.0, 1.0, nr + 1)
    u = -np.ones(nr + 1)
    u[0] = 0.0
    vol = lambda x: x ** (geom + 1) / (geom + 1)
    m = vol(r[1:]) - vol(r[:-1])
    mn = np.zeros(nr + 1)
    mn[:-1] += 0.5 * m
    mn[1:] += 0.5 * m
    e = np.zeros(nr)
    t, dt = 0.0, 1e-4
    while t < t_end - 1e-14:
        V = vol(r[1:]) - vol(r[:-1])
        rho = m / V
        p = (gamma - 1) * rho * e
        c = np.sqrt(gamma * np.maximum(p, 0) / rho)
        du = u[1:] - u[:-1]
        dt = min(cfl * np.min((r[1:] - r[:-1]) / np.maximum(c + q1 * c + 2 * q2 * np.abs(du), 1e-30)), 1.2 * dt,
                 t_end - t)
        rh = r + 0.5 * dt * u
        Vh = vol(rh[1:]) - vol(rh[:-1])
        rhoh = m / Vh
        ph = (gamma - 1) * rhoh * (e - p * (Vh - V) / m)
        ch = np.sqrt(gamma * np.maximum(ph, 0) / rhoh)
        tq = q2 * cf * np.abs(du)
        q = np.where(du < 0, rhoh * (tq + np.sqrt(tq * tq + (q1 * ch) ** 2)) * np.abs(du), 0.0)
        P = ph + q
        A = rh ** geom
        un = u.copy()
        un[1:-1] = u[1:-1] + dt * A[1:-1] * (P[:-1] - P[1:]) / mn[1:-1]
        ub = 0.5 * (u + un)
        e = e - P * (A[1:] * ub[1:] - A[:-1] * ub[:-1]) * dt / m
        r = r + dt * ub
        u = un
        t += dt
    return 0.5 * (r[1:] + r[:-1]), m / (vol(r[1:]) - vol(r[:-1]))


def read_zones(run_dir):
    path = os.path.join(run_dir, "final_zones.csv")
    if not os.path.isfile(path):
        sys.exit(f"plot_noh: {path}: no such file (is {run_dir} a completed crush run?)")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    try:
        x = np.array([float(r["x"]) for r in rows])
        y = np.array([float(r["y"]) for r in rows])
        rho = np.array([float(r["rho"]) for r in rows])
    except KeyError as k:
        sys.exit(f"plot_noh: {path}: no column {k}")
    return np.hypot(x, y), rho


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--geometry", choices=["spherical", "cylindrical"], default="spherical")
    ap.add_argument("--t", type=float, default=0.6)
    ap.add_argument("--nr", type=int, default=100)
    ap.add_argument("--q1", type=float, default=0.1)
    ap.add_argument("--q2", type=float, default=1.0)
    ap.add_argument("--band", type=float, default=0.10, help="the shaded band below exact (0.10: 10%%)")
    ap.add_argument("--pennant", action="store_true")
    ap.add_argument("--force", action="store_true")
    a = ap.parse_args()
    if os.path.exists(a.out) and not a.force:
        sys.exit(f"plot_noh: {a.out} exists: not replaced (--force to replace it)")
    from crush_tools.common import plt

    geom = 2 if a.geometry == "spherical" else 1
    k = geom + 1
    rs = a.t / 3.0
    post = 4.0 ** k
    fig, ax = plt.subplots(figsize=(8, 5))
    rr = np.linspace(1e-4, 2.0 * rs, 400)
    exact = np.where(rr < rs, post, (1.0 + a.t / rr) ** geom)
    ax.plot(rr, exact, "k-", lw=1.2, label=f"exact ({post:g} behind the shock)")
    ax.axhspan((1.0 - a.band) * post, post, color="0.9", zorder=0, label=f"within {100 * a.band:g}% of exact")
    for nr in (a.nr, 2 * a.nr):
        rc, rho = lagrange_1d(geom, nr, a.t, q1=a.q1, q2=a.q2)
        ax.plot(rc, rho, "--", lw=1.2, label=f"1D Lagrangian code, {nr} zones, q1 {a.q1:g} q2 {a.q2:g}")
    marks = "o^sv"
    for i, spec in enumerate(a.runs):
        run, _, label = spec.partition("=")
        r, rho = read_zones(run)
        sel = r < 2.0 * rs
        ax.plot(r[sel], rho[sel], marks[i % 4], ms=2.0, alpha=0.5, label=label or os.path.basename(run.rstrip("/")))
    if a.pennant and geom == 2:
        ax.plot([0.0, 0.5 * rs], [22, 54], "x", color="purple", ms=10, mew=2.5, label="PENNANT (measured): origin, half the radius")
        ax.plot([0.9 * rs, 0.9 * rs], [55, 58], "-", color="purple", lw=4, label="PENNANT: 55-58 behind the shock")
    ax.set_xlim(0, 2.0 * rs)
    ax.set_ylim(0, 1.1 * post)
    ax.set_xlabel("r (cm)")
    ax.set_ylabel("density (g/cm³)")
    ax.set_title(f"{a.geometry} Noh at t = {a.t:g}: shock at r = {rs:g}")
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    print(f"plot_noh: wrote {a.out}")


if __name__ == "__main__":
    from crush_tools.common import run_main
    run_main("plot_noh", main)
