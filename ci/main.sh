#!/usr/bin/env bash
# crush: install what is missing, build, and run the main job -- the sugar continuum case
# (inputs/sugar_continuum.yaml) -- then draw its pictures (gauges.png, pressure maps, x-t diagram).
# usage: bash ci/main.sh [--out DIR] [--set key=value ...]   (default DIR: runs/sugar_continuum)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash ci/setup.sh openmp
cmake --preset openmp >/dev/null
cmake --build --preset openmp --target crush
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
out=runs/sugar_continuum
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
./build/openmp/crush run inputs/sugar_continuum.yaml --out "$out" "${args[@]}"
echo "crush: pictures:"
/usr/bin/python3 drivers/plot_run.py "$out" | sed 's/^/  /'
/usr/bin/python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for g, m in s.get("gauge_metrics", {}).items():
    print(f"crush: {g:12s} arrival {m['arrival_us']:.3f} us, plateau onset {m['onset_us']:.3f} us, "
          f"plateau {m['plateau_m_per_s']:.1f} m/s, early peak {m['peak_excess_m_per_s']:+.1f} m/s")
PY
