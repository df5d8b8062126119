#!/usr/bin/env python3
"""Rate-dependent compaction in the sugar continuum case: the transmitted gauge for each tau of a
sugar_relaxation sweep, and a table of what docs/models.md reports.

usage: plot_relaxation.py SWEEP_DIR [--png PATH]
Reads SWEEP_DIR/sweep_metrics.csv and each run's gauges.csv. Per tau: the 10-90% rise time and
the onset and the plateau (summary.json's: the median over arrival + 0.3 .. + 1.3 us), the transmitted velocity 0.5 us before the experiment's onset (6.83 us:
a frozen precursor shows here), the early peak (largest transmitted velocity from arrival to
11 us minus the late state) and the late state (mean over 11-12 us, after the reverberations; the
end state that must not depend on tau).
"""
import argparse
import csv
import os

import sys
if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools.common import plt  # noqa: E402
import numpy as np  # noqa: E402

T_EXP_ONSET = 6.83  # the paper's transmitted onset (Fig. 2e), us


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir")
    ap.add_argument("--png", default=None)
    a = ap.parse_args()
    rows = [r for r in csv.DictReader(open(os.path.join(a.sweep_dir, "sweep_metrics.csv"))) if r["status"] == "ok"]
    if not rows:
        raise SystemExit(f"plot_relaxation: no completed run in {a.sweep_dir}")
    fig, ax = plt.subplots(figsize=(8, 4.6))
    cmap = plt.get_cmap("viridis")
    print("| tau (us) | rise 10-90% (us) | arrival (us) | onset (us) | plateau window (m/s) | u at 6.33 us (m/s) | early peak (m/s) | late state 11-12 us (m/s) |")
    print("|---|---|---|---|---|---|---|---|")
    for i, r in enumerate(rows):
        g = np.genfromtxt(os.path.join(a.sweep_dir, r["run_dir"], "gauges.csv"), delimiter=",", names=True)
        t, u = g["time"], g["transmitted_u"] * 1e4
        late = u[(t >= 11.0) & (t <= 12.0)].mean() if t[-1] >= 12.0 else float("nan")
        arr = float(r["transmitted_arrival_us"])
        peak = u[(t >= arr) & (t <= 11.0)].max() - late
        pre = np.interp(T_EXP_ONSET - 0.5, t, u)
        print(f"| {float(r['value']):g} | {float(r['transmitted_rise_10_90_us']):.2f} | {arr:.2f} | "
              f"{float(r['transmitted_onset_us']):.2f} | {float(r['transmitted_plateau_m_per_s']):.1f} | {pre:.2f} | {peak:+.1f} | {late:.1f} |")
        ax.plot(t, u, color=cmap(i / max(1, len(rows) - 1)), lw=1.2, label=f"tau = {float(r['value']):g} us")
    ax.axvline(T_EXP_ONSET, color="k", ls=":", lw=1)
    ax.text(T_EXP_ONSET, 5, " experiment's onset", fontsize=8)
    ax.set_xlim(5, 12)
    ax.set_xlabel("time from impact (us)")
    ax.set_ylabel("transmitted particle velocity (m/s)")
    ax.set_title("sugar continuum (MK): rate-dependent compaction, transmitted gauge")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    png = a.png or os.path.join(a.sweep_dir, "relaxation_transmitted.png")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"plot_relaxation: {png}")


if __name__ == "__main__":
    from crush_tools.common import run_main
    run_main("plot_relaxation", main)
