cmake_minimum_required(VERSION 3.22)
project(cdprsim VERSION 0.1.0 LANGUAGES CXX DESCRIPTION "Cable-suspended parallel robot modelling and simulation")

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CDPR_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(CDPR_BUILD_BENCHMARKS "Build the Google Benchmark suite" OFF)
option(CDPR_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(CDPR_BUILD_FUZZERS "Build the libFuzzer harnesses of the YAML loaders (clang only)" OFF)

include(cmake/warnings.cmake)
include(cmake/dependencies.cmake)
include(cmake/pch.cmake)

# The fuzz harnesses' coverage instrumentation (what guides libFuzzer): every project source
# ("all", tools/fuzz.sh's own tree), or only the loaders' library cdpr_io and the harnesses ("io",
# `make asan`'s tree, which also runs the test suite: instrumenting cdpr_core's numerical code made
# the suite about 3x slower).
set(CDPR_FUZZ_COVERAGE "all" CACHE STRING "Coverage instrumentation of a fuzzer build: all or io")
set_property(CACHE CDPR_FUZZ_COVERAGE PROPERTY STRINGS all io)
if(CDPR_BUILD_FUZZERS)
  # libFuzzer ships with clang only; g++ has no -fsanitize=fuzzer.
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CDPR_BUILD_FUZZERS=ON needs clang (found ${CMAKE_CXX_COMPILER_ID}). "
                        "Configure a separate build dir, e.g. CC=clang-14 CXX=clang++-14 cmake -S . "
                        "-B build-fuzz -DCDPR_BUILD_FUZZERS=ON, or run `make asan` or tools/fuzz.sh.")
  endif()
  if(NOT CDPR_FUZZ_COVERAGE MATCHES "^(all|io)$")
    message(FATAL_ERROR "CDPR_FUZZ_COVERAGE must be all or io, got '${CDPR_FUZZ_COVERAGE}'")
  endif()
  set(CDPR_SANITIZE ON)  # the harnesses run under ASan + UBSan
  add_compile_options(-gline-tables-only)
  if(CDPR_FUZZ_COVERAGE STREQUAL "all")
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()
# ASan + UBSan on every project source; only the fuzz harnesses link libFuzzer's main, so one
# sanitized tree can serve both the test suite and the harnesses.
if(CDPR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/cdpr/version.hpp @ONLY)

# cdpr::core: the model, kinematics and statics. Eigen, no I/O.
add_library(cdpr_core
  src/core/robot_model.cpp
  src/core/model_checks.cpp
  src/core/cable_robot.cpp
  src/core/inverse_kinematics.cpp
  src/core/forward_kinematics.cpp
  src/core/statics.cpp
  src/core/workspace.cpp
  src/core/trajectory.cpp
  src/core/drive_train.cpp
  src/core/drive_envelope.cpp
  src/core/dynamics.cpp
  src/core/rigid_body.cpp
  src/core/cable_plant.cpp
  src/core/winch_coupling.cpp
  src/core/winding.cpp
  src/core/robot_simulation.cpp
  src/core/disturbance.cpp
  src/core/simulator.cpp
  src/core/closed_loop.cpp
  src/core/cwu/winch_geometry.cpp
  src/core/cwu/cwu_kinematics.cpp
  src/core/cwu/cwu_dynamics.cpp
  src/core/pose.cpp
  src/core/cable_geometry.cpp
  src/core/tension_distribution.cpp
  src/core/pose_solver.cpp
  src/core/wrench_workspace.cpp
  src/core/parallel.cpp
  src/tracking/online_trajectory.cpp
  src/tracking/object_track.cpp
  src/tracking/tracker.cpp)
