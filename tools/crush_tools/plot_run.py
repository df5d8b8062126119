#!/usr/bin/env python3
"""Pictures of a crush run (Debian's python3-matplotlib and python3-h5py).

usage: plot_run.py RUN_DIR [--times T1,T2,...] [--compare OTHER_RUN ...] [--labels A,B,...]
  writes RUN_DIR/gauges.png             gauge histories, m/s against us (like the paper's Fig. 4a)
         RUN_DIR/pressure_<t>us.png     zone pressure maps at the snapshot times nearest T
         RUN_DIR/pressure_xt.png        pressure against position and time from all snapshots
"""
import argparse
import csv
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools.common import plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

try:
    import h5py
except ImportError:  # pressure maps need h5py; gauge plots do not
    h5py = None


def read_gauges(run):
    with open(os.path.join(run, "gauges.csv")) as f:
        rows = list(csv.reader(f))
    head, data = rows[0], np.array(rows[1:], dtype=float)
    t = data[:, 0]
    names = [h[:-2] for h in head[1::2]]
    return t, {n: data[:, 1 + 2 * i] for i, n in enumerate(names)}


def summary(run):
    p = os.path.join(run, "summary.json")
    return json.load(open(p)) if os.path.exists(p) else {}


def plot_gauges(runs, labels, out, gauges=None):
    """gauges: the names to draw (None: every gauge of the run)"""
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    styles = ["-", "--", ":", "-."]
    colors = {"input": "tab:blue", "transmitted": "tab:red"}
    for i, (run, lab) in enumerate(zip(runs, labels)):
        t, g = read_gauges(run)
        s = summary(run)
        t0 = s.get("analysis_time_zero", 0.0)
        for j, (name, u) in enumerate((k, v) for k, v in g.items() if gauges is None or k in gauges):
            if len(runs) == 1:
                ax.plot(t - t0, u * 1e4, "-", color=colors.get(name, f"C{j}"), label=name, lw=1.6)
            else:  # overlay: colour per run, line style per gauge
                ax.plot(t - t0, u * 1e4, styles[j % 4], color=f"C{i}", label=f"{name} ({lab})", lw=1.4)
        for name, m in s.get("gauge_metrics", {}).items():
            if len(runs) == 1 and m.get("valid") == "yes":
                ax.axvline(m["onset_us"], color=colors.get(name, "k"), lw=0.6, alpha=0.5)
    ax.set_xlabel("time (us)")
    ax.set_ylabel("particle velocity (m/s)")
    title = summary(runs[0]).get("title", os.path.basename(runs[0]))
    ax.set_title(title if len(runs) == 1 else f"{title}: overlay")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=1 if len(runs) < 5 else 2)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def snapshots(run):
    x = os.path.join(run, "fields.xdmf")
    if not os.path.exists(x):
        return []
    out = []
    for g in ET.parse(x).getroot().find("Domain/Grid").findall("Grid"):
        t = float(g.find("Time").get("Value"))
        f = g.find("Topology/DataItem").text.split(":")[0].strip()
        out.append((t, os.path.join(run, f)))
    return out


def plot_pressure_maps(run, times):
    if h5py is None:
        print("h5py missing: no pressure maps", file=sys.stderr)
        return []
    snaps = snapshots(run)
    made = []
    for want in times:
        t, f = min(snaps, key=lambda s: abs(s[0] - want))
        with h5py.File(f, "r") as h:
            xy, conn, p = h["coordinates"][:], h["connectivity"][:], h["p"][:] * 1e2  # GPa
        polys = xy[conn]
        fig, ax = plt.subplots(figsize=(9, 2.6))
        pc = PolyCollection(polys, array=p, cmap="viridis", edgecolors="none")
        ax.add_collection(pc)
        ax.set_xlim(xy[:, 0].min(), xy[:, 0].max())
        ax.set_ylim(xy[:, 1].min(), xy[:, 1].max())
        ax.set_aspect("auto")
        ax.set_xlabel("x (cm)")
        ax.set_ylabel("y (cm)")
        ax.set_title(f"zone pressure at t = {t:.2f} us")
        fig.colorbar(pc, ax=ax, label="p (GPa)")
        fig.tight_layout()
        out = os.path.join(run, f"pressure_{t:.2f}us.png")
        fig.savefig(out, dpi=130)
        plt.close(fig)
        made.append(out)
    return made


def plot_pressure_xt(run):
    if h5py is None:
        return None
    snaps = snapshots(run)
    if len(snaps) < 3:
        return None
    ts, xs, ps = [], None, []
    for t, f in snaps:
        with h5py.File(f, "r") as h:
            xy, conn, p = h["coordinates"][:], h["connectivity"][:], h["p"][:] * 1e2
        cx = xy[conn][:, :, 0].mean(axis=1)
        order = np.argsort(cx)
        ts.append(t)
        ps.append(np.interp(np.linspace(cx.min(), cx.max(), 800), cx[order], p[order]))
        xs = (cx.min(), cx.max())
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    im = ax.imshow(np.array(ps), aspect="auto", origin="lower", extent=[xs[0], xs[1], ts[0], ts[-1]],
                   cmap="magma", interpolation="nearest")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("time (us)")
    ax.set_title("pressure (snapshots)")
    fig.colorbar(im, ax=ax, label="p (GPa)")
    fig.tight_layout()
    out = os.path.join(run, "pressure_xt.png")
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--times", default="2.72,7.12", help="pressure-map times (us)")
    ap.add_argument("--compare", nargs="*", default=[], help="other runs to overlay on the gauge plot")
    ap.add_argument("--labels", default=None)
    ap.add_argument("--out", default=None, help="gauge plot file (default RUN/gauges.png)")
    a = ap.parse_args()
    runs = [a.run] + a.compare
    labels = a.labels.split(",") if a.labels else [os.path.basename(os.path.normpath(r)) for r in runs]
    made = [plot_gauges(runs, labels, a.out or os.path.join(a.run, "gauges.png"))]
    if not a.compare:
        made += plot_pressure_maps(a.run, [float(x) for x in a.times.split(",") if x])
        xt = plot_pressure_xt(a.run)
        if xt:
            made.append(xt)
    for m in made:
        print(m)


if __name__ == "__main__":
    main()
