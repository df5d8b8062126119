#!/usr/bin/env bash
# crush: install what is missing, build, and run the rate-dependent compaction study of the sugar
# continuum case: the sweep over the MK relaxation time (inputs/sweeps/sugar_relaxation.yaml,
# 8 runs, ~40 s on 2 cores), then the transmitted gauges by tau and the table of docs/models.md.
# usage: bash ci/relaxation.sh [--out DIR]   (default DIR: runs/sweeps/sugar_relaxation)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=runs/sweeps/sugar_relaxation
[ "${1:-}" = "--out" ] && out=$2
bash ci/setup.sh openmp
cmake --preset openmp >/dev/null
cmake --build --preset openmp --target crush
./build/openmp/crush sweep inputs/sweeps/sugar_relaxation.yaml --out "$out"
tools/crush-tool plot_relaxation "$out"
