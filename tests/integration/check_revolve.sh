#!/usr/bin/env bash
# tools/crush_tools/revolve.py: an rz snapshot swept about the axis into hexahedra for ParaView (the rz
# revolved view). Checked on spherical Noh's first snapshot: every node keeps its axial position and
# radius at each step's angle, each zone becomes one hexahedron per step between the same nodes at
# two adjacent angles, zone fields repeat, the velocity's radial part keeps its size; an existing
# output is never replaced without --force (exit 2).
set -uo pipefail
exe=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
OMP_NUM_THREADS=1 "$exe" run "$src/inputs/verification/noh_spherical.yaml" --out "$work/run" --quiet \
 --set time.end=0.1 --set "output.snapshot_times=[0.1]" >/dev/null || { echo "FAIL run"; exit 1; }
snap=$(ls "$work"/run/snap_*.h5 | tail -1)
"$src/tools/crush-tool" revolve "$snap" --out "$work/rev.xdmf" --segments 8 --angle 360 || { echo "FAIL revolve"; exit 1; }
/usr/bin/python3 - "$snap" "$work/rev.h5" "$work/rev.xdmf" <<'PY' || exit 1
import sys, numpy as np, h5py
s, r = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
X, C = s["coordinates"][:], s["connectivity"][:]
Y, H = r["coordinates"][:], r["connectivity"][:]
n, z, S = X.shape[0], C.shape[0], 8
ok = True
def check(c, m):
    global ok
    print(("ok   " if c else "FAIL ") + m); ok = ok and c
check(Y.shape == (n * (S + 1), 3) and H.shape == (z * S, 8), f"{z} zones x {S} steps: {H.shape[0]} hexahedra, {Y.shape[0]} nodes")
th = np.radians(360.0) * np.arange(S + 1) / S
Yk = Y.reshape(S + 1, n, 3)
check(np.allclose(Yk[:,:, 0], X[None,:, 0], rtol=0, atol=1e-15), "axial coordinate kept at every step")
check(np.allclose(np.hypot(Yk[:,:, 1], Yk[:,:, 2]), X[None,:, 1], rtol=1e-14, atol=1e-15), "radius kept at every step")
on = X[:, 1] > 1e-9
ang = np.arctan2(Yk[1:S // 2, on, 2], Yk[1:S // 2, on, 1])
check(np.allclose(ang, th[1:S // 2, None], atol=1e-12), "each step at its angle")
Hk = H.reshape(S, z, 8)
k = np.arange(S)[:, None, None]
check(np.array_equal(Hk[:,:,:4], C[None] + k * n) and np.array_equal(Hk[:,:, 4:], C[None] + (k + 1) * n),
      "each hexahedron: the zone's nodes at two adjacent angles")
check(np.array_equal(r["rho"][:], np.tile(s["rho"][:], S)), "zone fields repeated per step")
V = r["velocity"][:].reshape(S + 1, n, 3)
check(np.allclose(np.hypot(V[:,:, 1], V[:,:, 2]), np.abs(s["velocity"][:, 1])[None,:], rtol=1e-14, atol=1e-300)
      and np.array_equal(V[:,:, 0], np.broadcast_to(s["velocity"][:, 0], (S + 1, n))), "velocity: axial kept, radial turned")
x = open(sys.argv[3]).read()
check('TopologyType="Hexahedron"' in x and 'rev.h5:/coordinates' in x and 'Name="rho"' in x, "XDMF names the hexahedra, coordinates, fields")
sys.exit(0 if ok else 1)
PY
before=$(md5sum "$work/rev.h5")
"$src/tools/crush-tool" revolve "$snap" --out "$work/rev.xdmf" --segments 4 2>"$work/err"; rc=$?
[ $rc -eq 2 ] && grep -q "exists" "$work/err" && [ "$(md5sum "$work/rev.h5")" = "$before" ] \
  && echo "ok   an existing output is kept: exit 2, $(cat "$work/err")" || { echo "FAIL overwrite guard (rc $rc)"; exit 1; }
"$src/tools/crush-tool" revolve "$snap" --out "$work/rev.xdmf" --segments 4 --force >/dev/null \
  && echo "ok  --force replaces it" || { echo "FAIL --force"; exit 1; }
echo ok
