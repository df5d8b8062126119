#!/usr/bin/env python3
"""Pictures of a crush mesoscale run (explicit grains in contact; Debian's matplotlib, h5py, PIL).

usage: plot_meso.py RUN_DIR [--times 2.4,6.83] [--pmax GPa] [--no-gif]
  writes RUN_DIR/gauges.png           the point and line-averaged gauges (m/s against us), with
                                      crush's and the paper's onsets marked
         RUN_DIR/pressure_<t>us.png   zone pressure with every grain outlined (paper Fig. 2c, 2e), and
                                      below it each grain's mean pressure; one scale for every map
                                      and the animation (--pmax sets it)
         RUN_DIR/solid_fraction.png   solid fraction on a grid of ~2 grains, at t = 0 and each --times
         RUN_DIR/pressure_xt.png      slab-averaged pressure against position and time (x-t diagram;
                                      from histories.h5's pressure tracers when the deck has them)
         RUN_DIR/porosity_t.png       the specimen's porosity against time (summary.json's
                                      specimen_porosity: grain area against the area the deformed
                                      face and backing enclose)
         RUN_DIR/pressure.gif         the pressure field through the snapshots, at a fixed layout
To re-plot a run for other times: plot_meso.py RUN_DIR --times 3.0,8.0 (the snapshots nearest them;
output.snapshot_every in the deck gives more to choose from).
The grains, the face and the backing are found from summary.json's "bodies": the grains are the
group with most bodies, the face the group before it, the backing the group after it.
Slab-averaged pressure = sum(p A) over the zones whose centre is in the slab / the slab's area
(pores included: the force per unit area a plane through the slab carries, as a continuum sees it).
"""
import argparse
import json
import os
import sys

if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools.common import check_snapshot, plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402

from crush_tools import plot_run  # noqa: E402

import h5py  # noqa: E402


class Run:
    def __init__(self, run):
        self.dir = run
        self.summary = json.load(open(os.path.join(run, "summary.json")))
        groups = sorted(self.summary.get("bodies", {}).items(), key=lambda kv: kv[1]["first"])
        if not groups:
            sys.exit(f"plot_meso: {run}/summary.json has no 'bodies' (not a multi-body run)")
        gi = max(range(len(groups)), key=lambda i: groups[i][1]["count"])
        self.grains = (groups[gi][1]["first"], groups[gi][1]["last"])
        self.face = groups[gi - 1][1]["first"] if gi > 0 else None
        self.backing = groups[gi + 1][1]["first"] if gi + 1 < len(groups) else None
        self.snaps = plot_run.snapshots(run)
        self.t0 = self.summary.get("analysis_time_zero", 0.0)
        self.edges = None
        self.box0 = None  # the face's right edge, the backing's left edge, the width, at t = 0
        # the mean positions of the face's right edge and the backing's left edge at any time: their
        # t = 0 positions plus the time integrals of the line-averaged gauges (the same trapezoid
        # weights over the same nodes), when the run has them
        self.edge_motion = None
        try:
            tg, g = plot_run.read_gauges(run)
            if "input_line" in g and "transmitted_line" in g:
                cum = lambda u: np.concatenate([[0.0], np.cumsum(0.5 * (u[1:] + u[:-1]) * np.diff(tg))])
                self.edge_motion = (tg, cum(g["input_line"]), cum(g["transmitted_line"]))
        except (OSError, ValueError, IndexError):
            pass

    def read(self, f):
        with h5py.File(f, "r") as h:
            check_snapshot(h, f, "plot_meso")
            d = {k: h[k][:] for k in ("coordinates", "connectivity", "p", "body")}
        xy, conn = d["coordinates"], d["connectivity"]
        poly = xy[conn]
        x, y = poly[:, :, 0], poly[:, :, 1]
        d["area"] = 0.5 * np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1)
        d["cx"], d["cy"] = x.mean(axis=1), y.mean(axis=1)
        d["poly"] = poly
        b = d["body"].astype(int)
        d["grain"] = (b >= self.grains[0]) & (b <= self.grains[1])
        node_body = np.full(len(xy), -1)
        node_body[conn.ravel()] = np.repeat(b, 4)
        # the specimen box: the face's right edge and the backing's left edge (their mean positions)
        if self.box0 is None:
            gx = d["cx"][d["grain"]]
            fx = xy[node_body == self.face] if self.face is not None else None
            bx = xy[node_body == self.backing] if self.backing is not None else None
            x0 = fx[:, 0].max() if fx is not None else gx.min()
            x1 = bx[:, 0].min() if bx is not None else gx.max()
            ref = fx
            y0, y1 = (ref[:, 1].min(), ref[:, 1].max()) if ref is not None else (d["cy"].min(), d["cy"].max())
            self.box0 = (x0, x1, y0, y1)
        x0, x1, y0, y1 = self.box0
        t = float(h5py.File(f, "r")["time"][()])
        if self.edge_motion is not None:
            tg, df, db = self.edge_motion
            x0, x1 = x0 + np.interp(t, tg, df), x1 + np.interp(t, tg, db)
        d["x0"], d["x1"], d["y0"], d["y1"] = x0, x1, y0, y1
        if self.edges is None:  # body outlines: edges used by one zone only (topology is fixed)
            e = np.stack([conn, np.roll(conn, -1, axis=1)], axis=2).reshape(-1, 2)
            key = np.sort(e, axis=1)
            _, inv, cnt = np.unique(key, axis=0, return_inverse=True, return_counts=True)
            self.edges = e[cnt[inv.ravel()] == 1]
        d["segs"] = xy[self.edges]
        return d

    def nearest(self, t):
        return min(self.snaps, key=lambda s: abs(s[0] - t))