add_library(cdpr::core ALIAS cdpr_core)
set_target_properties(cdpr_core PROPERTIES EXPORT_NAME core)
cdpr_precompile(cdpr_core EIGEN)
target_compile_features(cdpr_core PUBLIC cxx_std_20)
target_include_directories(cdpr_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_link_libraries(cdpr_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE cdpr_warnings)

# Built-in model files, embedded so the binary works outside the repository.
include(cmake/embed.cmake)
cdpr_embed_files(OUTPUT ${PROJECT_BINARY_DIR}/generated/builtin_models.cpp
  NAMESPACE cdpr::internal SYMBOL kBuiltinModels
  FILES models/rscpr.yaml models/rfcpr.yaml models/cpr-a.yaml models/cpr-b.yaml
        models/cpr-c.yaml models/cpr-d.yaml models/cpr-a-two-cylinder.yaml
        models/ipanema1.yaml models/cogiro.yaml models/greenhouse.yaml)
cdpr_embed_files(OUTPUT ${PROJECT_BINARY_DIR}/generated/builtin_data.cpp
  NAMESPACE cdpr::internal SYMBOL kBuiltinData
  FILES data/motors.yaml data/actuator-catalogue.yaml)
cdpr_embed_files(OUTPUT ${PROJECT_BINARY_DIR}/generated/builtin_scenarios.cpp
  NAMESPACE cdpr::internal SYMBOL kBuiltinScenarios
  FILES scenarios/rscpr.yaml scenarios/rfcpr.yaml scenarios/cpr-a.yaml scenarios/cpr-b.yaml
        scenarios/cpr-c.yaml scenarios/cpr-d.yaml scenarios/cpr-a-two-cylinder.yaml
        scenarios/cpr-a-maxon.yaml scenarios/greenhouse.yaml scenarios/ipanema1.yaml
        scenarios/cogiro.yaml scenarios/track-player.yaml)
cdpr_embed_files(OUTPUT ${PROJECT_BINARY_DIR}/generated/builtin_choose_tasks.cpp
  NAMESPACE cdpr::internal SYMBOL kBuiltinChooseTasks
  FILES tasks/nominal-power-study.yaml)
cdpr_embed_files(OUTPUT ${PROJECT_BINARY_DIR}/generated/builtin_cwu_scenarios.cpp
  NAMESPACE cdpr::internal SYMBOL kBuiltinCwuScenarios
  FILES scenarios/cwu/seed-two-cylinder.yaml scenarios/cwu/standard-drum.yaml
        scenarios/cwu/spiral.yaml scenarios/cwu/multi-row.yaml scenarios/cwu/constant-drum.yaml)

# The HTML report inlines uPlot (from npm, web/node_modules) and its own script and styles; they
# are embedded here so the binary writes reports anywhere and nothing is fetched later.
set(CDPR_UPLOT ${PROJECT_SOURCE_DIR}/web/node_modules/uplot)
foreach(f dist/uPlot.iife.min.js dist/uPlot.min.css LICENSE package.json)
  if(NOT EXISTS ${CDPR_UPLOT}/${f})
    message(FATAL_ERROR "web/node_modules/uplot/${f} is missing: the HTML report inlines uPlot "
      "from web/node_modules. Run `npm ci --prefix web` (or `make deps`) and configure again.")
  endif()
endforeach()
cdpr_embed_files(OUTPUT ${PROJECT_BINARY_DIR}/generated/web_assets.cpp
  NAMESPACE cdpr::internal SYMBOL kWebAssets
  FILES ${CDPR_UPLOT}/dist/uPlot.iife.min.js ${CDPR_UPLOT}/dist/uPlot.min.css
        ${CDPR_UPLOT}/LICENSE ${CDPR_UPLOT}/package.json web/src/report.js web/src/report.css
        web/src/dom.js web/src/workspace3d.js web/src/workspace3d.css
  NAMES uPlot.iife.min.js uPlot.min.css uplot-LICENSE uplot-package.json report.js report.css
        dom.js workspace3d.js workspace3d.css)

# cdpr::io: model files (YAML in, YAML/JSON out).
add_library(cdpr_io
  src/io/strict_yaml.cpp
  src/io/model_yaml.cpp
  src/io/model_json.cpp
  src/io/builtin.cpp
  src/io/actuator_yaml.cpp
  src/io/actuator_catalogue.cpp
  src/io/scenario_yaml.cpp
  src/io/tracking_yaml.cpp
  src/io/cwu_scenario.cpp
  src/io/winch_yaml.cpp
  src/io/gear_yaml.cpp
  src/io/results.cpp
  src/io/robot_results.cpp
  src/io/scenario_run.cpp
  src/io/sweep_study.cpp
  src/io/sweep_run.cpp
  src/io/result_folder.cpp
  src/io/series_writer.cpp
  src/io/csv_table.cpp
  src/io/safe_text.cpp
  src/io/report.cpp
  src/io/report_png.cpp
  src/io/actuator_choice.cpp
  src/io/choose_task.cpp
  src/io/choose_report.cpp
  src/io/workspace_view.cpp
  src/io/choose_run.cpp
  src/io/workspace_results.cpp
  src/io/workspace_run.cpp
  ${PROJECT_BINARY_DIR}/generated/builtin_choose_tasks.cpp
  ${PROJECT_BINARY_DIR}/generated/web_assets.cpp
  ${PROJECT_BINARY_DIR}/generated/builtin_scenarios.cpp
  ${PROJECT_BINARY_DIR}/generated/builtin_cwu_scenarios.cpp
  ${PROJECT_BINARY_DIR}/generated/builtin_models.cpp
  ${PROJECT_BINARY_DIR}/generated/builtin_data.cpp)
add_library(cdpr::io ALIAS cdpr_io)
set_target_properties(cdpr_io PROPERTIES EXPORT_NAME io)
cdpr_precompile(cdpr_io EIGEN IO)
if(CDPR_BUILD_FUZZERS AND CDPR_FUZZ_COVERAGE STREQUAL "io")
  target_compile_options(cdpr_io PRIVATE -fsanitize=fuzzer-no-link)
endif()
# the embedded files are byte arrays: nothing to precompile
set_source_files_properties(${PROJECT_BINARY_DIR}/generated/builtin_choose_tasks.cpp
  ${PROJECT_BINARY_DIR}/generated/web_assets.cpp ${PROJECT_BINARY_DIR}/generated/builtin_scenarios.cpp
  ${PROJECT_BINARY_DIR}/generated/builtin_cwu_scenarios.cpp
  ${PROJECT_BINARY_DIR}/generated/builtin_models.cpp ${PROJECT_BINARY_DIR}/generated/builtin_data.cpp
  PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_compile_features(cdpr_io PUBLIC cxx_std_20)
target_include_directories(cdpr_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(cdpr_io PUBLIC cdpr_core nlohmann_json::nlohmann_json
  PRIVATE cdpr_yaml fmt::fmt-header-only Boost::headers ZLIB::ZLIB Threads::Threads cdpr_warnings)

# The command-line tool.
add_executable(cdprsim apps/cdprsim/main.cpp apps/cdprsim/commands.cpp
  apps/cdprsim/general_ik.cpp
  apps/cdprsim/simulate_command.cpp apps/cdprsim/cwu_command.cpp apps/cdprsim/report_command.cpp
  apps/cdprsim/demo_command.cpp apps/cdprsim/progress.cpp apps/cdprsim/interrupt.cpp
  apps/cdprsim/confirm.cpp
  apps/cdprsim/workspace_command.cpp apps/cdprsim/choose_command.cpp
  apps/cdprsim/sweep_command.cpp apps/cdprsim/track_command.cpp)
target_link_libraries(cdprsim PRIVATE cdpr_io CLI11::CLI11 fmt::fmt-header-only cdpr_warnings)
# The C++ runtime linked in: one shared library fewer to map and relocate at every start
# (no dependency needs libstdc++.so). The sanitized tree keeps the shared one.
if(NOT CDPR_SANITIZE)
  target_link_options(cdprsim PRIVATE -static-libstdc++ -static-libgcc)
endif()
cdpr_precompile(cdprsim EIGEN IO)

if(CDPR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CDPR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CDPR_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
