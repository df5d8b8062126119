#!/usr/bin/env bash
# crush: install what is missing, build, and run every test (the README's test command).
# usage: bash ci/test.sh [preset]     preset: openmp (default), debug, serial
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
preset=${1:-openmp}
bash ci/setup.sh "$preset"
export OMP_PROC_BIND=${OMP_PROC_BIND:-false}
cmake --workflow --preset "$preset"
