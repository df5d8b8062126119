#!/usr/bin/env bash
# crush: install what is missing, build, and run the main job.
# usage: bash ci/main.sh [--out DIR] [--set key=value ...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash ci/setup.sh openmp
cmake --preset openmp >/dev/null
cmake --build --preset openmp
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
deck=inputs/verification/sedov.yaml   # the sugar continuum case replaces this when it lands
exec ./build/openmp/crush run "$deck" --out runs/main "$@"
