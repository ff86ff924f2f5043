# spheropoly: spheropolytopes for YADE (Galindo-Torres et al., Phys. Rev. E 79, 060301, 2009).
#
# Two parts, built by one tree:
#   * the geometry kernel (pkg/spheropoly/kernel): header-only, Eigen only, tested alone;
#   * the YADE plugin (pkg/spheropoly/*.cpp) and the Python module (py/), compiled against the
#     source tree of the YADE release they load into, with that build's own compile definitions.
#
# Cache variables:
#   YADE_SOURCE_DIR  YADE source tree (trunk-<version>)            -- required for the plugin
#   YADE_BUILD_DIR   the build tree that compiled that YADE         -- required for the plugin
#   YADE_PREFIX      the install prefix of that YADE                 -- required for the plugin
#   SPHEROPOLY_PLUGIN      build the YADE plugin (ON)
#   SPHEROPOLY_TESTS       build the kernel unit tests (ON)
#   SPHEROPOLY_BENCHMARKS  build the kernel micro-benchmarks (OFF; needs Google Benchmark)
cmake_minimum_required(VERSION 3.16)
project(spheropoly LANGUAGES CXX)

option(SPHEROPOLY_PLUGIN "Build the YADE plugin" ON)
option(SPHEROPOLY_TESTS "Build the kernel unit tests" ON)
option(SPHEROPOLY_BENCHMARKS "Build the kernel micro-benchmarks" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The header-only kernel: no YADE include, Eigen only.
add_library(spheropoly_kernel INTERFACE)
target_include_directories(spheropoly_kernel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/pkg)
target_link_libraries(spheropoly_kernel INTERFACE Eigen3::Eigen)

if(SPHEROPOLY_TESTS)
  enable_testing()
  add_subdirectory(tests/kernel)
endif()
if(SPHEROPOLY_BENCHMARKS)
  add_subdirectory(benchmarks/kernel)
endif()
if(SPHEROPOLY_PLUGIN)
  include(cmake/YadeTarget.cmake)
  add_subdirectory(pkg/spheropoly)
endif()
