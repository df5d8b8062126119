#!/usr/bin/env python3
"""Pictures of a crush mesoscale run (explicit grains in contact; Debian's matplotlib, h5py, PIL).

usage: plot_meso.py RUN_DIR [--times 2.4,6.83] [--no-gif]
  writes RUN_DIR/gauges.png           the point and line-averaged gauges (m/s against us)
         RUN_DIR/pressure_<t>us.png   zone pressure with every grain outlined (paper Fig. 2c, 2e)
         RUN_DIR/solid_fraction.png   solid fraction on a grid of ~2 grains, at t = 0 and each --times
         RUN_DIR/pressure_xt.png      slab-averaged pressure against position and time (x-t diagram)
         RUN_DIR/porosity_t.png       porosity of the specimen (and of its four quarters) against time
         RUN_DIR/pressure.gif         the pressure field through the snapshots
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
from crush_tools.common import plt  # noqa: E402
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


def pressure_map(R, t_want, vmax=None):
    t, f = R.nearest(t_want)
    d = R.read(f)
    fig, ax = plt.subplots(figsize=figsize(d))
    draw_pressure(ax, R, d, t, vmax)
    fig.tight_layout()
    out = os.path.join(R.dir, f"pressure_{t:.2f}us.png")
    fig.savefig(out, dpi=150)
    plt.close(fig)
    return out


def figsize(d, width=9.0):
    aspect = (d["y1"] - d["y0"] + 0.004) / (d["x1"] - d["x0"] + 0.08)
    return (width, min(8.0, max(2.5, 0.85 * width * aspect + 0.9)))


def draw_pressure(ax, R, d, t, vmax=None):
    p = d["p"] * 1e2  # GPa
    x0, x1 = d["x0"] - 0.04, d["x1"] + 0.04
    keep = (d["cx"] > x0 - 0.01) & (d["cx"] < x1 + 0.01)
    pc = PolyCollection(d["poly"][keep], array=p[keep], cmap="inferno", edgecolors="none")
    pc.set_clim(0, vmax if vmax else max(np.percentile(p[keep], 99.5), 1e-6))
    ax.add_collection(pc)
    segs = d["segs"]
    mid = segs.mean(axis=1)[:, 0]
    ax.add_collection(LineCollection(segs[(mid > x0) & (mid < x1)], colors="0.75", linewidths=0.25))
    ax.set_xlim(x0, x1)
    ax.set_ylim(d["y0"] - 0.002, d["y1"] + 0.002)
    ax.set_aspect("equal")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("y (cm)")
    ax.set_title(f"zone pressure at t = {t - R.t0:.2f} us after impact (grains outlined)")
    plt.colorbar(pc, ax=ax, label="p (GPa)", fraction=0.03, pad=0.01)
    return pc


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
                     f"(specimen {1 - porosity_of(d):.3f})", fontsize=9)
        ax.set_ylabel("y (cm)")
        plt.colorbar(im, ax=ax, fraction=0.03, pad=0.01)
    axes[-1, 0].set_xlabel("x (cm)")
    fig.tight_layout()
    out = os.path.join(R.dir, "solid_fraction.png")
    fig.savefig(out, dpi=140)
    plt.close(fig)
    return out


def porosity_of(d, a=None, b=None):
    a = d["x0"] if a is None else a
    b = d["x1"] if b is None else b
    g = d["grain"] & (d["cx"] >= a) & (d["cx"] < b)
    return 1.0 - d["area"][g].sum() / ((b - a) * (d["y1"] - d["y0"]))


def xt_and_porosity(R, slab=0.01):
    ts, rows, por, quarters = [], [], [], []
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
        por.append(porosity_of(d))
        q = np.linspace(d["x0"], d["x1"], 5)
        quarters.append([porosity_of(d, q[i], q[i + 1]) for i in range(4)])
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    tt = np.array(ts)
    tb = np.concatenate([[tt[0]], 0.5 * (tt[1:] + tt[:-1]), [tt[-1]]])
    m = ax.pcolormesh(edges, tb, np.array(rows), cmap="magma", shading="flat")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("time after impact (us)")
    ax.set_title(f"slab-averaged pressure ({slab * 1e4:.0f} um slabs across the width)")
    plt.colorbar(m, ax=ax, label="p (GPa)")
    fig.tight_layout()
    out1 = os.path.join(R.dir, "pressure_xt.png")
    fig.savefig(out1, dpi=140)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(ts, por, "k-o", ms=3, label="specimen (face to backing)")
    qa = np.array(quarters)
    for i in range(4):
        ax.plot(ts, qa[:, i], "--", lw=1, label=f"quarter {i + 1} (from the face)")
    ax.set_xlabel("time after impact (us)")
    ax.set_ylabel("2D porosity")
    ax.set_title("porosity of the specimen between the moving face and backing")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out2 = os.path.join(R.dir, "porosity_t.png")
    fig.savefig(out2, dpi=140)
    plt.close(fig)
    return [out1, out2]


def animation(R):
    from matplotlib.animation import FuncAnimation, PillowWriter
    frames = [R.read(f) for _, f in R.snaps]
    vmax = max(np.percentile(d["p"] * 1e2, 99.5) for d in frames)
    fig, ax = plt.subplots(figsize=figsize(frames[0], 7.0))

    def draw(i):
        ax.clear()
        for c in list(fig.axes[1:]):
            c.remove()
        draw_pressure(ax, R, frames[i], R.snaps[i][0], vmax)

    anim = FuncAnimation(fig, draw, frames=len(frames))
    out = os.path.join(R.dir, "pressure.gif")
    anim.save(out, writer=PillowWriter(fps=4), dpi=90)
    plt.close(fig)
    return out


def gauges(R):
    t, g = plot_run.read_gauges(R.dir)
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    colors = {"input": "tab:blue", "transmitted": "tab:red"}
    for name, u in g.items():
        base = name.replace("_line", "")
        line = name.endswith("_line")
        ax.plot(t - R.t0, u * 1e4, "--" if line else "-", color=colors.get(base, "k"), lw=1.1 if line else 1.5,
                label=f"{base} ({'line-averaged' if line else 'point, centre'})")
    ax.set_xlabel("time after impact (us)")
    ax.set_ylabel("particle velocity (m/s)")
    ax.set_title(R.summary.get("title", ""))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = os.path.join(R.dir, "gauges.png")
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--times", default="2.4,6.83", help="pressure-map times after impact (us; paper Fig. 2c, 2e)")
    ap.add_argument("--no-gif", action="store_true")
    a = ap.parse_args()
    R = Run(a.run)
    times = [float(x) + R.t0 for x in a.times.split(",") if x]
    made = [gauges(R)]
    if R.snaps:
        made += [pressure_map(R, t) for t in times]
        made.append(solid_fraction(R, times))
        made += xt_and_porosity(R)
        if not a.no_gif:
            made.append(animation(R))
    for m in made:
        print(m)


if __name__ == "__main__":
    main()