def pressure_scale(R):
    """One scale (GPa) for every map and frame of a run: the largest 99.5th percentile of zone
    pressure near the specimen over its snapshots."""
    top = 0.0
    for _, f in R.snaps:
        d = R.read(f)
        keep = (d["cx"] > d["x0"] - 0.05) & (d["cx"] < d["x1"] + 0.05)
        if keep.any():
            top = max(top, float(np.percentile(d["p"][keep] * 1e2, 99.5)))
    return max(top, 1e-6)


def pressure_map(R, t_want, vmax):
    t, f = R.nearest(t_want)
    d = R.read(f)
    w, hgt = figsize(d)
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(w, 2 * hgt - 0.6))
    draw_pressure(ax, R, d, t, vmax)
    draw_grain_mean(ax2, R, d, t, vmax)
    fig.tight_layout()
    out = os.path.join(R.dir, f"pressure_{t - R.t0:.2f}us.png")
    fig.savefig(out, dpi=150)
    plt.close(fig)
    return out


def figsize(d, width=9.0):
    aspect = (d["y1"] - d["y0"] + 0.004) / (d["x1"] - d["x0"] + 0.08)
    return (width, min(8.0, max(2.5, 0.85 * width * aspect + 0.9)))


OUTLINE = "#39d5ff"  # the bodies' boundaries: cyan over the inferno map, unlike the zones' own seams


def frame(ax, d):
    x0, x1 = d["x0"] - 0.04, d["x1"] + 0.04
    ax.set_xlim(x0, x1)
    ax.set_ylim(d["y0"] - 0.002, d["y1"] + 0.002)
    ax.set_aspect("equal")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("y (cm)")
    return x0, x1


def outlines(ax, d, x0, x1):
    segs = d["segs"]
    mid = segs.mean(axis=1)[:, 0]
    ax.add_collection(LineCollection(segs[(mid > x0) & (mid < x1)], colors=OUTLINE, linewidths=0.6))


def fill_zones(ax, d, values, vmax, title):
    """Every zone near the specimen filled with its value (GPa), edge to edge (no seams between
    zones), the body outlines over it, on the common scale [0, vmax]."""
    x0, x1 = frame(ax, d)
    keep = (d["cx"] > x0 - 0.01) & (d["cx"] < x1 + 0.01)
    pc = PolyCollection(d["poly"][keep], array=values[keep], cmap="inferno", edgecolors="face", linewidths=0.0,
                        antialiased=False)
    pc.set_clim(0, vmax)
    ax.add_collection(pc)
    outlines(ax, d, x0, x1)
    ax.set_title(title, fontsize=10)
    plt.colorbar(pc, ax=ax, label="p (GPa)", fraction=0.03, pad=0.01)
    return pc


def draw_pressure(ax, R, d, t, vmax):
    return fill_zones(ax, d, d["p"] * 1e2, vmax,
                      f"zone pressure at t = {t - R.t0:.2f} us after impact (body outlines in cyan)")


def draw_grain_mean(ax, R, d, t, vmax):
    """Each grain (and each plate) filled with its area-weighted mean pressure."""
    p = d["p"] * 1e2
    b = d["body"].astype(int)
    nb = b.max() + 1
    a = np.abs(d["area"])
    mean = np.bincount(b, weights=p * a, minlength=nb) / np.maximum(np.bincount(b, weights=a, minlength=nb), 1e-300)
    return fill_zones(ax, d, mean[b], vmax,
                      f"grain-averaged pressure at t = {t - R.t0:.2f} us (each body its area-weighted mean)")


