# Test suite: unit (seconds), validation (analytic physics), e2e (the executable). Labels let
# `ctest -L unit` pick a layer.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(graindrag_unit_tests
  unit/geometry/ellipse_closest_point_test.cpp
  unit/geometry/disk_ellipse_contact_test.cpp
  unit/contact/contact_force_test.cpp
  unit/engine/neighbor_list_test.cpp
  unit/engine/forces_test.cpp
  unit/engine/contact_records_test.cpp
  unit/engine/integrator_test.cpp
  unit/engine/team_balance_test.cpp
  unit/engine/system_builder_test.cpp
  unit/io/lammps_data_test.cpp
  unit/io/csv_state_test.cpp
  unit/io/snapshot_writer_test.cpp
  unit/io/timeseries_test.cpp
  unit/io/contact_network_test.cpp
  unit/app/config_test.cpp
  unit/theory/collision_model_test.cpp
  unit/theory/flow_past_ellipse_test.cpp
  unit/theory/airy_ellipse_test.cpp
  unit/analysis/steady_state_test.cpp
  unit/analysis/drag_fit_test.cpp
  unit/analysis/coarse_grain_test.cpp
  unit/analysis/streamlines_test.cpp
  unit/analysis/airy_fit_test.cpp)
target_link_libraries(graindrag_unit_tests PRIVATE graindrag_app graindrag::io GTest::gtest_main)
gtest_discover_tests(graindrag_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(graindrag_validation_tests
  validation/collision_test.cpp
  validation/energy_test.cpp
  validation/friction_test.cpp
  validation/basal_test.cpp
  validation/restart_test.cpp
  validation/wavefront_test.cpp
  validation/symmetry_test.cpp)
target_link_libraries(graindrag_validation_tests PRIVATE graindrag::io GTest::gtest_main)
gtest_discover_tests(graindrag_validation_tests PROPERTIES LABELS validation DISCOVERY_TIMEOUT 60)

add_executable(graindrag_e2e_tests e2e/cli_test.cpp e2e/sweep_test.cpp)
target_compile_definitions(graindrag_e2e_tests PRIVATE GRAINDRAG_EXE="$<TARGET_FILE:graindrag>"
  TINY_SWEEP="${CMAKE_CURRENT_SOURCE_DIR}/e2e/tiny_sweep.toml"
  FIGURE_SCRIPTS="${PROJECT_SOURCE_DIR}/scripts/figures")
if(GRAINDRAG_ENABLE_MPI AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(graindrag_e2e_tests PRIVATE MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
target_link_libraries(graindrag_e2e_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_features(graindrag_e2e_tests PRIVATE cxx_std_20)  # clang 14 defaults to C++14
add_dependencies(graindrag_e2e_tests graindrag)
gtest_discover_tests(graindrag_e2e_tests PROPERTIES LABELS e2e DISCOVERY_TIMEOUT 60)

add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/src -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering PROPERTIES LABELS unit)

# Smoke test of the throughput benchmark (bench/throughput; the LAMMPS comparison needs Debian's
# lammps, which is not a test dependency): a few steps of every configuration it measures. The
# pass pattern is the last row of its table, so a run that stops early fails.
add_test(NAME bench_throughput_smoke
  COMMAND ${CMAKE_COMMAND} -E env GRAINDRAG=$<TARGET_FILE:graindrag>
          ${PROJECT_SOURCE_DIR}/bench/throughput --steps 40 --size-steps 40 --settle 40 --steady-steps 40 --pairs 1 --repeats 1 --sizes 1
          --size-pairs 1 --workdir ${CMAKE_CURRENT_BINARY_DIR}/bench-smoke)
set_tests_properties(bench_throughput_smoke PROPERTIES LABELS e2e TIMEOUT 300
  PASS_REGULAR_EXPRESSION "median paired ratio paper/disk-only [0-9.]+ \\([0-9.]+-[0-9.]+\\).*median paired ratio steady paper/dense disk-only [0-9.]+ \\([0-9.]+-[0-9.]+\\).*\n10000 +[0-9.]+ \\([0-9.]+-[0-9.]+\\) +[0-9.]+ +[0-9.]+ +[0-9]+ +[0-9]+ +[0-9.]+ +0 \\(0 of 40, 0\\).*relative to N = 10\\^4, paired \\(1 rounds.*\n1000 +[0-9.]+ \\([0-9.]+-[0-9.]+\\)"
  FAIL_REGULAR_EXPRESSION "error|unknown option")

# Smoke test of the side-by-side comparison of two builds: the same binary twice must give the
# same final states in all three workloads.
add_test(NAME bench_compare_builds_smoke
  COMMAND ${PROJECT_SOURCE_DIR}/bench/compare-builds $<TARGET_FILE:graindrag> $<TARGET_FILE:graindrag>
          --repeats 1 --steps 40 --steady-steps 40 --drag-steps 100
          --workdir ${CMAKE_CURRENT_BINARY_DIR}/compare-builds-smoke)
set_tests_properties(bench_compare_builds_smoke PROPERTIES LABELS e2e TIMEOUT 300
  PASS_REGULAR_EXPRESSION "median steady +new/base [0-9.]+ \\([0-9.]+-[0-9.]+\\) +final states: identical\nmedian rest +new/base [0-9.]+ \\([0-9.]+-[0-9.]+\\) +final states: identical\nmedian gas +new/base [0-9.]+ \\([0-9.]+-[0-9.]+\\) +final states: identical"
  FAIL_REGULAR_EXPRESSION "error|unknown option|different")

# Smoke test of the LAMMPS comparison: skipped (77) where Debian's lammps is not installed, as
# on CI; elsewhere a 1000-grain, 100-step run of both codes and the cross-check.
add_test(NAME bench_compare_lammps_smoke
  COMMAND ${CMAKE_COMMAND} -E env GRAINDRAG=$<TARGET_FILE:graindrag>
          ${PROJECT_SOURCE_DIR}/bench/compare-lammps --n 1000 --steps 100 --repeats 1 --no-install
          --workdir ${CMAKE_CURRENT_BINARY_DIR}/compare-smoke)
set_tests_properties(bench_compare_lammps_smoke PROPERTIES LABELS e2e TIMEOUT 300 SKIP_RETURN_CODE 77
  PASS_REGULAR_EXPRESSION "cross-check.*step  1000 .*stress cross-check.*step  1000  p -?[0-9].*step 0 without friction: p -?[0-9.e+-]+ vs -?[0-9.e+-]+, largest component difference [0-9.]+e-(1[0-9]|[2-9][0-9]) p")
