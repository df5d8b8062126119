#!/usr/bin/python3
"""A run's fields.xdmf must be a temporal collection with strictly increasing times (no state
written twice), and every HDF5 reference in it must be a relative path to an existing dataset of
the stated dimensions and number type (what ParaView needs to open it as a time series). The
velocity is one Vector attribute; region, material and body are integer ids whose names the file
carries; every attribute with units says them; and a field is written only where its model
exists (chi needs a porous material, the deviatoric stresses a strength model)."""
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py

exe, deck, out = sys.argv[1:4]
extra = sys.argv[4:]  # further decks: DECK:with=a,b:without=c,d
subprocess.run([exe, "run", deck, "--out", out, "--quiet", "--set", "output.snapshot_times=[0.25, 0.5, 1.0]"],
               check=True, stdout=subprocess.DEVNULL)


def check(out, want=(), unwanted=()):
    root = ET.parse(os.path.join(out, "fields.xdmf")).getroot()
    coll = root.find("Domain/Grid")
    assert coll.get("GridType") == "Collection" and coll.get("CollectionType") == "Temporal"
    times, names = [], None
    for grid in coll.findall("Grid"):
        times.append(float(grid.find("Time").get("Value")))
        for item in grid.iter("DataItem"):
            fname, dset = item.text.strip().split(":")
            assert not os.path.isabs(fname) and "/" not in fname, f"non-relative path {fname}"
            with h5py.File(os.path.join(out, fname), "r") as f:
                shape = tuple(int(d) for d in item.get("Dimensions").split())
                assert f[dset].shape == shape, (fname, dset, f[dset].shape, shape)
                kind = f[dset].dtype.kind
                assert (item.get("NumberType") == "Int") == (kind == "i"), (dset, item.get("NumberType"), kind)
        attrs = {a.get("Name"): a for a in grid.findall("Attribute")}
        names = set(attrs)
        v = attrs["velocity"]
        assert v.get("AttributeType") == "Vector" and v.get("Center") == "Node"
        assert "node_u" not in attrs and "node_v" not in attrs, "the velocity is one vector, not two scalars"
        for a in ("region", "material", "body"):
            assert attrs[a].find("DataItem").get("NumberType") == "Int", a
        for a in ("region", "material"):
            info = {i.get("Name"): i.get("Value") for i in attrs[a].findall("Information")}
            assert info.get("names", "").startswith("0 "), (a, info)
        for a in ("p", "rho", "velocity", "sigma_xx"):
            info = {i.get("Name"): i.get("Value") for i in attrs[a].findall("Information")}
            assert info.get("units"), f"{a} has no units"
        for w in want:
            assert w in names, f"{out}: {w} missing"
        for u in unwanted:
            assert u not in names, f"{out}: {u} written where its model does not exist"
    assert len(times) >= 2 and all(b > a for a, b in zip(times, times[1:])), f"times not strictly increasing: {times}"
    s = json.load(open(os.path.join(out, "summary.json")))
    assert s["regions"] and s["regions"][0]["id"] == 0 and s["regions"][0]["name"], s.get("regions")
    assert s["materials"] and s["materials"][0]["name"], s.get("materials")
    return times


times = check(out, unwanted=("chi", "chi_lag", "s_xx", "eps_p"))  # sedov: an ideal gas, no strength
assert times[-1] == 1.0 and times.count(1.0) == 1, times  # the end is also a snapshot time: once
for i, spec in enumerate(extra):
    d, *rest = spec.split(":")
    opts = dict(r.split("=") for r in rest)
    o = f"{out}_{i}"
    subprocess.run([exe, "run", d, "--out", o, "--quiet", "--set", "time.end=0.5", "--set", "output.snapshot_times=[0.25]"],
                   check=True, stdout=subprocess.DEVNULL)
    check(o, [w for w in opts.get("with", "").split(",") if w], [w for w in opts.get("without", "").split(",") if w])
print(f"fields.xdmf ok: {len(times)} snapshots at t = {times}")
