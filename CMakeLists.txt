cmake_minimum_required(VERSION 3.20)
project(sccmix VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Computational proportioning and flow simulation of self-compacting concrete")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SCCMIX_BUILD_TESTS "Build the test suite" ON)
option(SCCMIX_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SCCMIX_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# nlopt.hpp (libnlopt-cxx-dev) is a header-only C++ wrapper over NLopt::nlopt
find_package(NLopt REQUIRED CONFIG)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

include(cmake/Warnings.cmake)

# Where the executable finds data/ when no --data-dir is given: next to the
# binary's install prefix first, then the source tree (for a build tree).
set(SCCMIX_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(app)

if(SCCMIX_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SCCMIX_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(SCCMIX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
