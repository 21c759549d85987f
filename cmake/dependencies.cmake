# Every dependency is a Debian package found with find_package; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(fmt 9 REQUIRED)
# header-only: Boost.Odeint (and boost/crc.hpp in the tests, an independent CRC-32)
find_package(Boost 1.74 REQUIRED)
# Where Debian ships a static library too (yaml-cpp, zlib; fmt is used header-only), cdprsim
# links it: every shared library costs a process about 0.3-0.5 ms to map and relocate on a
# small VM, and at 300x a `cdprsim simulate` of the paper case has 11.7 ms in all (issue 10).
option(CDPR_STATIC_DEPS "Link yaml-cpp and zlib statically where the static library exists" ON)
if(CDPR_STATIC_DEPS)
  set(ZLIB_USE_STATIC_LIBS ON)
endif()
find_package(ZLIB REQUIRED)  # crc32 of the result series
find_package(Threads REQUIRED)  # the result series is written on a thread of its own

# yaml-cpp 0.7 exports the bare target `yaml-cpp` (the shared library); 0.8 added the
# namespaced one. cdpr_yaml is the one the project links: libyaml-cpp.a when it is there.
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp INTERFACE IMPORTED)
  target_link_libraries(yaml-cpp::yaml-cpp INTERFACE yaml-cpp)
endif()
add_library(cdpr_yaml INTERFACE)
find_library(CDPR_YAML_CPP_STATIC NAMES libyaml-cpp.a)
if(CDPR_STATIC_DEPS AND CDPR_YAML_CPP_STATIC)
  get_target_property(_cdpr_yaml_includes yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
  if(_cdpr_yaml_includes)
    target_include_directories(cdpr_yaml SYSTEM INTERFACE ${_cdpr_yaml_includes})
  endif()
  target_link_libraries(cdpr_yaml INTERFACE ${CDPR_YAML_CPP_STATIC})
else()
  target_link_libraries(cdpr_yaml INTERFACE yaml-cpp::yaml-cpp)
endif()
