#!/usr/bin/env python3
"""packing.png: the grains of a crush packing drawn to scale, coloured by coordination number."""
import csv, json, math, os, sys

if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools.common import plt  # noqa: E402
from matplotlib.collections import PolyCollection

d = sys.argv[1]
meta = json.load(open(os.path.join(d, "packing.json")))
rows = list(csv.DictReader(open(os.path.join(d, "packing.csv"))))
coord = meta.get("coordination_of_grain") or None
polys = []
for r in rows:
    x, y, a, s = (float(r[k]) for k in ("x", "y", "angle", "side"))
    c, sn, h = math.cos(a), math.sin(a), 0.5 * s
    polys.append([(10 * (x + c * lx - sn * ly), 10 * (y + sn * lx + c * ly)) for lx, ly in ((-h, -h), (h, -h), (h, h), (-h, h))])
L, W = meta["box_cm"]
fig, ax = plt.subplots(figsize=(10, 10 * W / L + 1.2))
vals = [int(r["coordination"]) for r in rows] if "coordination" in rows[0] else [0] * len(rows)
pc = PolyCollection(polys, array=vals, cmap="viridis", edgecolor="k", linewidth=0.2)
ax.add_collection(pc)
ax.set_xlim(0, 10 * L); ax.set_ylim(0, 10 * W); ax.set_aspect("equal")
ax.set_xlabel("x along the shock (mm)"); ax.set_ylabel("y (mm)")
ax.set_title(f"{len(rows)} grains, 2D porosity {meta['porosity']:.4f} (target {meta['target']:.4f}), "
             f"{meta['floating']} floating, seed {meta['seed']}")
fig.colorbar(pc, ax=ax, label="coordination number", shrink=0.8)
fig.savefig(os.path.join(d, "packing.png"), dpi=110, bbox_inches="tight")
