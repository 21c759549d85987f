# Precompiled headers: the standard, Eigen, fmt and nlohmann/json headers that most sources
# include are parsed once per target instead of once per source. CI compiles the project three
# times (Release, sanitizers, fuzzers). Measured per source (user + sys CPU, g++ 12, Release):
# report.cpp 28 -> 18 s, commands.cpp 21.7 -> 18.5 s, sweep_study.cpp 15.1 -> 12.9 s,
# scenario_io_test.cpp 9.2 -> 8.3 s; cable_plant.cpp (optimiser-bound) 39.7 s either way. Local
# builds with ccache may prefer -DCDPR_PCH=OFF (ccache caches a PCH build only with its
# pch_defines,time_macros sloppiness).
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
