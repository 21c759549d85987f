# Precompiled headers: the standard, Eigen, fmt and nlohmann/json headers that most sources
# include are parsed once per target instead of once per source. Parsing was about half of the
# compile time of an I/O source (report.cpp: 42 s of CPU without, 18 s with; docs/validation.md
# sec. 5), and CI compiles the project three times (Release, sanitizers, fuzzers).
option(CDPR_PCH "Precompile the common headers of each target" ON)

set(CDPR_PCH_STD <algorithm> <array> <cmath> <cstdint> <filesystem> <fstream> <functional>
  <limits> <map> <memory> <optional> <set> <span> <string> <string_view> <vector>)

# cdpr_precompile(TARGET [EIGEN] [IO] [GTEST]): the standard headers, plus Eigen, plus fmt and
# nlohmann/json, plus GoogleTest/GoogleMock.
function(cdpr_precompile target)
  if(NOT CDPR_PCH)
    return()
  endif()
  cmake_parse_arguments(ARG "EIGEN;IO;GTEST" "" "" ${ARGN})
  set(headers ${CDPR_PCH_STD})
  if(ARG_EIGEN)
    list(APPEND headers <Eigen/Dense>)
  endif()
  if(ARG_IO)
    list(APPEND headers <fmt/format.h> <nlohmann/json.hpp>)
  endif()
  if(ARG_GTEST)
    list(APPEND headers <gmock/gmock.h> <gtest/gtest.h>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()
