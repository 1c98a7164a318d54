cmake_minimum_required(VERSION 3.25)
project(hstdyn VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Dynamics of a high-speed train with a local fault in an axle bearing")

set(HSTDYN_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(HSTDYN_TOP_LEVEL ON)
endif()

option(HSTDYN_WERROR "Treat compiler warnings as errors" OFF)
option(HSTDYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HSTDYN_BUILD_TESTS "Build the test suite" ${HSTDYN_TOP_LEVEL})
option(HSTDYN_BUILD_APPS "Build the hstdyn command" ${HSTDYN_TOP_LEVEL})
option(HSTDYN_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ${HSTDYN_TOP_LEVEL})
option(HSTDYN_REQUIRE_ALL_TESTS "Fail to configure when a test cannot be registered (Python, Slurm)" OFF)
option(HSTDYN_FUZZ "Build the libFuzzer targets in fuzz/ (clang, with HSTDYN_SANITIZE)" OFF)
option(HSTDYN_PCH "Precompile the standard, Eigen and GoogleTest headers most files include (faster builds)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/HstdynOptions.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
include(cmake/HstdynSundials.cmake)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of a sweep run's identity
find_package(Threads REQUIRED)

if(HSTDYN_BUILD_APPS)
  find_package(CLI11 2.1 REQUIRED)
  # The serial library: Debian also ships an MPI one that the data-set export does not need.
  set(HDF5_PREFER_PARALLEL FALSE)
  enable_language(C)  # FindHDF5 checks its C library with a C compiler
  find_package(HDF5 1.10 REQUIRED COMPONENTS C)
endif()

add_subdirectory(src)

if(HSTDYN_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(HSTDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HSTDYN_FUZZ)
  add_subdirectory(fuzz)
endif()

if(HSTDYN_BUILD_BENCH)
  find_package(benchmark 1.7 QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()

include(cmake/HstdynInstall.cmake)
