#!/usr/bin/env bash
# crush: the CUDA toolchain for compiling every kernel for Kokkos' CUDA backend (no GPU needed).
#  - Debian 12's CUDA 11.8 (non-free: nvidia-cuda-toolkit) and g++-11 (CUDA 11.8's newest host
#    compiler), through a private apt source list, so the machine's own lists stay untouched;
#  - Kokkos 3.4.01 with CUDA (Ampere 80, lambdas) + Serial into .deps/kokkos-cuda.
# Traps (checked): /usr/local/cuda may hold a CUDA 13 that is too new for Kokkos 3.4, so /usr/bin
# goes first on PATH; nvcc_wrapper must be told to use g++-11.
# Exit status 3 means the toolkit cannot be installed here (the caller decides what that means).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
DEPS=${CRUSH_DEPS:-$here/.deps}
PREFIX=$DEPS/kokkos-cuda
log() { printf '[crush setup-cuda] %s\n' "$*" >&2; }
export PATH=/usr/bin:$PATH
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"

if ! dpkg-query -W -f='${Status}' nvidia-cuda-toolkit 2>/dev/null | grep -q "install ok installed" \
   || ! command -v g++-11 >/dev/null; then
  src=$DEPS/apt-nonfree
  mkdir -p "$src/sources" "$src/lists/partial"
  awk 'BEGIN{RS="";ORS="\n\n"} NR==1{print; exit}' /etc/apt/sources.list.d/debian.sources \
    | sed -e 's/^Types:.*/Types: deb/' -e 's/^Suites:.*/Suites: bookworm/' \
          -e 's/^Components:.*/Components: main contrib non-free/' > "$src/sources/crush-nonfree.sources"
  opts=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$src/sources" -o Dir::State::Lists="$src/lists")
  log "installing Debian's CUDA 11.8 toolkit and g++-11 (about 1.6 GB, a few minutes)"
  $SUDO apt-get "${opts[@]}" update -qq || { log "cannot reach Debian's non-free archive"; exit 3; }
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get "${opts[@]}" install -y -qq --no-install-recommends \
    nvidia-cuda-toolkit g++-11 >/dev/null || { log "cannot install nvidia-cuda-toolkit"; exit 3; }
fi
nvcc --version | tail -1 >&2

if [ ! -f "$PREFIX/lib/cmake/Kokkos/KokkosConfig.cmake" ]; then
  bash "$here/ci/setup.sh" openmp >/dev/null   # fetches the Kokkos source into .deps/src
  ksrc=$DEPS/src/kokkos
  b=$DEPS/build/kokkos-cuda
  rm -rf "$b"; mkdir -p "$b"
  log "building Kokkos 3.4.01 with CUDA (Ampere 80) into $PREFIX"
  NVCC_WRAPPER_DEFAULT_COMPILER=g++-11 cmake -S "$ksrc" -B "$b" -DCMAKE_INSTALL_PREFIX="$PREFIX" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_STANDARD=17 -DCMAKE_CXX_COMPILER="$ksrc/bin/nvcc_wrapper" \
    -DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ENABLE_SERIAL=ON \
    -DKokkos_ARCH_AMPERE80=ON >"$b.log" 2>&1 || { tail -30 "$b.log"; exit 1; }
  NVCC_WRAPPER_DEFAULT_COMPILER=g++-11 cmake --build "$b" -j"$(nproc)" >>"$b.log" 2>&1 \
    && cmake --install "$b" >>"$b.log" 2>&1 || { tail -30 "$b.log"; exit 1; }
  rm -rf "$b"
fi
log "ready: Kokkos (CUDA) in $PREFIX"
