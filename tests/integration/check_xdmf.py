#!/usr/bin/python3
"""A run's fields.xdmf must be a temporal collection with one Time per snapshot, and every HDF5
reference in it must be a relative path to an existing dataset of the stated dimensions
(what ParaView needs to open it as a time series)."""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py

exe, deck, out = sys.argv[1:4]
subprocess.run([exe, "run", deck, "--out", out, "--quiet"], check=True, stdout=subprocess.DEVNULL)
root = ET.parse(os.path.join(out, "fields.xdmf")).getroot()
coll = root.find("Domain/Grid")
assert coll.get("GridType") == "Collection" and coll.get("CollectionType") == "Temporal"
times = []
for grid in coll.findall("Grid"):
    times.append(float(grid.find("Time").get("Value")))
    for item in grid.iter("DataItem"):
        fname, dset = item.text.strip().split(":")
        assert not os.path.isabs(fname) and "/" not in fname, f"non-relative path {fname}"
        with h5py.File(os.path.join(out, fname), "r") as f:
            shape = tuple(int(d) for d in item.get("Dimensions").split())
            assert f[dset].shape == shape, (fname, dset, f[dset].shape, shape)
assert times == sorted(times) and len(times) >= 2, times
print(f"fields.xdmf ok: {len(times)} snapshots at t = {times}")
