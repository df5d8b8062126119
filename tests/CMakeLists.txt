find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "crush: GoogleTest not found. Run `bash ci/setup.sh`.")
endif()
include(GoogleTest)

add_executable(crush_tests
  main.cpp
  helpers.cpp
  kernel_probes.cpp
  test_geometry.cpp
  test_eos.cpp
  test_elementary.cpp
  test_viscosity.cpp
  test_simd.cpp
  test_deck.cpp
  test_porous.cpp
  test_porous_hydro.cpp
  test_strength.cpp
  test_hydro.cpp
  test_verification.cpp
  test_assembly.cpp
  test_contact.cpp
  test_packing.cpp
  test_mesoscale.cpp
  test_relaxation.cpp)
target_include_directories(crush_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crush_tests PRIVATE crush_drivers GTest::gtest)
target_compile_definitions(crush_tests PRIVATE CRUSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CRUSH_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
gtest_discover_tests(crush_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")

# Results are bit-identical on 1 and 2 OpenMP threads for every shipped deck: run the executable
# both ways and compare gauges.csv and final_zones.csv byte for byte.
file(GLOB CRUSH_SHIPPED_DECKS ${PROJECT_SOURCE_DIR}/inputs/*.yaml ${PROJECT_SOURCE_DIR}/inputs/verification/*.yaml)
# the mesoscale case (~90 s a run) has its own shortened check below
list(FILTER CRUSH_SHIPPED_DECKS EXCLUDE REGEX "sugar_mesoscale")
add_test(NAME Determinism.OneVsTwoThreads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:crush>
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/determinism ${CRUSH_SHIPPED_DECKS})
# The sugar mesoscale case over its first 3 us: 1 vs 2 threads, restart, energy, momentum, overlap.
add_test(NAME Mesoscale.DeterminismRestartConservation
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_meso.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/meso)
# Run directories: never replace what crush did not write, keep a completed run, lock (issue 29).
add_test(NAME Cli.RunDirectoryNeverLosesUserData
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_rundir.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/rundir)
# Crafted checkpoints are refused before any value in them is used (issue 29).
add_test(NAME Restart.UntrustedCheckpointIsRefused
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_untrusted_ckpt.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/untrusted)
# The README's deck reference is generated from the schema and must match it.
add_test(NAME Docs.DeckReferenceMatchesSchema
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_deck_docs.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}/README.md)
# The XDMF/HDF5 output opens as a ParaView time series (relative paths, Time per snapshot).
add_test(NAME Output.XdmfTimeSeries
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py $<TARGET_FILE:crush>
                 ${PROJECT_SOURCE_DIR}/inputs/verification/sedov.yaml ${CMAKE_CURRENT_BINARY_DIR}/scratch/xdmf)
# Bad input: exit status 2, a message naming file:line and key, and nothing written.
add_test(NAME Cli.BadDeckExitsTwoAndWritesNothing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_deck.sh $<TARGET_FILE:crush> ${CMAKE_CURRENT_BINARY_DIR}/scratch/baddeck)
# The short version of the nightly gauge regression, and a check that it catches a change.
add_test(NAME Nightly.QuickGaugeRegression
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/ci/nightly.py --quick --no-plots --crush $<TARGET_FILE:crush>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/scratch/nightly)
add_test(NAME Nightly.DetectsAChangedGaugeHistory
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_nightly_detects.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/nightly_perturbed)
# ... and that a round-off-level change is not a regression: one ulp of the flyer velocity (not the
# hydro.cfl ulps the references' round-off spread was measured with) in both sugar decks.
add_test(NAME Nightly.RoundOffIsNotARegression
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/ci/nightly.py --deck sugar_continuum --deck sugar_continuum_classic
                 --no-plots --crush $<TARGET_FILE:crush> --out ${CMAKE_CURRENT_BINARY_DIR}/scratch/nightly_roundoff
                 --set "regions.flyer.velocity=[0.029500000000000002, 0.0]")
set_tests_properties(Nightly.QuickGaugeRegression Nightly.DetectsAChangedGaugeHistory Nightly.RoundOffIsNotARegression
                     PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
add_test(NAME Sweep.FailedRunIsReportedOthersContinue
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/sweep)
set_tests_properties(Sweep.FailedRunIsReportedOthersContinue PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
# The bad-input corpus (tests/bad_decks/*.yaml, each with the message it must produce).
add_test(NAME Cli.BadDeckCorpus
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_decks.sh $<TARGET_FILE:crush>
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks ${CMAKE_CURRENT_BINARY_DIR}/scratch/bad_decks)
set_tests_properties(Cli.BadDeckCorpus PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
# Provoked failures: exit 3, cause / cycle / time / zone / position / material, final dump.
add_test(NAME Cli.ProvokedFailuresAreDiagnosed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_failures.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/failures)
set_tests_properties(Cli.ProvokedFailuresAreDiagnosed PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
# Checkpoint / restart: bit-identical continuation from several cycles (hydro, porous, strength,
# the sugar case), SIGINT and SIGKILL mid-run, refusal of foreign checkpoints, extending a run.
add_test(NAME Restart.BitIdenticalContinuation
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/restart)
# The deck loader under libFuzzer + ASan + UBSan: regressions replayed, then 20 s of fuzzing
# (ci/setup.sh installs clang; without it the test fails, it is never skipped; `bash ci/fuzz.sh 600`
# for a long run).
add_test(NAME Fuzz.DeckLoader
         COMMAND bash -c "command -v clang++ >/dev/null || { echo 'clang++ missing: run bash ci/setup.sh'; exit 1; }; bash ${PROJECT_SOURCE_DIR}/ci/fuzz.sh 20")
set_tests_properties(Fuzz.DeckLoader PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# No fused multiply-add in the host binaries (host SIMD packs, scalar code and GPU round alike).
add_test(NAME Build.FmaFreeBinaries
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_fma_free.sh $<TARGET_FILE:crush> $<TARGET_FILE:crush_tests>)
set_tests_properties(Build.FmaFreeBinaries PROPERTIES SKIP_RETURN_CODE 77)
# benchmarks/track.py and best_of.py (what ci/bench.sh stores, compares and confirms) on synthetic results
add_test(NAME Bench.TrackFlagsDropsBelowTheStoredBest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_track.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/bench_track)
# relaxation_time = 0 is the rate-independent model bit for bit (every porous deck, issue 27)
add_test(NAME Relaxation.ZeroTauIsBitForBitRateIndependent
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_rate_independent.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/rate_independent)
set_tests_properties(Relaxation.ZeroTauIsBitForBitRateIndependent PROPERTIES SKIP_RETURN_CODE 77)
# crush calibrate: recovery from synthetic targets, honest sigma, a degenerate pair, bad specs (issue 26)
add_test(NAME Calibrate.RecoversKnownParametersWithHonestUncertainty
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_calibrate.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/calibrate)
# Reliability II (issue 29): resource bounds (a device, a directory, a 70 MB deck, a mesh larger
# than the machine, 10001 snapshots) and options without values: exit 2 naming what and why
add_test(NAME Cli.ResourceBoundsAndMessages
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_resource_bounds.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/resource_bounds)
# Reliability II (issue 29): bounded sweep arithmetic, sweep spec mistakes as exit-2 messages
add_test(NAME Sweep.SpecErrorsExitTwoNeverHang
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_spec.sh $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/sweep_spec)
# crush extract on a synthetic mesoscale run with a known compaction law and yield (issue 26)
add_test(NAME Extract.RecoversAKnownCompactionLaw
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_extract.py $<TARGET_FILE:crush> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch/extract)
set_tests_properties(Extract.RecoversAKnownCompactionLaw PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=1")
