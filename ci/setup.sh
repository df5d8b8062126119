#!/usr/bin/env bash
# crush: install everything crush needs on a fresh Debian 12 machine. Idempotent: a second run costs seconds.
# usage: bash ci/setup.sh [openmp] [debug] [serial] [clang-serial]   (default: openmp)
#  - Debian packages (compilers, clang for the fuzzer, Eigen, HDF5, yaml-cpp, GoogleTest, Google Benchmark, python plotting)
#  - Kokkos 3.4.01 with OpenMP+Serial backends, built from Debian's trilinos source package
#    into a cached prefix (default: <repo>/.deps/kokkos-openmp, ignored by git).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
DEPS=${CRUSH_DEPS:-$here/.deps}
KOKKOS_PREFIX=${KOKKOS_PREFIX:-$DEPS/kokkos-openmp}
mkdir -p "$DEPS"
log() { printf '[crush setup] %s\n' "$*" >&2; }

SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
pkgs=(build-essential cmake ninja-build pkg-config git
      libeigen3-dev libhdf5-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libbox2d-dev
      python3 python3-numpy python3-scipy python3-matplotlib python3-h5py python3-yaml
      clang libclang-rt-14-dev    # clang + its runtimes: the deck fuzzer (libFuzzer, ASan, UBSan) runs in every test run
      slurm-wlm munge             # a single-node Slurm for the tests of --scheduler slurm (ci/slurm-local.sh)
      libopenmpi-dev openmpi-bin) # runs over MPI ranks (CMake's CRUSH_MPI=AUTO takes it; the tests run mpirun -np 1-4)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# ---- Kokkos 3.4.01 (OpenMP + Serial) from Debian's trilinos 13.2.0-4 source package ----
get_kokkos_source() {   # prints the path of an unpacked packages/kokkos tree
  local src=$DEPS/src
  if [ -f "$src/kokkos/CMakeLists.txt" ]; then echo "$src/kokkos"; return; fi
  mkdir -p "$src/apt/sources" "$src/apt/lists/partial" "$src/dl"
  # repeat the first entry of the machine's debian.sources, as deb-src for bookworm
  awk 'BEGIN{RS="";ORS="\n\n"} NR==1{print; exit}' /etc/apt/sources.list.d/debian.sources \
    | sed -e 's/^Types:.*/Types: deb-src/' -e 's/^Suites:.*/Suites: bookworm/' > "$src/apt/sources/crush-src.sources"
  local opts=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$src/apt/sources" -o Dir::State::Lists="$src/apt/lists")
  log "fetching trilinos 13.2.0-4 source (Kokkos 3.4.01 lives in it)"
  $SUDO apt-get "${opts[@]}" update -qq
  (cd "$src/dl" && apt-get "${opts[@]}" source --download-only trilinos=13.2.0-4 >/dev/null)
  local tarball; tarball=$(ls "$src"/dl/trilinos_13.2.0.orig.tar.* | head -1)
  mkdir -p "$src/untar"
  tar -xf "$tarball" -C "$src/untar" --wildcards '*/packages/kokkos/*'
  mv "$(dirname "$(find "$src/untar" -maxdepth 3 -type d -path '*/packages/kokkos' | head -1)")/kokkos" "$src/kokkos"
  rm -rf "$src/untar" "$src/dl"
  echo "$src/kokkos"
}

build_kokkos() {  # build_kokkos PREFIX extra-cmake-args...
  local prefix=$1; shift
  if [ -f "$prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ] || [ -f "$prefix/lib64/cmake/Kokkos/KokkosConfig.cmake" ]; then
    return 0
  fi
  local ksrc; ksrc=$(get_kokkos_source)
  local bdir=$DEPS/build/$(basename "$prefix")
  rm -rf "$bdir"; mkdir -p "$bdir"
  log "building Kokkos into $prefix ($*)"
  cmake -S "$ksrc" -B "$bdir" -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_CXX_STANDARD=17 -DKokkos_ENABLE_SERIAL=ON "$@" >"$bdir.log" 2>&1 \
    || { tail -30 "$bdir.log"; exit 1; }
  cmake --build "$bdir" -j"$(nproc)" >>"$bdir.log" 2>&1 && cmake --install "$bdir" >>"$bdir.log" 2>&1 \
    || { tail -30 "$bdir.log"; exit 1; }
  rm -rf "$bdir"
}

# which Kokkos builds: arguments (openmp debug serial), default openmp
variants=("$@"); [ ${#variants[@]} -gt 0 ] || variants=(openmp)
for v in "${variants[@]}"; do
  case "$v" in
    openmp) build_kokkos "$KOKKOS_PREFIX" -DKokkos_ENABLE_OPENMP=ON ;;
    debug)  build_kokkos "$DEPS/kokkos-openmp-debug" -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_DEBUG=ON \
                         -DKokkos_ENABLE_DEBUG_BOUNDS_CHECK=ON -DCMAKE_BUILD_TYPE=Debug ;;
    serial) build_kokkos "$DEPS/kokkos-serial" ;;
    # the checkpoint fuzzer (ci/fuzz_checkpoint.sh): Serial only, compiled by the fuzzer's clang
    clang-serial) build_kokkos "$DEPS/kokkos-serial-clang" -DCMAKE_CXX_COMPILER=clang++ ;;
    *) log "unknown variant '$v' (openmp, debug, serial, clang-serial)"; exit 2 ;;
  esac
  log "ready: Kokkos ($v)"
done
