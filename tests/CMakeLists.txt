find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per module folder, so a module's tests build and run on their own.
file(GLOB SWARMTRACK_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SWARMTRACK_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(module ${dir} NAME)
    file(GLOB test_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(test_sources)
      add_executable(test_${module} ${test_sources})
      list(APPEND SWARMTRACK_TEST_TARGETS test_${module})
      target_link_libraries(test_${module} PRIVATE swarmtrack_lib GTest::gtest GTest::gtest_main swarmtrack_warnings)
      target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
      target_compile_definitions(test_${module} PRIVATE
        SWARMTRACK_CLI="$<TARGET_FILE:swarmtrack>"
        SWARMTRACK_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
        SWARMTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SWARMTRACK_PYTHON="${SWARMTRACK_PYTHON}")
      add_dependencies(test_${module} swarmtrack)
      gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
    endif()
  endif()
endforeach()

set(SWARMTRACK_TEST_TARGETS ${SWARMTRACK_TEST_TARGETS} PARENT_SCOPE)

# The CLI's error mapping is tested on its own (tests/e2e/guard_test.cpp): no
# honest command line makes swarmtrack fail one of its own checks.
target_sources(test_e2e PRIVATE ${PROJECT_SOURCE_DIR}/apps/guard.cpp)
target_include_directories(test_e2e PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(test_e2e PRIVATE CLI11::CLI11)

# Structural checks of the sources (function lengths, option-name comparisons)
# and the byte-identical outputs of seeds 1-5 of every scenario against
# tests/golden/outputs.sha256. Release only: the sanitizer build runs without
# optimisation, where the vector-maths kernels round differently.
if(NOT SWARMTRACK_SANITIZE)
  add_test(NAME CodeChecks.FunctionLengthsAndOptionNames
           COMMAND ${SWARMTRACK_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-code.py $<TARGET_FILE:swarmtrack>)
  add_test(NAME Outputs.ByteIdenticalToTheManifest
           COMMAND ${SWARMTRACK_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-outputs.py $<TARGET_FILE:swarmtrack>)
  set_tests_properties(Outputs.ByteIdenticalToTheManifest PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  # The paper-literal planner (no safety layer, hold: stay, ...) reproduces
  # the outputs of the build before the safety defaults, byte for byte.
  add_test(NAME Outputs.PaperLiteralPlanningByteIdentical
           COMMAND ${SWARMTRACK_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-outputs.py $<TARGET_FILE:swarmtrack>
                   --legacy-planning)
  set_tests_properties(Outputs.PaperLiteralPlanningByteIdentical PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()

# The sweep's MPI test runs mpirun (as root in CI: the tests set
# OMPI_ALLOW_RUN_AS_ROOT); without MPI in the build it is skipped, and says so.
if(SWARMTRACK_HAVE_MPI)
  target_compile_definitions(test_e2e PRIVATE SWARMTRACK_TEST_MPIRUN="${MPIEXEC_EXECUTABLE}")
endif()
# A sweep killed by SIGKILL mid-run and rerun: every run once, no temporary
# file. Release only: it sweeps paper-scale runs, slow without optimisation.
if(NOT SWARMTRACK_SANITIZE)
  add_test(NAME Sweep.KilledMidRunThenResumedHasEveryRunOnce
           COMMAND ${SWARMTRACK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/kill_resume.py $<TARGET_FILE:swarmtrack>)
  set_tests_properties(Sweep.KilledMidRunThenResumedHasEveryRunOnce PROPERTIES TIMEOUT 600)
  if(SWARMTRACK_HAVE_MPI)
    add_test(NAME Sweep.MpiWorkerKilledMidRunThenResumedHasEveryRunOnce
             COMMAND ${SWARMTRACK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/kill_resume.py $<TARGET_FILE:swarmtrack>
                     --mpirun ${MPIEXEC_EXECUTABLE})
    set_tests_properties(Sweep.MpiWorkerKilledMidRunThenResumedHasEveryRunOnce PROPERTIES TIMEOUT 600)
  endif()
endif()

# The Python package's pytest suite (tests/python, docs/python.md), with the
# module of this tree. Release only: a sanitized tree builds no module.
if(SWARMTRACK_HAVE_PYTHON)
  add_test(NAME Python.Pytest
           COMMAND ${SWARMTRACK_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.Pytest PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SWARMTRACK_CLI=$<TARGET_FILE:swarmtrack>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endif()

# The browser viewer (docs/viewer.md): a small run, its `view` page
# and a `--compare` page, driven in Debian's chromium (software WebGL) by
# playwright-core from the build tree's node_modules; screenshots go to
# viewer-test/screenshots in the build folder. Release only (about 15 s).
if(SWARMTRACK_BUILD_VIEWER AND NOT SWARMTRACK_SANITIZE)
  add_test(NAME Viewer.HeadlessChromiumAcceptance
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/viewer_test.sh $<TARGET_FILE:swarmtrack> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/viewer-test ${CMAKE_BINARY_DIR}/viewer-npm/node_modules)
  set_tests_properties(Viewer.HeadlessChromiumAcceptance PROPERTIES TIMEOUT 120)
endif()

# Hostile input (docs/reliability.md). The bad-input catalogue: every
# case of tests/bad_inputs/cases.txt through the CLI, with its exit code and
# message, writing nothing. Cheap (a CLI start per case), so in both trees.
add_test(NAME BadInputs.CatalogueExitsWithItsMessageAndWritesNothing
         COMMAND ${SWARMTRACK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_catalogue.py $<TARGET_FILE:swarmtrack>)
# The scenario fuzz target replayed over its seed corpus (scenarios/ and the
# catalogue's files) without libFuzzer: the smoke of `make fuzz` that fits CI.
add_executable(fuzz_scenario_replay ${PROJECT_SOURCE_DIR}/fuzz/fuzz_scenario.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
target_link_libraries(fuzz_scenario_replay PRIVATE swarmtrack_lib swarmtrack_warnings)
add_test(NAME Fuzz.ScenarioTargetReplaysItsSeedCorpus
         COMMAND fuzz_scenario_replay ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/files)
# Crash safety, Release only (paper-scale runs): a full disk (a small tmpfs;
# skipped, with its reason, where mounting is not allowed). The kill loop is
# scripts/kill-loop.py (>= 50 kills, minutes: not in ctest; the sweep's kill
# and resume is Sweep.KilledMidRunThenResumedHasEveryRunOnce above).
if(NOT SWARMTRACK_SANITIZE)
  add_test(NAME CrashSafety.FullDiskGivesAnErrorAndNoPartialFile
           COMMAND ${SWARMTRACK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/full_disk.py $<TARGET_FILE:swarmtrack>)
  set_tests_properties(CrashSafety.FullDiskGivesAnErrorAndNoPartialFile PROPERTIES SKIP_RETURN_CODE 77)
endif()
# The numerical watchdog: an injected NaN stops run and sweep, named, with complete files (both trees: a small scenario).
add_test(NAME Watchdog.NanStopsTheRunNamedWithCompleteFiles
         COMMAND ${SWARMTRACK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/watchdog.py $<TARGET_FILE:swarmtrack>)

# The experiments' own rules (the study's verdicts) are tested against the experiments library.
target_link_libraries(test_experiments PRIVATE swarmtrack_experiments)
