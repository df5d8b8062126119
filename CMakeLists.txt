cmake_minimum_required(VERSION 3.20)
project(crush VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CRUSH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CRUSH_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
# Compile for this machine's CPU (AVX2/AVX-512, ...) and let sqrt be one instruction
# (-fno-math-errno: crush never reads errno). Not -ffast-math: the NaN checks must hold.
# -ffp-contract=off (and nvcc's --fmad=false): no a*b+c is fused into an FMA, so the host SIMD
# packs, the scalar code and the GPU do the same roundings. GCC fuses by default with
# -march=native, and the sugar case turns such round-off into 1e-3 relative gauge differences.
option(CRUSH_NATIVE "Compile for the build machine's CPU (-march=native)" ON)

# ---- dependencies: every one is installed by ci/setup.sh ----
macro(crush_require pkg)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "crush: dependency '${pkg}' not found. Run `bash ci/setup.sh` "
                        "(installs Debian packages and builds Kokkos into .deps/), then configure "
                        "with a preset: `cmake --preset openmp`.")
  endif()
endmacro()

# Kokkos comes from the prefix ci/setup.sh builds (the presets choose which one)
set(CRUSH_KOKKOS_PREFIX "${CMAKE_CURRENT_SOURCE_DIR}/.deps/kokkos-openmp" CACHE PATH "Kokkos install prefix")
list(PREPEND CMAKE_PREFIX_PATH "${CRUSH_KOKKOS_PREFIX}")
crush_require(Kokkos)
message(STATUS "crush: Kokkos ${Kokkos_VERSION} from ${Kokkos_DIR}, devices: ${Kokkos_DEVICES}")
crush_require(Eigen3 3.3 NO_MODULE)
crush_require(yaml-cpp)
crush_require(nlohmann_json 3)
crush_require(box2d)  # the grain packing's rigid-body engine (drivers/setup/packing.cpp)
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 COMPONENTS C QUIET)
if(NOT HDF5_FOUND)
  message(FATAL_ERROR "crush: dependency 'HDF5' (C API) not found. Run `bash ci/setup.sh`.")
endif()

# provenance: the git hash goes into every summary.json
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE CRUSH_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CRUSH_GIT_HASH)
  set(CRUSH_GIT_HASH "unknown")
endif()

if(CMAKE_CXX_COMPILER MATCHES "nvcc_wrapper")
  set(CRUSH_NATIVE OFF)  # the GPU build: host flags are nvcc_wrapper's business
  add_compile_options(--fmad=false)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-fno-math-errno -ffp-contract=off)
  if(CRUSH_NATIVE)
    # 512-bit moves too where the CPU has them: GCC's Intel tunings prefer 256-bit, and then
    # copies whole AVX-512 packs (structs of them, spills) in 32-byte halves that read back through
    # a store-forwarding stall (docs/performance.md, the Intel Xeon class). No effect on the arithmetic's bits.
    add_compile_options(-march=native -mprefer-vector-width=512)
  endif()
  # GCC 12's SLP vectoriser still fuses alternating a*b - c / a*b + c (the Jaumann rotation's
  # pattern) into vfmaddsub despite -ffp-contract=off; the host SIMD packs are explicit vector
  # types and do not need it. The FmaFreeBinaries test checks the result.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CXX_COMPILER MATCHES "nvcc_wrapper")
    add_compile_options(-fno-tree-slp-vectorize)
  endif()
endif()

# ---- kernels: device code, no I/O ----
add_library(crush_kernels STATIC
  kernels/mesh/mesh.cpp
  kernels/mesh/surface.cpp
  kernels/hydro/setup.cpp
  kernels/hydro/dt_vote.cpp
  kernels/boundary/boundary_work.cpp
  kernels/contact/contact_search.cpp
  kernels/contact/contact.cpp
  kernels/contact/contact_enforce.cpp
  kernels/contact/contact_rebound.cpp
  kernels/contact/contact_penalty.cpp
  kernels/hydro/edge_limiter.cpp
  kernels/boundary/pressure_boundary.cpp
  kernels/hydro/zone_forces.cpp
  kernels/hydro/node_update.cpp
  kernels/hydro/zone_update.cpp
  kernels/hydro/integrator.cpp)
target_include_directories(crush_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/kernels)
target_link_libraries(crush_kernels PUBLIC Kokkos::kokkos)
target_compile_options(crush_kernels PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wall -Wextra>)