def solid_fraction(R, times, cell=0.02):
    picks = [R.snaps[0]] + [R.nearest(t) for t in times]
    fig, axes = plt.subplots(len(picks), 1, figsize=(8, 2.3 * len(picks) + 0.4), squeeze=False)
    for ax, (t, f) in zip(axes[:, 0], picks):
        d = R.read(f)
        x0, x1, y0, y1 = d["x0"], d["x1"], d["y0"], d["y1"]
        nx, ny = max(1, int(round((x1 - x0) / cell))), max(1, int(round((y1 - y0) / cell)))
        g = d["grain"]
        H, _, _ = np.histogram2d(d["cx"][g], d["cy"][g], bins=[nx, ny], range=[[x0, x1], [y0, y1]],
                                 weights=d["area"][g])
        sf = H.T / ((x1 - x0) / nx * (y1 - y0) / ny)
        im = ax.imshow(np.clip(sf, 0, 1), origin="lower", extent=[x0, x1, y0, y1], cmap="cividis", vmin=0.4,
                       vmax=1.0, aspect="auto")
        ax.set_title(f"t = {t - R.t0:.2f} us: solid fraction in {cell * 10:.1f} mm cells "
                     f"(specimen {specimen_solid_fraction(R, t)})", fontsize=9)
        ax.set_ylabel("y (cm)")
        plt.colorbar(im, ax=ax, fraction=0.03, pad=0.01)
    axes[-1, 0].set_xlabel("x (cm)")
    fig.tight_layout()
    out = os.path.join(R.dir, "solid_fraction.png")
    fig.savefig(out, dpi=140)
    plt.close(fig)
    return out


def specimen_solid_fraction(R, t):
    """1 - the specimen's porosity at snapshot time t (summary.json's specimen_porosity), as text."""
    for h in R.summary.get("specimen_porosity", {}).values():
        return f"{1 - float(np.interp(t - R.t0, h['t_us'], h['porosity'])):.3f}"
    return "n/a"


