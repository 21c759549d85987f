# Warning set for the project's own targets (not applied to dependencies).
add_library(cdpr_warnings INTERFACE)
target_compile_options(cdpr_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
  -Wnon-virtual-dtor -Woverloaded-virtual -Wimplicit-fallthrough -Wdouble-promotion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # g++ 12 raises false positives inside Eigen's fixed-size expressions at -O2 (clang has
  # neither option).
  target_compile_options(cdpr_warnings INTERFACE -Wno-maybe-uninitialized -Wno-array-bounds)
endif()