# ---- drivers: decks, problem setup, output ----
add_library(crush_drivers STATIC
  drivers/deck/deck.cpp
  drivers/deck/schema.cpp
  drivers/setup/mesh_gen.cpp
  drivers/setup/assembler.cpp
  drivers/setup/packing.cpp
  drivers/setup/problem.cpp
  drivers/setup/mesh_deck.cpp
  drivers/setup/overlap.cpp
  drivers/setup/partition.cpp
  drivers/setup/probes.cpp
  drivers/io/output.cpp
  drivers/io/histories.cpp
  drivers/io/metrics.cpp
  drivers/run/run.cpp
  drivers/run/tracer_recorder.cpp
  drivers/run/core_load.cpp
  drivers/run/failure.cpp
  drivers/run/signals.cpp
  drivers/run/summary.cpp
  drivers/run/run_dir.cpp
  drivers/run/domain.cpp
  drivers/mpi/comm.cpp
  drivers/io/h5io.cpp
  drivers/io/checkpoint.cpp)
target_include_directories(crush_drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/drivers)
target_link_libraries(crush_drivers PUBLIC crush_kernels yaml-cpp Eigen3::Eigen nlohmann_json::nlohmann_json box2d::box2d ${HDF5_C_LIBRARIES})
target_include_directories(crush_drivers PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(crush_drivers PUBLIC CRUSH_GIT_HASH="${CRUSH_GIT_HASH}"
                           CRUSH_VERSION="${PROJECT_VERSION}")
# Runs over several processes (MPI ranks; drivers/run/domain.hpp): OpenMPI from Debian. AUTO takes
# it where it is installed; the one-process run is the same with or without it (crush touches MPI
# only when mpirun or srun started it with more than one process).
set(CRUSH_MPI "AUTO" CACHE STRING "build the runs over MPI ranks: ON, OFF or AUTO (where MPI is found)")
if(NOT CRUSH_MPI STREQUAL "OFF")
  if(CRUSH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  if(MPI_CXX_FOUND)
    target_link_libraries(crush_drivers PUBLIC MPI::MPI_CXX)
    target_compile_definitions(crush_drivers PUBLIC CRUSH_HAVE_MPI=1)
    message(STATUS "crush: runs over MPI ranks on (MPI ${MPI_CXX_VERSION}, ${MPIEXEC_EXECUTABLE})")
  else()
    message(STATUS "crush: MPI not found: runs are one process (install libopenmpi-dev for mpirun)")
  endif()
endif()

add_executable(crush drivers/cli/main.cpp drivers/cli/tools.cpp)
target_link_libraries(crush PRIVATE crush_drivers)
# The Python tools: an installed crush finds them in <prefix>/share/crush/tools, a build-tree one
# in the source tree (drivers/cli/tools.cpp).
target_compile_definitions(crush PRIVATE CRUSH_SOURCE_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tools")

# `cmake --install build/openmp --prefix PREFIX`: PREFIX/bin/crush runs without the source tree
# (sweep, calibrate, extract and the pictures through PREFIX/share/crush/tools; the shipped decks,
# sweep and calibration specs in PREFIX/share/crush/inputs).
include(GNUInstallDirs)
install(TARGETS crush RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY tools/crush_tools DESTINATION ${CMAKE_INSTALL_DATADIR}/crush/tools
        PATTERN "__pycache__" EXCLUDE)
install(PROGRAMS tools/crush-tool DESTINATION ${CMAKE_INSTALL_DATADIR}/crush/tools)
install(DIRECTORY inputs DESTINATION ${CMAKE_INSTALL_DATADIR}/crush)

# The checkpoint fuzzer (ci/fuzz_checkpoint.sh configures a clang build with this on, the
# sanitizers and libFuzzer's coverage in CMAKE_CXX_FLAGS); a replayer of its inputs for ctest is
# built by tests/CMakeLists.txt in every build.
option(CRUSH_FUZZ "Build the libFuzzer checkpoint target (clang, -fsanitize=fuzzer-no-link in the flags)" OFF)
if(CRUSH_FUZZ)
  add_executable(fuzz_checkpoint tests/fuzz/fuzz_checkpoint.cpp)
  target_link_libraries(fuzz_checkpoint PRIVATE crush_drivers)
  target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
endif()

if(CRUSH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRUSH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
