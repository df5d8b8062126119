#!/usr/bin/env bash
# crush check --ranks N --picture FILE: the partition drawn, every rank's zones in a colour of their
# own (3 ranks: 3 colours of the rank palette, each on over 5% of the picture); an existing file is
# never overwritten (exit 2, the file as it was); --picture without --ranks is exit 2.
set -uo pipefail
exe=$1; src=$2; work=$3; py=${4:-/usr/bin/python3}
rm -rf "$work"; mkdir -p "$work"
fail=0
bad() { echo "FAIL $*"; fail=1; }
deck=$src/inputs/verification/contact_grains.yaml
"$exe" check "$deck" --ranks 3 --picture "$work/p.png" > "$work/out.txt" 2>&1 || bad "check --picture: exit $?"
grep -q "the partition drawn in $work/p.png" "$work/out.txt" || bad "check --picture: not said ($(tail -2 "$work/out.txt"))"
"$py" - "$work/p.png" <<'PY' || bad "the picture does not show 3 ranks"
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
cmap = matplotlib.colormaps["tab10"].resampled(3) if hasattr(matplotlib, "colormaps") else matplotlib.cm.get_cmap("tab10", 3)
palette = [tuple(int(round(255 * c)) for c in cmap(i)[:3]) for i in range(3)]
import numpy as np
im = (255 * plt.imread(sys.argv[1])[:, :, :3]).round().astype(int).reshape(-1, 3)
share = [float(np.mean(np.abs(im - np.array(c)).max(axis=1) <= 6)) for c in palette]
print("rank colour shares of the picture:", [round(s, 4) for s in share])
sys.exit(0 if min(share) > 0.05 else 1)  # (the colour bar alone is ~2% a rank)
PY
before=$(md5sum "$work/p.png")
"$exe" check "$deck" --ranks 3 --picture "$work/p.png" > "$work/again.txt" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "exists" "$work/again.txt" && [ "$(md5sum "$work/p.png")" = "$before" ] \
  || bad "an existing picture: exit $rc, $(head -1 "$work/again.txt")"
"$exe" check "$deck" --picture "$work/q.png" > "$work/noranks.txt" 2>&1; rc=$?
[ $rc -eq 2 ] && [ ! -e "$work/q.png" ] || bad "--picture without --ranks: exit $rc"
[ $fail -eq 0 ] && echo "ok: the partition picture" || exit 1
