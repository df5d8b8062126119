#!/usr/bin/env bash
# crush: install what is missing, build, and extract continuum parameters from the mesoscale case
#: the mesoscale deck (seed 1) to 9.5 us with a snapshot every 0.1 us from 2.4 us
# (~90 s on 2 cores; kept in runs/extract_meso), then `crush extract` against the ensemble of
# packings of inputs/sweeps/meso_porosity.yaml's 0.27 point when those runs exist (else seed 1 alone).
# usage: bash ci/extract.sh [--out DIR]   (default DIR: runs/extract)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=runs/extract
[ "${1:-}" = "--out" ] && out=$2
bash ci/setup.sh openmp
cmake --preset openmp >/dev/null
cmake --build --preset openmp --target crush
meso=runs/extract_meso
if [ ! -f "$meso/summary.json" ] || [ "$(ls "$meso"/snap_*.h5 2>/dev/null | wc -l)" -lt 40 ]; then
  times=$(/usr/bin/python3 -c "print('[' + ','.join(f'{2.4 + 0.1 * i:.1f}' for i in range(72)) + ']')")
  ./build/openmp/crush run inputs/sugar_mesoscale.yaml --out "$meso" --set "output.snapshot_times=$times" --set time.end=9.5
fi
ens=()
for s in 1 2 3; do
  d=runs/sweeps/meso_porosity/runs/porosity_01_seed$s
  [ -f "$d/gauges.csv" ] && ens+=("$d")
done
[ ${#ens[@]} -gt 0 ] || echo "crush: no ensemble runs (crush sweep inputs/sweeps/meso_porosity.yaml makes them): seed 1 alone"
./build/openmp/crush extract "$meso" --out "$out" ${ens[@]+--ensemble "${ens[@]}"}
