#!/usr/bin/env bash
# The sugar continuum case in its cylindrical cell (inputs/sugar_continuum_rz.yaml, rz) beside the
# planar strip at the same zone size along x, and the comparison picture (docs/models.md "RZ geometry").
# usage: bash ci/rz_cell.sh [OUT_DIR]   (default: runs/rz_cell; ~50 s on 2 threads)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$here/runs/rz_cell}
cd "$here"
bash ci/setup.sh openmp
cmake --preset openmp >/dev/null
cmake --build --preset openmp --target crush
exe=$here/build/openmp/crush
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
mkdir -p "$out"
"$exe" run "$here/inputs/sugar_continuum_rz.yaml" --out "$out/cell"
"$exe" run "$here/inputs/sugar_continuum.yaml" --out "$out/strip" --quiet \
  --set mesh.blocks.height=0.01 --set mesh.blocks.stack.flyer.nx=150 --set mesh.blocks.stack.face.nx=50 \
  --set mesh.blocks.stack.sugar.nx=40 --set mesh.blocks.stack.backing.nx=100
"$here/tools/crush-tool" plot_rz_cell "$out/cell" "$out/strip" "$out/rz_cell_gauges.png" "$out/rz_cell.json"
echo "crush: $out/rz_cell_gauges.png, $out/rz_cell.json"