def xt_and_porosity(R, slab=0.01):
    made = []
    ts, rows = [], []
    xlo = xhi = None
    for t, f in R.snaps:
        d = R.read(f)
        if xlo is None:
            xlo, xhi = d["x0"] - 0.1, d["x1"] + 0.2
            edges = np.arange(xlo, xhi + slab, slab)
        w = d["y1"] - d["y0"]
        num, _ = np.histogram(d["cx"], bins=edges, weights=d["p"] * d["area"])
        rows.append(num / (slab * w) * 1e2)  # GPa
        ts.append(t - R.t0)
    hist = plot_run.read_histories(R.dir, "p")
    fig, axes = plt.subplots(1, 2 if hist is not None else 1, figsize=(13 if hist is not None else 7.5, 4.8),
                             squeeze=False)
    ax = axes[0, 0]
    tt = np.array(ts)
    tb = np.concatenate([[tt[0]], 0.5 * (tt[1:] + tt[:-1]), [tt[-1]]])
    m = ax.pcolormesh(edges, tb, np.array(rows), cmap="magma", shading="flat")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("time after impact (us)")
    ax.set_title(f"slab-averaged pressure ({slab * 1e4:.0f} um slabs, {len(ts)} snapshots)", fontsize=10)
    plt.colorbar(m, ax=ax, label="p (GPa)")
    if hist is not None:  # the tracers: every `every` cycles, at their material points
        t, x, v = hist
        ax = axes[0, 1]
        T = np.repeat((t - R.t0)[:, None], x.shape[1], axis=1)
        m = ax.scatter(x.ravel(), T.ravel(), c=v.ravel() * 1e2, s=1.0, cmap="magma", marker="s", linewidths=0,
                       vmin=0.0, vmax=float(np.percentile(v * 1e2, 99.5)))
        ax.set_xlim(xlo, xhi)
        ax.set_xlabel("x (cm)")
        ax.set_title(f"zone pressure on {x.shape[1]} Lagrangian tracers, {len(t)} samples", fontsize=10)
        plt.colorbar(m, ax=ax, label="p (GPa)")
    fig.tight_layout()
    out1 = os.path.join(R.dir, "pressure_xt.png")
    fig.savefig(out1, dpi=140)
    plt.close(fig)
    made.append(out1)
    sp = R.summary.get("specimen_porosity", {})
    if sp:
        fig, ax = plt.subplots(figsize=(7, 4.2))
        for name, h in sp.items():
            ax.plot(h["t_us"], h["porosity"], "k-", lw=1.5, label=f"{name}: {h['initial']:.3f} -> {h['final']:.3f}")
        ax.set_xlabel("time after impact (us)")
        ax.set_ylabel("2D porosity")
        ax.set_title("specimen porosity: 1 - grain area / area between the deformed face and backing", fontsize=10)
        ax.set_ylim(bottom=0.0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        out2 = os.path.join(R.dir, "porosity_t.png")
        fig.savefig(out2, dpi=140)
        plt.close(fig)
        made.append(out2)
    return made


def animation(R, vmax):
    """The pressure field through the snapshots: one figure, one axes and one colour bar for
    every frame (only the colours and the title change), so nothing moves or is clipped."""
    from matplotlib.animation import FuncAnimation, PillowWriter
    frames = [R.read(f) for _, f in R.snaps]
    d0 = frames[0]
    fig, ax = plt.subplots(figsize=figsize(d0, 7.0))
    fig.subplots_adjust(left=0.08, right=0.9, bottom=0.16, top=0.86)
    x0, x1 = frame(ax, d0)
    x0, x1 = min(x0, min(d["x0"] - 0.04 for d in frames)), max(x1, max(d["x1"] + 0.04 for d in frames))
    ax.set_xlim(x0, x1)
    pc = PolyCollection(d0["poly"], array=d0["p"] * 1e2, cmap="inferno", edgecolors="face", linewidths=0.0,
                        antialiased=False)
    pc.set_clim(0, vmax)
    ax.add_collection(pc)
    lc = LineCollection(d0["segs"], colors=OUTLINE, linewidths=0.4)
    ax.add_collection(lc)
    cax = fig.add_axes([0.92, 0.16, 0.015, 0.70])
    fig.colorbar(pc, cax=cax, label="p (GPa)")
    title = ax.set_title("", fontsize=9)

    def draw(i):
        d = frames[i]
        pc.set_verts(d["poly"])
        pc.set_array(d["p"] * 1e2)
        lc.set_segments(d["segs"])
        title.set_text(f"zone pressure, t = {R.snaps[i][0] - R.t0:.2f} us after impact")
        return pc, lc, title

    anim = FuncAnimation(fig, draw, frames=len(frames))
    out = os.path.join(R.dir, "pressure.gif")
    anim.save(out, writer=PillowWriter(fps=4), dpi=90)
    plt.close(fig)
    return out


def gauges(R):
    t, g = plot_run.read_gauges(R.dir)
    fig, ax = plt.subplots(figsize=(8.8, 4.5))
    colors = {"input": "tab:blue", "transmitted": "tab:red"}
    umax = 0.0
    for name, u in g.items():
        base = name.replace("_line", "")
        line = name.endswith("_line")
        umax = max(umax, float(np.max(u)) * 1e4)
        ax.plot(t - R.t0, u * 1e4, "--" if line else "-", color=colors.get(base, "k"), lw=1.1 if line else 1.5,
                label=f"{base} ({'line-averaged' if line else 'point, centre'})")
    plot_run.mark_onsets(ax, R.summary, colors, umax)
    ax.plot([], [], "k:", lw=1.0, label="crush onset")
    if any("reference_onset_us" in m for m in R.summary.get("gauge_metrics", {}).values()):
        ax.plot([], [], "k--", lw=0.8, label="paper onset")
    ax.set_xlabel("time after impact (us)")
    ax.set_ylabel("particle velocity (m/s)")
    ax.set_title(R.summary.get("title", ""))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    out = os.path.join(R.dir, "gauges.png")
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--times", default="2.4,6.83", help="pressure-map times after impact (us; paper Fig. 2c, 2e)")
    ap.add_argument("--pmax", type=float, default=None,
                    help="the top of the pressure scale of every map and the animation, GPa (default: the run's "
                         "largest 99.5th percentile)")
    ap.add_argument("--no-gif", action="store_true")
    a = ap.parse_args()
    R = Run(a.run)
    times = [float(x) + R.t0 for x in a.times.split(",") if x]
    made = [gauges(R)]
    if R.snaps:
        vmax = a.pmax or pressure_scale(R)
        made += [pressure_map(R, t, vmax) for t in times]
        made.append(solid_fraction(R, times))
        made += xt_and_porosity(R)
        if not a.no_gif:
            made.append(animation(R, vmax))
    for m in made:
        print(m)


if __name__ == "__main__":
    from crush_tools.common import run_main
    run_main("plot_meso", main)
