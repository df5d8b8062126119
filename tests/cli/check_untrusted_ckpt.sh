#!/usr/bin/env bash
# A checkpoint can come from anywhere ("untrusted files"): values crafted into one must be
# refused (exit 2, naming the problem) before they are used -- a dt-cause code used as an index, a
# negative count, a snapshot "name" that is a path out of the run directory, a snapshot of another
# mesh, a flipped bit (every dataset has a checksum) -- and nothing is written outside the run
# directory; a truncated newest checkpoint is passed over for the one before it.
set -uo pipefail
exe=$1; src=$2; work=$3
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
rm -rf "$work"; mkdir -p "$work"
fail=0
"$exe" run "$src/inputs/verification/sod.yaml" --out "$work/run" --quiet --set checkpoint.every_cycles=50 \
 --set "output.snapshot_times=[0.05,0.1]" >/dev/null 2>&1 || { echo "FAIL base run"; exit 1; }
ck=$(ls "$work/run/checkpoints/" | sort | tail -1)
craft() {  # name, python statement on h5py File f, expected message[, "resum": recompute the checksums
          # as someone who knows the format would, so that the value checks themselves are tested]
  cp "$work/run/checkpoints/$ck" "$work/$1.h5"
  /usr/bin/python3 - "$work/$1.h5" "$2" "${4:-}" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r+")
def fnv(b):
    h = 1469598103934665603
    for x in b:
        h = ((h ^ x) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h
def resum():
    lines = bytes(f["checksums"][()].astype(np.uint8)).decode().splitlines()
    out = []
    for ln in lines:
        name, code, _ = ln.rsplit(" ", 2)
        dt = {"d": np.float64, "i": np.int32, "l": np.int64, "c": np.int8}[code]
        out.append(f"{name} {code} {fnv(np.ascontiguousarray(f[name][()], dtype=dt).tobytes()):016x}")
    text = ("\n".join(out) + "\n").encode()
    del f["checksums"]
    f.create_dataset("checksums", data=np.frombuffer(text, dtype=np.int8))
def put(name, value, dtype=None):
    v = np.asarray(value, dtype=dtype if dtype else f[name].dtype)
    del f[name]
    f.create_dataset(name, data=v)
def text(name, s):
    put(name, np.frombuffer(s.encode(), dtype=np.int8))
exec(sys.argv[2])
if sys.argv[3] == "resum":
    resum()
f.close()
PY
  "$exe" run --restart "$work/$1.h5" --out "$work/out_$1" --quiet >/dev/null 2>"$work/$1.err"; rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$3" "$work/$1.err" && [ ! -e "$work/out_$1" ]; then
    echo "ok   $1: exit 2, $(grep -o -- "$3.*" "$work/$1.err" | head -1 | cut -c1-90)"
  else
    echo "FAIL $1: exit $rc: $(cat "$work/$1.err")"; fail=1
  fi
}
craft dt_cause_out_of_range 'put("run/cand_cause", [999])' "is not a dt cause" resum
craft dt_cause_negative 'put("run/cand_cause", [-3])' "is not a dt cause" resum
craft too_many_dt_causes 'put("run/limit_count", [1] * 40)' "dt causes, this run knows" resum
craft negative_count 'put("run/limit_count", [1, -5, 0, 0, 0, 0])' "negative count" resum
craft snapshot_path_escape 'text("snapshots/files", "../../escape.h5\nsnap_00001.h5\n")' "is not a snapshot file name" resum
craft snapshot_other_mesh 'put("snapshots/nz", [7, 7])' "of another mesh" resum
craft time_not_finite 'put("run/t", [float("nan")])' "is not a time" resum
craft velocity_not_finite 'v = f["nodes/u"][()]; v[3] = float("inf"); put("nodes/u", v)' "'nodes/u' holds a value that is not finite" resum
craft density_negative 'v = f["zones/rho"][()]; v[5] = -v[5]; put("zones/rho", v)' "'zones/rho' holds a value that is not positive" resum
craft zone_mass_altered 'v = f["zones/mass"][()]; v[2] = 2 * v[2]; put("zones/mass", v)' "'zones/mass' differs from the mesh the deck builds" resum
craft gauge_history_not_finite 'v = f["gauges/u"][()]; v.flat[1] = float("nan"); put("gauges/u", v)' "gauges/u or gauges/v holds a value that is not finite" resum
craft segment_huge 'put("run/segment", [2**40])' "is not a segment count" resum
craft flipped_value 'v = f["nodes/x"][()]; v[7] = v[7] * (1 + 2**-40); f["nodes/x"][...] = v' "fails its checksum"
craft checksum_list_removed 'del f["checksums"]' "has no checksums"
# a truncated newest checkpoint: --restart DIR falls back to the one before, says so, and completes
# bit-identically
mkdir -p "$work/trunc"; cp -r "$work/run/." "$work/trunc/"
newest=$(ls "$work/trunc/checkpoints/" | sort | tail -1)
head -c 3000 "$work/run/checkpoints/$newest" > "$work/trunc/checkpoints/$newest"
"$exe" run --restart "$work/trunc" --quiet >/dev/null 2>"$work/trunc.err"; rc=$?
if [ $rc -eq 0 ] && grep -q "falling back" "$work/trunc.err" && cmp -s "$work/run/gauges.csv" "$work/trunc/gauges.csv"; then
  echo "ok   truncated newest checkpoint: fell back to the previous one, completed bit-identically"
else
  echo "FAIL truncated checkpoint: exit $rc: $(cat "$work/trunc.err")"; fail=1
fi
[ ! -e "$work/../escape.h5" ] && [ ! -e "$work/escape.h5" ] || { echo "FAIL a file was written outside"; fail=1; }
exit $fail
