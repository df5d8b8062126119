#!/usr/bin/env python3
"""crush revolve: an rz snapshot turned about the axis into a 3D hexahedral mesh for ParaView.

usage: /usr/bin/python3 tools/crush_tools/revolve.py RUN/snap_NNNNN.h5 [--out FILE.xdmf] [--segments 36]
                                            [--angle 270] [--force]

An rz run's snapshots hold the r-z half plane (x = z along the axis, y = r >= 0): ParaView shows a
flat strip. This writes FILE.xdmf and FILE.h5 (default: next to the snapshot, snap_NNNNN_revolved)
with every zone swept through `angle` degrees in `segments` steps (a 3/4 revolution by default, so
the cut shows the inside): one hexahedron per zone and step, each zone field repeated, and the
node velocity as a 3D vector (u along the axis, v radially). Nodes on the axis are repeated per
step (their hexahedra degenerate into wedges, which ParaView draws). Existing outputs are never
replaced without --force. Exit 2 on bad input (not an rz snapshot, a missing file).
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np

if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools.common import check_snapshot  # noqa: E402

try:
    import h5py
except ImportError:  # pragma: no cover
    sys.exit("crush revolve: needs python3-h5py (bash ci/setup.sh installs it)")


def fail(msg):
    print(f"crush revolve: error: {msg}", file=sys.stderr)
    sys.exit(2)


def revolve(coords, conn, segments, angle_deg):
    """Node coordinates (N (S+1), 3) and hexahedra (Z S, 8) of the half plane swept about x."""
    n = coords.shape[0]
    th = np.radians(angle_deg) * np.arange(segments + 1) / segments
    x, r = coords[:, 0], coords[:, 1]
    xyz = np.empty((segments + 1, n, 3))
    xyz[:, :, 0] = x[None, :]
    xyz[:, :, 1] = r[None, :] * np.cos(th)[:, None]
    xyz[:, :, 2] = r[None, :] * np.sin(th)[:, None]
    k = np.arange(segments)[:, None, None]
    hexes = np.concatenate([conn[None, :, :] + k * n, conn[None, :, :] + (k + 1) * n], axis=2)
    return xyz.reshape(-1, 3), hexes.reshape(-1, 8).astype(np.int64), th


def main(argv=None):
    ap = argparse.ArgumentParser(prog="crush revolve", description=__doc__.split("\n")[0])
    ap.add_argument("snapshot")
    ap.add_argument("--out", default=None, help="FILE.xdmf (FILE.h5 beside it)")
    ap.add_argument("--segments", type=int, default=36)
    ap.add_argument("--angle", type=float, default=270.0, help="degrees swept (360: the whole body)")
    ap.add_argument("--force", action="store_true", help="replace existing outputs")
    a = ap.parse_args(argv)
    if not (1 <= a.segments <= 720):
        fail(f"--segments {a.segments}: must be 1..720")
    if not (0.0 < a.angle <= 360.0):
        fail(f"--angle {a.angle}: must be in (0, 360]")
    if not os.path.isfile(a.snapshot):
        fail(f"{a.snapshot}: no such file")
    stem = a.out[:-5] if a.out and a.out.endswith(".xdmf") else (a.out or os.path.splitext(a.snapshot)[0] + "_revolved")
    xdmf, h5 = stem + ".xdmf", stem + ".h5"
    if os.path.realpath(h5) == os.path.realpath(a.snapshot) or os.path.realpath(xdmf) == os.path.realpath(a.snapshot):
        fail(f"--out {a.out}: would write over the snapshot it reads ({a.snapshot}); choose another name")
    if not os.path.isdir(os.path.dirname(os.path.abspath(xdmf))):
        fail(f"--out {a.out}: the folder {os.path.dirname(os.path.abspath(xdmf))} does not exist")
    for f in (xdmf, h5):
        if os.path.exists(f) and not a.force:
            fail(f"{f} exists (--force replaces it)")
    try:
        src = h5py.File(a.snapshot, "r")
        conn = check_snapshot(src, a.snapshot, "crush revolve")
        coords = src["coordinates"][:]
    except (OSError, KeyError) as e:
        fail(f"{a.snapshot}: not a crush snapshot ({e})")
    if coords.ndim != 2 or coords.shape[1] != 2 or conn.ndim != 2 or conn.shape[1] != 4:
        fail(f"{a.snapshot}: not a 2D quad snapshot")
    if coords[:, 1].min() < -1e-12 * max(1.0, np.abs(coords).max()):
        fail(f"{a.snapshot}: nodes below y = 0: not an rz (r-z half plane) snapshot")
    n, z = coords.shape[0], conn.shape[0]
    xyz, hexes, th = revolve(coords, conn, a.segments, a.angle)
    t = float(src["time"][0]) if "time" in src else 0.0
    zone_fields = [k for k in src.keys() if isinstance(src[k], h5py.Dataset) and src[k].shape == (z,)
                   and src[k].dtype.kind in "fi"]
    # written under a fresh temporary name beside the output, then renamed: nothing else is touched
    fd, tmp = tempfile.mkstemp(prefix=".revolve_", suffix=".h5", dir=os.path.dirname(os.path.abspath(h5)))
    os.close(fd)
    with h5py.File(tmp, "w") as out:
        out["coordinates"] = xyz
        out["connectivity"] = hexes
        for k in zone_fields:
            out[k] = np.tile(src[k][:], a.segments)
        if "velocity" in src or ("node_u" in src and "node_v" in src):
            if "velocity" in src:  # the snapshot's vector (u, v, 0)
                u, v = src["velocity"][:, 0], src["velocity"][:, 1]
            else:
                u, v = src["node_u"][:], src["node_v"][:]
            vel = np.empty((a.segments + 1, n, 3))
            vel[:, :, 0] = u[None, :]
            vel[:, :, 1] = v[None, :] * np.cos(th)[:, None]
            vel[:, :, 2] = v[None, :] * np.sin(th)[:, None]
            out["velocity"] = vel.reshape(-1, 3)
    os.chmod(tmp, 0o644)
    os.replace(tmp, h5)
    base = os.path.basename(h5)
    nn, nz = xyz.shape[0], hexes.shape[0]
    lines = ['<?xml version="1.0" ?>', '<Xdmf Version="3.0">', " <Domain>",
             f'  <Grid Name="revolved" GridType="Uniform">', f'   <Time Value="{t:.17g}"/>',
             f'   <Topology TopologyType="Hexahedron" NumberOfElements="{nz}">',
             f'    <DataItem Dimensions="{nz} 8" NumberType="Int" Precision="8" Format="HDF">{base}:/connectivity</DataItem>',
             "   </Topology>", '   <Geometry GeometryType="XYZ">',
             f'    <DataItem Dimensions="{nn} 3" NumberType="Float" Precision="8" Format="HDF">{base}:/coordinates</DataItem>',
             "   </Geometry>"]
    for k in zone_fields:
        lines += [f'   <Attribute Name="{k}" AttributeType="Scalar" Center="Cell">',
                  f'    <DataItem Dimensions="{nz}" NumberType="{"Int" if np.issubdtype(src[k].dtype, np.integer) else "Float"}" '
                  f'Precision="{src[k].dtype.itemsize}" Format="HDF">{base}:/{k}</DataItem>', "   </Attribute>"]
    if "velocity" in src or "node_u" in src:
        lines += ['   <Attribute Name="velocity" AttributeType="Vector" Center="Node">',
                  f'    <DataItem Dimensions="{nn} 3" NumberType="Float" Precision="8" Format="HDF">{base}:/velocity</DataItem>',
                  "   </Attribute>"]
    lines += ["  </Grid>", " </Domain>", "</Xdmf>"]
    fd, tmp = tempfile.mkstemp(prefix=".revolve_", suffix=".xdmf", dir=os.path.dirname(os.path.abspath(xdmf)))
    with os.fdopen(fd, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.chmod(tmp, 0o644)
    os.replace(tmp, xdmf)
    print(f"crush revolve: {z} zones x {a.segments} steps over {a.angle:g} deg -> {nz} hexahedra: {xdmf}")
    return 0


if __name__ == "__main__":
    from crush_tools.common import run_main
    run_main("crush revolve", main)
