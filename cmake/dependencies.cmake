# Every dependency is a Debian package found with find_package; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(fmt 9 REQUIRED)
# header-only: Boost.Odeint (and boost/crc.hpp in the tests, an independent CRC-32)
find_package(Boost 1.74 REQUIRED)
find_package(ZLIB REQUIRED)  # crc32 of the result series
find_package(Threads REQUIRED)  # the result series is written on a thread of its own
find_package(TBB REQUIRED)  # oneTBB (libtbb-dev): the workspace grid on all cores

# yaml-cpp 0.7 exports the bare target `yaml-cpp`; 0.8 added the namespaced one.
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp INTERFACE IMPORTED)
  target_link_libraries(yaml-cpp::yaml-cpp INTERFACE yaml-cpp)
endif()
