#!/usr/bin/env python3
"""The sugar continuum case in its cylindrical cell (rz) beside the planar strip at the same zone
size: gauge histories on the axis and at r = 10 and 18 mm, and when each departs from the strip.
usage: plot_rz_cell.py CELL_RUN STRIP_RUN OUT.png [OUT.json]"""
import json
import sys

import numpy as np
import os
if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools.common import plt  # noqa: E402


def load(d):
    return np.genfromtxt(d + "/gauges.csv", delimiter=",", names=True)


def arrival(t, u, frac=0.5, ref=None):
    ref = ref if ref is not None else np.max(u)
    i = np.where(u >= frac * ref)[0]
    return float(t[i[0]]) if len(i) else None


def departure(t, u, us, tol):
    """first time after which |u - us| stays above tol for 0.2 us (a sustained departure)"""
    bad = np.abs(u - us) > tol
    for i in range(len(t)):
        if bad[i]:
            j = np.searchsorted(t, t[i] + 0.2)
            if j < len(t) and bad[i:j + 1].all():
                return float(t[i])
    return None


def main():
    cell, strip, out = sys.argv[1], sys.argv[2], sys.argv[3]
    c, s = load(cell), load(strip)
    t = c["time"]
    rows = {}
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    for ax, g in zip(axs, ["input", "transmitted"]):
        us = np.interp(t, s["time"], s[g + "_u"]) * 1e4
        ax.plot(t, us, "k-", lw=2.2, label="planar strip (same zones)")
        for r, col in [("", "C0"), ("_r10", "C1"), ("_r18", "C3")]:
            uc = c[g + r + "_u"] * 1e4
            name = g + r
            plateau = float(np.max(us))
            dep = departure(t, uc, us, 0.05 * plateau)
            late = t > 11.0
            rows[name] = {
                "arrival_us": arrival(t, uc, 0.5, plateau), "strip_arrival_us": arrival(t, us, 0.5, plateau),
                "departs_5pct_us": dep,
                "u_11_12_m_s": float(uc[late].mean()), "strip_u_11_12_m_s": float(us[late].mean()),
            }
            lab = {"": "rz, axis", "_r10": "rz, r = 10 mm", "_r18": "rz, r = 18 mm"}[r]
            ax.plot(t, uc, color=col, lw=1.2, label=lab + (f" (departs {dep:.2f} us)" if dep else " (never departs)"))
            if dep:
                ax.axvline(dep, color=col, ls=":", lw=0.8)
        ax.set_title(f"{g} gauge (sugar {'front' if g == 'input' else 'rear'} face)")
        ax.set_xlabel("time (us)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    axs[0].set_ylabel("particle velocity (m/s)")
    fig.suptitle("sugar continuum: cylindrical cell (rz) vs planar strip; departure = |du| > 5% of the plateau for 0.2 us")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    text = json.dumps(rows, indent=1)
    print(text)
    if len(sys.argv) > 4:
        open(sys.argv[4], "w").write(text + "\n")


if __name__ == "__main__":
    from crush_tools.common import run_main
    run_main("plot_rz_cell", main)
