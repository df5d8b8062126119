#!/usr/bin/env bash
# crush: compile all of crush (kernels, drivers, tests, benchmarks) for Kokkos' CUDA backend.
# Needs no GPU. Installs the toolchain (ci/setup-cuda.sh) when missing.
# Exit status: 0 compiled; 3 the toolkit cannot be installed here; anything else: compile failed.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
start=$(date +%s)
bash ci/setup-cuda.sh; rc=$?
[ $rc -eq 0 ] || exit $rc
export PATH=/usr/bin:$PATH NVCC_WRAPPER_DEFAULT_COMPILER=g++-11
cmake --preset cuda >/dev/null || exit 1
cmake --build --preset cuda || exit 1
echo "crush: CUDA build of every target compiled in $(( $(date +%s) - start )) s (build/cuda)"
