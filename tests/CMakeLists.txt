find_package(GTest REQUIRED)
include(GoogleTest)

# One binary for the unit and property tests (quick to build on 2 cores).
add_executable(cdpr_tests
  test_main.cpp
  kinematics_test.cpp
  statics_test.cpp
  model_io_test.cpp
  cable_robot_test.cpp
  trajectory_test.cpp
  dynamics_test.cpp
  scenario_io_test.cpp
  cwu_test.cpp
  cwu_dynamics_test.cpp
  report_io_test.cpp
  result_folder_test.cpp
  cpr_drum_test.cpp
  gear_mesh_test.cpp
  pretension_test.cpp
  closed_loop_test.cpp
  actuator_limits_test.cpp
  inputs_test.cpp
  fuzz_regression_test.cpp
  every_step_test.cpp
  regression_test.cpp
  rigid_body_test.cpp
  cable_geometry_test.cpp
  tension_distribution_test.cpp
  wrench_workspace_test.cpp
  drive_envelope_test.cpp
  actuator_choice_test.cpp
  choose_general_test.cpp
  pose_solver_test.cpp
  series_writer_test.cpp
  cable_plant_test.cpp
  cable_plant_solve_test.cpp
  robot_simulation_test.cpp
  sweep_test.cpp
  sweep_bases_test.cpp
  tracking_generator_test.cpp
  tracking_scenario_test.cpp
  workspace_view_test.cpp
  workspace_actuator_general_test.cpp
  winding_state_test.cpp
  parallel_test.cpp
  catalogue_entry_test.cpp
  regression/series.cpp)
# src/ for the io target's internal headers (io/shortest_double.hpp)
target_include_directories(cdpr_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cdpr_tests PRIVATE cdpr_io GTest::gtest GTest::gmock cdpr_warnings)
target_compile_definitions(cdpr_tests PRIVATE CDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cdpr_precompile(cdpr_tests EIGEN IO GTEST)
gtest_discover_tests(cdpr_tests DISCOVERY_TIMEOUT 120)

# Writes the pre-redesign regression series (tests/regression/data); refuses to overwrite them.
add_executable(cdpr_write_regression regression/write_series.cpp regression/series.cpp)
target_include_directories(cdpr_write_regression PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cdpr_write_regression PRIVATE cdpr_io cdpr_warnings)

# Heap-allocation counting runs in its own binary: it replaces global operator new.
add_subdirectory(alloc)

# End-to-end CLI tests: exit codes and messages of the real binary.
set(CDPR_REPORT_RESULTS ${PROJECT_BINARY_DIR}/report-results)
add_subdirectory(cli)

# Browser tests of the HTML reports (node + chromium).
include(${CMAKE_CURRENT_SOURCE_DIR}/report.cmake)
