find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "crush: GoogleTest not found. Run `bash ci/setup.sh`.")
endif()
include(GoogleTest)

# The Python the script tests run with: the python3 on PATH if it has numpy, yaml, matplotlib
# and h5py (what the tools need), else Debian's /usr/bin/python3 (ci/setup.sh provisions it).
set(CRUSH_TEST_PYTHON /usr/bin/python3)
find_program(CRUSH_PATH_PYTHON3 python3)
if(CRUSH_PATH_PYTHON3)
  execute_process(COMMAND ${CRUSH_PATH_PYTHON3} -c "import numpy, yaml, matplotlib, h5py"
                  RESULT_VARIABLE crush_py_rc OUTPUT_QUIET ERROR_QUIET)
  if(crush_py_rc EQUAL 0)
    set(CRUSH_TEST_PYTHON ${CRUSH_PATH_PYTHON3})
  endif()
endif()

add_executable(crush_tests
  main.cpp
  helpers.cpp
  kernel_probes.cpp
  unit/test_geometry.cpp
  unit/test_eos.cpp
  unit/test_elementary.cpp
  unit/test_viscosity.cpp
  unit/test_simd.cpp
  unit/test_deck.cpp
  unit/test_porous.cpp
  verification/test_porous_hydro.cpp
  unit/test_strength.cpp
  verification/test_hydro.cpp
  verification/test_verification.cpp
  verification/test_rz.cpp
  integration/test_assembly.cpp
  verification/test_contact.cpp
  integration/test_packing.cpp
  integration/test_mesoscale.cpp
  unit/test_relaxation.cpp
  unit/test_defaults.cpp
  unit/test_partition.cpp
  unit/test_ordered_sum.cpp)
