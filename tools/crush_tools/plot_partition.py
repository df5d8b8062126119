#!/usr/bin/env python3
"""The partition of crush check --ranks N --picture FILE: every zone coloured by the rank that owns
it, with the balance in the title. usage: plot_partition.py DIR OUT.png (DIR: zones.csv and
partition.json, written by crush check)."""
import json, os, sys

if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools.common import plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

d, out = sys.argv[1], sys.argv[2]
meta = json.load(open(os.path.join(d, "partition.json")))
z = np.loadtxt(os.path.join(d, "zones.csv"), delimiter=",", skiprows=1, ndmin=2)
quads = 10.0 * z[:, :8].reshape(-1, 4, 2)  # mm
rank = z[:, 8].astype(int)
R = meta["ranks"]
lo, hi = quads.reshape(-1, 2).min(axis=0), quads.reshape(-1, 2).max(axis=0)
span = np.maximum(hi - lo, 1e-9)
fig, ax = plt.subplots(figsize=(11, min(11, max(2.5, 11 * span[1] / span[0] + 1.2))))
cmap = plt.get_cmap("tab20" if R > 10 else "tab10", max(R, 2))
pc = PolyCollection(quads, array=rank, cmap=cmap, clim=(-0.5, max(R, 2) - 0.5), edgecolor="face", linewidth=0.05)
ax.add_collection(pc)
ax.set_xlim(lo[0], hi[0]); ax.set_ylim(lo[1], hi[1]); ax.set_aspect("equal")
ax.set_xlabel("x (mm)"); ax.set_ylabel("y (mm)")
title = (f"{meta['zones']:,} zones over {R} ranks: zone imbalance {meta['imbalance']:.3f}, "
         f"ghosts {meta['ghost_percent']:.2f}% of the zones, {meta['split_bodies']} bodies split")
if meta.get("contact"):
    title += f"\nsurface segments (the contact's work) imbalance {meta['contact_imbalance']:.3f}"
ax.set_title(title, fontsize=10)
wide = span[1] < 0.4 * span[0]  # a strip: the colour bar under it
cb = fig.colorbar(pc, ax=ax, shrink=0.5 if wide else 0.8, aspect=40 if wide else 20, ticks=range(R) if R <= 20 else None,
                  orientation="horizontal" if wide else "vertical", pad=0.3 if wide else 0.05)
cb.set_label("rank")
fig.savefig(out, dpi=110, bbox_inches="tight")
