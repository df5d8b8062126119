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
from crush_tools.common import check_snapshot, h5_text, plt  # noqa: E402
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


def mark_onsets(ax, s, colors, ymax):
    """crush's plateau onsets (dotted, in the gauge's colour) and the reference ones the deck gives
    (gauges[].reference_onset: the paper's; dashed black), each labelled with its time."""
    for j, (name, m) in enumerate(s.get("gauge_metrics", {}).items()):
        c = colors.get(name.replace("_line", ""), f"C{j}")
        if m.get("valid") == "yes" and m.get("onset_us") is not None and m["onset_us"] >= 0:
            ax.axvline(m["onset_us"], color=c, ls=":", lw=1.0)
            ax.annotate(f"{m['onset_us']:.2f}", (m["onset_us"], ymax * (0.06 + 0.07 * j)), color=c, fontsize=7,
                        xytext=(2, 0), textcoords="offset points")
        ref = m.get("reference_onset_us")
        if ref is not None:
            ax.axvline(ref, color="k", ls="--", lw=0.8)
            ax.annotate(f"paper {ref:.2f}", (ref, ymax * (0.93 - 0.07 * j)), fontsize=7, xytext=(2, 0),
                        textcoords="offset points")


def plot_gauges(runs, labels, out, gauges=None):
    """gauges: the names to draw (None: every gauge of the run)"""
    fig, ax = plt.subplots(figsize=(8.5, 4.5))
    styles = ["-", "--", ":", "-."]
    colors = {"input": "tab:blue", "transmitted": "tab:red"}
    umax = 0.0
    for i, (run, lab) in enumerate(zip(runs, labels)):
        t, g = read_gauges(run)
        s = summary(run)
        t0 = s.get("analysis_time_zero", 0.0)
        for j, (name, u) in enumerate((k, v) for k, v in g.items() if gauges is None or k in gauges):
            umax = max(umax, float(np.max(u)) * 1e4)
            if len(runs) == 1:
                ax.plot(t - t0, u * 1e4, "-", color=colors.get(name, f"C{j}"), label=name, lw=1.6)
            else:  # overlay: colour per run, line style per gauge
                ax.plot(t - t0, u * 1e4, styles[j % 4], color=f"C{i}", label=f"{name} ({lab})", lw=1.4)
    if len(runs) == 1:
        mark_onsets(ax, summary(runs[0]), colors, umax)
        ax.plot([], [], "k:", lw=1.0, label="crush onset")
        if any("reference_onset_us" in m for m in summary(runs[0]).get("gauge_metrics", {}).values()):
            ax.plot([], [], "k--", lw=0.8, label="paper onset")
    ax.set_xlabel("time after impact (us)")
    ax.set_ylabel("particle velocity (m/s)")
    title = summary(runs[0]).get("title", os.path.basename(runs[0]))
    ax.set_title(title if len(runs) == 1 else f"{title}: overlay")
    ax.grid(alpha=0.3)
    # the legend beside the axes, never over the data
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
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


def region_names(run):
    """{id: name} from summary.json's regions"""
    return {r["id"]: r["name"] for r in summary(run).get("regions", [])}


def read_snapshot(f):
    with h5py.File(f, "r") as h:
        check_snapshot(h, f, "plot_run")
        d = {k: h[k][:] for k in ("coordinates", "connectivity", "p")}
        d["region"] = h["region"][:].astype(int)
        d["time"] = float(np.ravel(h["time"][()])[0])
    return d


def cell_window(run, d, skip=("flyer",)):
    """The x range of every region but the flyer (the cell: face, specimen, backing) and the
    interfaces between regions along the strip, both at this snapshot's positions."""
    names = region_names(run)
    xy, conn, reg = d["coordinates"], d["connectivity"], d["region"]
    cx = xy[conn][:, :, 0].mean(axis=1)
    keep = np.array([names.get(r, "") not in skip for r in reg])
    if not keep.any():
        keep[:] = True
    lo, hi = xy[conn[keep]][:, :, 0].min(), xy[conn[keep]][:, :, 0].max()
    order = np.argsort(cx)
    r = reg[order]
    change = np.nonzero(r[1:] != r[:-1])[0]
    xs = xy[conn[order]][:, :, 0]
    interfaces = []
    for i in change:  # the shared x of two neighbouring zones of different regions
        x = 0.5 * (xs[i].max() + xs[i + 1].min())
        if lo - 1e-9 <= x <= hi + 1e-9 and not any(abs(x - a) < 1e-6 for a, _ in interfaces):
            interfaces.append((x, f"{names.get(r[i], r[i])} | {names.get(r[i + 1], r[i + 1])}"))
    return lo, hi, interfaces


def pressure_scale(snaps):
    """One pressure scale (GPa) for every map of a run: the largest 99.5th percentile over its snapshots."""
    top = 0.0
    for _, f in snaps:
        with h5py.File(f, "r") as h:
            top = max(top, float(np.percentile(h["p"][:] * 1e2, 99.5)))
    return max(top, 1e-6)