target_include_directories(crush_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crush_tests PRIVATE crush_drivers GTest::gtest)
target_compile_definitions(crush_tests PRIVATE CRUSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CRUSH_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
gtest_discover_tests(crush_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")

# A script test of the crush executable: SCRIPT CRUSH SOURCE_DIR SCRATCH/<scratch> (bash, or python
# for *.py), with OMP_PROC_BIND=false; extra set_tests_properties arguments after the scratch name.
function(crush_script_test name script scratch)
  set(runner bash)
  if(script MATCHES "[.]py$")
    set(runner ${CRUSH_TEST_PYTHON})
  endif()
  add_test(NAME ${name} COMMAND ${runner} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                                ${CMAKE_CURRENT_BINARY_DIR}/scratch/${scratch})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false" ${ARGN})
endfunction()

# Results are bit-identical on 1 and 2 OpenMP threads for every shipped deck: run the executable
# both ways and compare gauges.csv and final_zones.csv byte for byte.
file(GLOB CRUSH_SHIPPED_DECKS ${PROJECT_SOURCE_DIR}/inputs/*.yaml ${PROJECT_SOURCE_DIR}/inputs/verification/*.yaml)
# the mesoscale case (~90 s a run) has its own shortened check below
list(FILTER CRUSH_SHIPPED_DECKS EXCLUDE REGEX "sugar_mesoscale")
# the cylindrical cell (~45 s a run): its coarse version runs in RzCell.* (test_rz.cpp)
list(FILTER CRUSH_SHIPPED_DECKS EXCLUDE REGEX "sugar_continuum_rz")
add_test(NAME Determinism.OneVsTwoThreads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/determinism.sh $<TARGET_FILE:crush>
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/determinism ${CRUSH_SHIPPED_DECKS})
# The sugar mesoscale case over its first 3 us: 1 vs 2 threads, restart, energy, momentum, overlap.
crush_script_test(Mesoscale.DeterminismRestartConservation integration/check_meso.sh meso)
# The overlap check's tolerance comes from the mesh at t = 0, not from the first snapshot written.
crush_script_test(Output.OverlapToleranceFromTheMeshAtTimeZero integration/check_overlap_tolerance.py overlap_tolerance)
# An rz snapshot revolved about the axis into hexahedra for ParaView (tools/crush_tools/revolve.py).
crush_script_test(Rz.RevolvedViewForParaView integration/check_revolve.sh revolve)
# Run directories: never replace what crush did not write, keep a completed run, lock.
crush_script_test(Cli.RunDirectoryNeverLosesUserData cli/check_rundir.sh rundir)
# A full disk and a read-only filesystem: exit 6 / 2 with the file and reason, the completed run kept
crush_script_test(Cli.OutputErrorsAreTheirOwnExitNeverACrash cli/check_output_errors.sh output_errors SKIP_RETURN_CODE 77)
# Permission denied: exit 2 before the run, 6 mid-run, naming the path; run as nobody under root
crush_script_test(Cli.PermissionDeniedIsNamedNeverInternal cli/check_permissions.sh permissions SKIP_RETURN_CODE 77)
# Crafted checkpoints are refused before any value in them is used.
crush_script_test(Restart.UntrustedCheckpointIsRefused cli/check_untrusted_ckpt.sh untrusted)
# The checkpoint fuzz target (tests/fuzz/fuzz_checkpoint.cpp) without libFuzzer, in this build:
# seed checkpoints written by this crush, the crash regressions replayed, then 400 fixed
# pseudo-random spoilings (raw and crafted with fresh checksums): each must be refused (exit 2) or
# restart cleanly, never crash or escape as another exception. The coverage-guided run under ASan
# and UBSan is `bash ci/fuzz_checkpoint.sh 600` (clang build; docs/reliability.md).
add_executable(fuzz_checkpoint_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_checkpoint.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_main.cpp)
target_link_libraries(fuzz_checkpoint_replay PRIVATE crush_drivers)
add_test(NAME Fuzz.CheckpointReaderReplay
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/check_fuzz_ckpt_replay.sh $<TARGET_FILE:crush>
                 $<TARGET_FILE:fuzz_checkpoint_replay> ${CMAKE_CURRENT_BINARY_DIR}/scratch/fuzz_ckpt)
set_tests_properties(Fuzz.CheckpointReaderReplay PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=1")
# The deck reference (docs/deck-reference.md) is generated from the schema and must match it.
add_test(NAME Docs.GeneratedReferenceMatchesCode
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_deck_docs.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}/docs/deck-reference.md)
# The XDMF/HDF5 output opens as a ParaView time series (relative paths, Time per snapshot).
add_test(NAME Output.XdmfTimeSeries
         COMMAND ${CRUSH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_xdmf.py $<TARGET_FILE:crush>
                 ${PROJECT_SOURCE_DIR}/inputs/verification/sedov.yaml ${CMAKE_CURRENT_BINARY_DIR}/scratch/xdmf
                 ${PROJECT_SOURCE_DIR}/inputs/sugar_continuum.yaml:with=chi,s_xx,eps_p:without=chi_lag
                 ${PROJECT_SOURCE_DIR}/inputs/sugar_continuum_relaxed.yaml:with=chi,chi_lag
                 ${PROJECT_SOURCE_DIR}/inputs/verification/contact_grains.yaml:with=s_xx:without=chi,chi_lag)
# Ctrl-C on crush sweep / calibrate: exit 130, one line, the runs ended, partial results kept.
add_test(NAME Cli.ToolInterruptEndsRunsAndKeepsResults
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_tool_interrupt.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/tool_interrupt)
# Sweeps and calibrations through a real single-node Slurm (ci/slurm-local.sh): the local bytes,
# scancel and resubmission, SIGINT and resume, the folder lock.
add_test(NAME Slurm.SweepAndCalibrateMatchLocalAndResume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_slurm.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/slurm)
set_tests_properties(Slurm.SweepAndCalibrateMatchLocalAndResume PROPERTIES RUN_SERIAL TRUE)
# Runs over MPI ranks: byte-identical to the one process on 1-4 ranks, restart 2 -> 3 ranks, a
# failure on one rank, what is not yet distributed, a rank killed. Only where crush has MPI.
if(MPI_CXX_FOUND)
  add_test(NAME Mpi.RanksGiveTheOneProcessBytes
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_mpi.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/scratch/mpi ${MPIEXEC_EXECUTABLE})
  # its ranks take both cores: nothing else beside it (ctest -j2 would oversubscribe them 2x)
  set_tests_properties(Mpi.RanksGiveTheOneProcessBytes PROPERTIES PROCESSORS 2)
endif()
# crush check --ranks N --picture FILE: every rank's zones in their own colour; never overwritten.
add_test(NAME Cli.PartitionPictureShowsEveryRank
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_partition_picture.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/partition_picture ${CRUSH_TEST_PYTHON})
# The Python commands on bad input: exit 2 naming the file and key, never a traceback or a hang.
add_test(NAME Cli.ToolInputErrorsExitTwo
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_tool_input.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/tool_input)
# What crush finds where it looks: a FIFO named like a checkpoint, an edited packing cache, a symlinked cache.
add_test(NAME Cli.CacheAndCheckpointScansTrustNothing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cache_and_fifo.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/cache_fifo)
# The spec files of sweep and calibrate, fuzzed for 30 s (bash ci/fuzz.sh SECONDS for longer): exit 0-3, never a traceback.
add_test(NAME Fuzz.SpecFilesNeverATraceback
         COMMAND ${CRUSH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_specs.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/fuzz_specs --seconds 30)
# crush calibrate over an ensemble: members' mean, sigma with the ensemble's standard error.
add_test(NAME Calibrate.EnsembleTargetsAddTheirStandardError
         COMMAND ${CRUSH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_calibrate_ensemble.py $<TARGET_FILE:crush>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch/calibrate_ensemble)
# crush calibrate where a derivative step's run fails: the step the other way, not the penalty.
add_test(NAME Calibrate.FailedStepTakesTheBackwardDifference
         COMMAND ${CRUSH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_calibrate_backward.py $<TARGET_FILE:crush>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch/calibrate_backward)
# The specimen porosity of a grain bed against an independent computation from the snapshots.
add_test(NAME Output.SpecimenPorosityFromGrainAreas
         COMMAND ${CRUSH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_specimen_porosity.py $<TARGET_FILE:crush>
                 ${PROJECT_SOURCE_DIR}/inputs/sugar_mesoscale.yaml ${CMAKE_CURRENT_BINARY_DIR}/scratch/specimen)
# Tracer histories: the values and positions of final_zones.csv, bit-identical across a restart.
add_test(NAME Output.TracerHistories
         COMMAND ${CRUSH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_histories.py $<TARGET_FILE:crush>
                 ${PROJECT_SOURCE_DIR}/inputs/sugar_continuum.yaml ${CMAKE_CURRENT_BINARY_DIR}/scratch/histories)
# Bad input: exit status 2, a message naming file:line and key, and nothing written.
add_test(NAME Cli.BadDeckExitsTwoAndWritesNothing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_bad_deck.sh $<TARGET_FILE:crush> ${CMAKE_CURRENT_BINARY_DIR}/scratch/baddeck)
# The short version of the nightly gauge regression, and a check that it catches a change.
add_test(NAME Nightly.QuickGaugeRegression
         COMMAND ${CRUSH_TEST_PYTHON} ${PROJECT_SOURCE_DIR}/ci/nightly.py --quick --no-plots --crush $<TARGET_FILE:crush>
                --out ${CMAKE_CURRENT_BINARY_DIR}/scratch/nightly)
crush_script_test(Nightly.DetectsAChangedGaugeHistory integration/check_nightly_detects.sh nightly_perturbed)
# ... and that a round-off-level change is not a regression: one ulp of the flyer velocity (not the
# hydro.cfl ulps the references' round-off spread was measured with) in both sugar decks.
add_test(NAME Nightly.RoundOffIsNotARegression
         COMMAND ${CRUSH_TEST_PYTHON} ${PROJECT_SOURCE_DIR}/ci/nightly.py --deck sugar_continuum --deck sugar_continuum_classic
                --no-plots --crush $<TARGET_FILE:crush> --out ${CMAKE_CURRENT_BINARY_DIR}/scratch/nightly_roundoff
                --set "regions.flyer.velocity=[0.029500000000000002, 0.0]")
# Every deck the nightly runs has a stored reference (a deck added without one made it report
# REGRESSIONS for three contact decks until 2026-12-21).
add_test(NAME Nightly.EveryDeckHasAReference
         COMMAND ${CRUSH_TEST_PYTHON} ${PROJECT_SOURCE_DIR}/ci/nightly.py --check-references)
set_tests_properties(Nightly.QuickGaugeRegression Nightly.DetectsAChangedGaugeHistory Nightly.RoundOffIsNotARegression
                     PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
crush_script_test(Sweep.FailedRunIsReportedOthersContinue integration/check_sweep.sh sweep)
# The bad-input corpus (tests/data/bad_decks/*.yaml, each with the message it must produce).
add_test(NAME Cli.BadDeckCorpus
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_bad_decks.sh $<TARGET_FILE:crush>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_decks ${CMAKE_CURRENT_BINARY_DIR}/scratch/bad_decks)
set_tests_properties(Cli.BadDeckCorpus PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
# Provoked failures: exit 3, cause / cycle / time / zone / position / material, final dump.
crush_script_test(Cli.ProvokedFailuresAreDiagnosed cli/check_failures.sh failures)
# Checkpoint / restart: bit-identical continuation from several cycles (hydro, porous, strength,
# the sugar case), SIGINT and SIGKILL mid-run, refusal of foreign checkpoints, extending a run.
crush_script_test(Restart.BitIdenticalContinuation integration/check_restart.sh restart)
# The deck loader under libFuzzer + ASan + UBSan: regressions replayed, then 20 s of fuzzing
# (ci/setup.sh installs clang; without it the test fails, it is never skipped; `bash ci/fuzz.sh 600`
# for a long run).
add_test(NAME Fuzz.DeckLoader
         COMMAND bash -c "command -v clang++ >/dev/null || { echo 'clang++ missing: run bash ci/setup.sh'; exit 1; }; bash ${PROJECT_SOURCE_DIR}/ci/fuzz.sh 20")
set_tests_properties(Fuzz.DeckLoader PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# No fused multiply-add in the host binaries (host SIMD packs, scalar code and GPU round alike).
add_test(NAME Build.FmaFreeBinaries
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_fma_free.sh $<TARGET_FILE:crush> $<TARGET_FILE:crush_tests>)
set_tests_properties(Build.FmaFreeBinaries PROPERTIES SKIP_RETURN_CODE 77)
# benchmarks/track.py and best_of.py (what ci/bench.sh stores, compares and confirms) on synthetic results
add_test(NAME Bench.TrackFlagsDropsBelowTheStoredBest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_bench_track.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/bench_track)
# relaxation_time = 0 is the rate-independent model bit for bit (every porous deck)
crush_script_test(Relaxation.ZeroTauIsBitForBitRateIndependent integration/check_rate_independent.sh rate_independent SKIP_RETURN_CODE 77)
# crush calibrate: recovery from synthetic targets, honest sigma, a degenerate pair, bad specs
crush_script_test(Calibrate.RecoversKnownParametersWithHonestUncertainty integration/check_calibrate.sh calibrate)
# Reliability II: resource bounds (a device, a directory, a 70 MB deck, a mesh larger
# than the machine, 10001 snapshots) and options without values: exit 2 naming what and why
crush_script_test(Cli.ResourceBoundsAndMessages cli/check_resource_bounds.sh resource_bounds)
# Reliability II: bounded sweep arithmetic, sweep spec mistakes as exit-2 messages
crush_script_test(Sweep.SpecErrorsExitTwoNeverHang integration/check_sweep_spec.sh sweep_spec)
# crush extract on a synthetic mesoscale run with a known compaction law and yield
crush_script_test(Extract.RecoversAKnownCompactionLaw integration/check_extract.py extract)
# Every relative link and image in README.md and docs/ exists (and every page#heading it names).
add_test(NAME Docs.RelativeLinksResolve COMMAND ${CRUSH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_links.py ${PROJECT_SOURCE_DIR})
# An installed tree (cmake --install) runs crush sweep and crush calibrate without the source checkout.
add_test(NAME Cli.InstalledTreeRunsWithoutTheSource
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_install.sh $<TARGET_FILE:crush> ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/install)
# crush pack: its folder held to the run directories' rule (marker, nothing foreign, staged and
# swapped), no shell for its picture, filesystem errors as exit statuses.
crush_script_test(Cli.PackFolderRuleAndNoShell cli/check_pack.sh pack)
# crush sweep / calibrate: the folder rule for --out and a spec's out:, bounded concurrency
crush_script_test(Sweep.FolderRuleAndBoundedJobs cli/check_sweep_folder.sh sweep_folder)
# --help on every command, strict arguments for the table commands, crush keys FILTER, --threads N
crush_script_test(Cli.HelpOnEveryCommandAndThreads cli/check_help.sh help)
# Inputs once taken wrongly without a word: a header-less packing_file, a fractional pack seed, a
# restart ending before its checkpoint
crush_script_test(Cli.InputsOnceTakenSilentlyAreRefused cli/check_input_refusals.sh input_refusals)
