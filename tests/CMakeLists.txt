# Unit tests of the swarm (no SUMO) and integration tests of the co-simulation (real SUMO).
# Labels (ctest -L LABEL): unit (no SUMO), sumo (runs SUMO or the binary), plot, gui, sweep, python,
# fuzz, regression; docs/testing.md lists what each holds.

# UAVCOSIM_REQUIRE_ALL=1 in the environment (CI sets it, .ci/run): a test that this machine or build
# would leave out is a configure error, and a test that would skip itself fails (test_support.h
# UAVCOSIM_SKIP_OR_FAIL, skip.sh), so that the suite cannot pass with parts of it unseen.
function(uavcosim_require condition reason)
  if("$ENV{UAVCOSIM_REQUIRE_ALL}" STREQUAL "1" AND NOT ${condition})
    message(FATAL_ERROR "UAVCOSIM_REQUIRE_ALL=1, and tests would be left out: ${reason}")
  endif()
endfunction()
uavcosim_require(UAVCOSIM_BUILD_COSIM "UAVCOSIM_BUILD_COSIM is OFF (the co-simulation's tests)")
file(GLOB_RECURSE uav_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uav/*_test.cpp)
add_executable(uav_tests ${uav_test_sources})
target_link_libraries(uav_tests PRIVATE uav GTest::gtest_main uavcosim_warnings)
uavcosim_precompile(uav_tests <gtest/gtest.h> <Eigen/Core> <vector>)
# uav/src too: a few internal pieces (the qos controller's repulsion candidates) are tested on their own;
# tests/fixtures for the packed swarm the constraint tests share with bench/packed_recovery.
target_include_directories(uav_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/uav ${CMAKE_CURRENT_SOURCE_DIR}/fixtures
                           ${PROJECT_SOURCE_DIR}/uav/src)
gtest_discover_tests(uav_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

if(UAVCOSIM_BUILD_COSIM)
  file(GLOB cosim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cosim/*_test.cpp)
  # The user-controller tests (UAVCOSIM_CONTROLLERS, the "python" controller) are a binary of their own,
  # controller_tests, below.
  list(FILTER cosim_test_sources EXCLUDE REGEX ".*/(python|user)_controller_test\\.cpp$")
  if(cosim_test_sources)
    add_executable(cosim_tests ${cosim_test_sources})
    # zlib: the plot tests decode the PNG figures to check that they are not blank.
    find_package(ZLIB REQUIRED)
    find_package(fmt REQUIRED)  # the formatting tests compare with fmt itself
    # The self-registering controllers (python, UAVCOSIM_CONTROLLERS), as OBJECT libraries, as in uavcosim.
    get_property(controller_libraries GLOBAL PROPERTY UAVCOSIM_CONTROLLER_LIBRARIES)
    target_link_libraries(cosim_tests PRIVATE cosim ${controller_libraries} GTest::gtest_main uavcosim_warnings ZLIB::ZLIB fmt::fmt)
    uavcosim_precompile(cosim_tests <gtest/gtest.h> <nlohmann/json.hpp> <fmt/format.h> <Eigen/Core> <filesystem>
                        <map> <string> <vector>)
    # cosim/src too: a few internal pieces (the recorder's number formatting) are tested on their own.
    target_include_directories(cosim_tests PRIVATE ${PROJECT_SOURCE_DIR}/cosim/src)
    target_compile_definitions(cosim_tests PRIVATE
      UAVCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      UAVCOSIM_BINARY="$<TARGET_FILE:uavcosim>")
    add_dependencies(cosim_tests uavcosim)
    # The plot tests' shared runs (PlotSetup.MakeTheRunsThePlotTestsShare makes them, plot_test.cpp).
    target_compile_definitions(cosim_tests PRIVATE UAVCOSIM_PLOT_RUNS_DIR="${CMAKE_CURRENT_BINARY_DIR}/plot-runs")
    # libsumo holds one simulation per process: ctest runs each discovered test in its own process.
    # Leak detection is off for these: SUMO itself leaks 1-3 KB of xerces/ICU memory at every load
    # (seen under ASan, none of it ours); address and UB errors still fail the tests.
    # One discovery per label group (a gtest filter of suite names each).
    set(unit_suites "CrowdDocuments.*:SumoSchema.*:TomlGuard.*:WalkPath.*:ChainLanes.*:VelocityPredictor.*:FixedDecimal.*")
    set(gui_suites "GuiRun.*")
    set(sweep_suites "Sweep*.*:Collect.*")
    gtest_discover_tests(cosim_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${unit_suites}"
      PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" LABELS unit)
    gtest_discover_tests(cosim_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${gui_suites}"
      PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" LABELS "gui;sumo")
    gtest_discover_tests(cosim_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${sweep_suites}"
      PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" LABELS "sweep;sumo")
    gtest_discover_tests(cosim_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-Plot*.*:${unit_suites}:${gui_suites}:${sweep_suites}"
      PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" LABELS sumo)
    # The plot tests run Python (matplotlib) on the binary's outputs: nothing of ours that the sanitizers
    # would see a second time, so the release build only. They share their runs: the setup test makes
    # them once (a ctest fixture), before any plot test starts.
    if(NOT UAVCOSIM_SANITIZE)
      add_test(NAME PlotSetup.MakeTheRunsThePlotTestsShare COMMAND cosim_tests --gtest_filter=PlotSetup.*)
      set_tests_properties(PlotSetup.MakeTheRunsThePlotTestsShare PROPERTIES FIXTURES_SETUP plot_runs LABELS "plot;sumo")
      gtest_discover_tests(cosim_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "Plot*.*-PlotSetup.*"
        PROPERTIES FIXTURES_REQUIRED plot_runs LABELS plot)
    endif()
  endif()
  # The self-registering controllers' tests: the shipped C++ example (skipped unless UAVCOSIM_CONTROLLERS
  # holds examples/controllers) and the "python" controller. The Python tests run only in a build with it
  # and without the sanitizers (embedded Python's own allocations are not ours to chase; where Python does
  # run under ASan, lsan-python.supp silences them).
  set(controller_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/cosim/user_controller_test.cpp)
  uavcosim_require(UAVCOSIM_PYTHON "UAVCOSIM_PYTHON is OFF (the \"python\" controller's tests)")
  if(UAVCOSIM_PYTHON AND NOT UAVCOSIM_SANITIZE)
    list(APPEND controller_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/cosim/python_controller_test.cpp)
  endif()
  add_executable(controller_tests ${controller_test_sources})
  get_property(controller_libraries GLOBAL PROPERTY UAVCOSIM_CONTROLLER_LIBRARIES)
  target_link_libraries(controller_tests PRIVATE cosim ${controller_libraries} GTest::gtest_main uavcosim_warnings)
  target_compile_definitions(controller_tests PRIVATE
    UAVCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UAVCOSIM_BINARY="$<TARGET_FILE:uavcosim>")
  add_dependencies(controller_tests uavcosim)
  gtest_discover_tests(controller_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-PythonController.*"
    PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan-python.supp" LABELS sumo)
  if(UAVCOSIM_PYTHON AND NOT UAVCOSIM_SANITIZE)
    gtest_discover_tests(controller_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "PythonController.*"
      PROPERTIES LABELS "python;sumo")
  endif()

  # The sweep's Slurm front end against a real single-node Slurm started by the test (exit 77: skipped,
  # with the reason, where slurm-wlm/munge are missing or we are not root; a failure under
  # UAVCOSIM_REQUIRE_ALL=1).
  add_test(NAME Sweep.SlurmJobArrayGivesTheSameSweepCsv
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/slurm_sweep_test.sh $<TARGET_FILE:uavcosim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Sweep.SlurmJobArrayGivesTheSameSweepCsv PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" LABELS "sweep;sumo")
  # The private Slurm itself (start, a 4-task job array, stop), so that a broken cluster is reported as
  # that and not as a sweep that differs. Release build only: it runs nothing of ours.
  if(NOT UAVCOSIM_SANITIZE)
    add_test(NAME Sweep.SlurmClusterRunsAJobArray COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/slurm_cluster_selftest.sh)
    set_tests_properties(Sweep.SlurmClusterRunsAJobArray PROPERTIES
      SKIP_RETURN_CODE 77 TIMEOUT 300 FIXTURES_SETUP slurm_cluster LABELS sweep)
    set_tests_properties(Sweep.SlurmJobArrayGivesTheSameSweepCsv PROPERTIES FIXTURES_REQUIRED slurm_cluster)
  endif()
  # The controller regression: every shipped scenario under every built-in controller writes the CSV bytes
  # recorded from main before the controllers moved behind one interface (tests/regression/). Release
  # build only: the sanitizer build is compiled at another optimisation level, whose bytes need not match.
  if(NOT UAVCOSIM_SANITIZE)
    add_test(NAME Regression.EveryShippedScenarioUnderEveryBuiltInControllerWritesTheRecordedCsvBytes
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/controller_hashes.sh $<TARGET_FILE:uavcosim> ${PROJECT_SOURCE_DIR} check)
    set_tests_properties(Regression.EveryShippedScenarioUnderEveryBuiltInControllerWritesTheRecordedCsvBytes PROPERTIES
      TIMEOUT 900 LABELS "regression;sumo")
    # The same bytes from the baseline x86-64 build of the hot kernels (UAVCOSIM_ISA, uav/kernels.h): what a
    # CPU without AVX2 runs, so that a run repeats on any machine, not only kernel by kernel
    # (tests/uav/cpu_dispatch_test.cpp) but over 40 s of every scenario, where a last-bit difference grows.
    add_test(NAME Regression.TheBaselineKernelBuildWritesTheSameRecordedCsvBytes
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/controller_hashes.sh $<TARGET_FILE:uavcosim> ${PROJECT_SOURCE_DIR} check)
    set_tests_properties(Regression.TheBaselineKernelBuildWritesTheSameRecordedCsvBytes PROPERTIES
      TIMEOUT 900 ENVIRONMENT "UAVCOSIM_ISA=baseline" LABELS "regression;sumo")
  endif()
endif()

# The study page's scripts (Python, standard library only; no runs): their regions, and that every table
# of docs/reproduction.md is one that scripts/study.sh regenerates.
# Release build only: nothing of ours is compiled there for the sanitizers to watch.
find_package(Python3 COMPONENTS Interpreter)
uavcosim_require(Python3_Interpreter_FOUND "no Python 3 interpreter (the study page's script tests)")
if(Python3_Interpreter_FOUND AND NOT UAVCOSIM_SANITIZE)
  add_test(NAME Scripts.StudyPageRegionsAreRewrittenAndAllMadeByTheScripts
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/study_page_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(Scripts.StudyPageRegionsAreRewrittenAndAllMadeByTheScripts PROPERTIES LABELS python)
endif()