def plot_pressure_maps(run, times, pmax=None):
    if h5py is None:
        print("h5py missing: no pressure maps", file=sys.stderr)
        return []
    snaps = snapshots(run)
    if not snaps:
        return []
    vmax = pmax or pressure_scale(snaps)
    made = []
    for want in times:
        t, f = min(snaps, key=lambda s: abs(s[0] - want))
        d = read_snapshot(f)
        xy, conn, p = d["coordinates"], d["connectivity"], d["p"] * 1e2  # GPa
        lo, hi, interfaces = cell_window(run, d)
        polys = xy[conn]
        ny = len(np.unique(np.round(xy[conn][:, :, 1].mean(axis=1), 9)))
        if ny <= 2:  # a strip one or two zones high: the map is a profile
            fig, ax = plt.subplots(figsize=(8.5, 3.6))
            cx = polys[:, :, 0].mean(axis=1)
            o = np.argsort(cx)
            ax.plot(cx[o], p[o], "k-", lw=1.2)
            ax.set_ylim(min(0.0, p.min() * 1.05), vmax * 1.05)
            ax.set_ylabel("p (GPa)")
            ax.set_title(f"pressure along the cell at t = {t:.2f} us (same scale at every time)")
        else:
            fig, ax = plt.subplots(figsize=(9, 3.2))
            pc = PolyCollection(polys, array=p, cmap="viridis", edgecolors="face", linewidths=0.0)
            pc.set_clim(0.0, vmax)
            ax.add_collection(pc)
            ax.set_ylim(xy[:, 1].min(), xy[:, 1].max())
            ax.set_ylabel("y (cm)")
            ax.set_title(f"zone pressure at t = {t:.2f} us")
            fig.colorbar(pc, ax=ax, label="p (GPa)")
        for x, lab in interfaces:
            ax.axvline(x, color="tab:red", lw=0.8, ls="--")
            ax.annotate(lab, (x, 1.0), xycoords=("data", "axes fraction"), fontsize=7, rotation=90, va="top",
                        ha="right", color="tab:red")
        ax.set_xlim(lo, hi)
        ax.set_xlabel("x (cm)")
        fig.tight_layout()
        out = os.path.join(run, f"pressure_{t:.2f}us.png")
        fig.savefig(out, dpi=130)
        plt.close(fig)
        made.append(out)
    return made


def read_histories(run, field="p"):
    """The first tracer history of `field` in RUN/histories.h5: (t, x[sample][point], value), or None."""
    path = os.path.join(run, "histories.h5")
    if h5py is None or not os.path.exists(path):
        return None
    with h5py.File(path, "r") as h:
        for name in h:
            g = h[name]
            if isinstance(g, h5py.Group) and "field" in g and h5_text(g["field"]) == field:
                return g["t"][:], g["x"][:], g["value"][:]
    return None


def plot_pressure_xt(run):
    if h5py is None:
        return None
    t0 = summary(run).get("analysis_time_zero", 0.0)
    hist = read_histories(run, "p")
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    if hist is not None:  # the tracers: every `every` cycles, each at its material point's position
        t, x, v = hist
        T = np.repeat((t - t0)[:, None], x.shape[1], axis=1)
        m = ax.pcolormesh(x, T, v * 1e2, cmap="magma", shading="gouraud")
        ax.set_title(f"pressure on {x.shape[1]} Lagrangian tracers, {len(t)} samples (histories.h5)")
    else:
        snaps = snapshots(run)
        if len(snaps) < 3:
            plt.close(fig)
            return None
        ts, xs, ps = [], None, []
        for tt, f in snaps:
            with h5py.File(f, "r") as h:
                xy, conn, p = h["coordinates"][:], h["connectivity"][:], h["p"][:] * 1e2
            cx = xy[conn][:, :, 0].mean(axis=1)
            order = np.argsort(cx)
            ts.append(tt - t0)
            ps.append(np.interp(np.linspace(cx.min(), cx.max(), 800), cx[order], p[order]))
            xs = (cx.min(), cx.max())
        m = ax.imshow(np.array(ps), aspect="auto", origin="lower", extent=[xs[0], xs[1], ts[0], ts[-1]],
                      cmap="magma", interpolation="nearest")
        ax.set_title(f"pressure from {len(snaps)} snapshots (add a `histories` line for a smooth diagram)")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("time after impact (us)")
    fig.colorbar(m, ax=ax, label="p (GPa)")
    fig.tight_layout()
    out = os.path.join(run, "pressure_xt.png")
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--times", default="2.72,7.12", help="pressure-map times (us)")
    ap.add_argument("--pmax", type=float, default=None,
                    help="the top of the pressure scale, GPa (default: one scale for all the run's maps)")
    ap.add_argument("--compare", nargs="*", default=[], help="other runs to overlay on the gauge plot")
    ap.add_argument("--labels", default=None)
    ap.add_argument("--out", default=None, help="gauge plot file (default RUN/gauges.png)")
    a = ap.parse_args()
    runs = [a.run] + a.compare
    labels = a.labels.split(",") if a.labels else [os.path.basename(os.path.normpath(r)) for r in runs]
    made = [plot_gauges(runs, labels, a.out or os.path.join(a.run, "gauges.png"))]
    if not a.compare:
        made += plot_pressure_maps(a.run, [float(x) for x in a.times.split(",") if x], a.pmax)
        xt = plot_pressure_xt(a.run)
        if xt:
            made.append(xt)
    for m in made:
        print(m)


if __name__ == "__main__":
    from crush_tools.common import run_main
    run_main("plot_run", main)
