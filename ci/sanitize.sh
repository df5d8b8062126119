#!/usr/bin/env bash
# crush: build with AddressSanitizer + UndefinedBehaviorSanitizer and run the whole test suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash ci/setup.sh openmp
cmake --workflow --preset asan
