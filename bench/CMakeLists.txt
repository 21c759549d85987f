# Micro-benchmarks of the real-time kernels (IK, Jacobian, FK, statics).
find_package(benchmark REQUIRED)

# Own main(): the models are loaded once there and each benchmark is registered per model.
add_executable(cdpr_bench kinematics_bench.cpp dynamics_bench.cpp cwu_bench.cpp series_bench.cpp
  general_bench.cpp workspace_bench.cpp sweep_bench.cpp tracking_bench.cpp)
target_link_libraries(cdpr_bench PRIVATE cdpr_io benchmark::benchmark cdpr_warnings)
# the test robots of tests/test_support (header-only), shared with the tests
target_include_directories(cdpr_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
cdpr_precompile(cdpr_bench EIGEN IO)
