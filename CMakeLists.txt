cmake_minimum_required(VERSION 3.21)
project(dt3 VERSION 0.1.0 LANGUAGES C CXX)

if(TARGET dt3)
  return()
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(DT3_BUILD_TESTS "Build the dt3 tests" ${PROJECT_IS_TOP_LEVEL})
option(DT3_BUILD_CLI "Build the dt3 command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(DT3_BUILD_BENCH "Build the dt3 micro-benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(DT3_BUILD_PYTHON "Build the dt3 Python module (skipped if pybind11 or NumPy is missing)"
       ${PROJECT_IS_TOP_LEVEL})
option(DT3_SANITIZE "Sanitizers to build with: address,undefined or thread (empty: none)" "")
option(DT3_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz.sh)" OFF)

find_package(OpenMP REQUIRED)

# Warnings stay on a private interface target so consumers never inherit them.
add_library(dt3_warnings INTERFACE)
target_compile_options(dt3_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

if(DT3_SANITIZE)
  add_compile_options(-fsanitize=${DT3_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${DT3_SANITIZE})
endif()

add_subdirectory(src)
if(DT3_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(DT3_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DT3_BUILD_PYTHON)  # after enable_testing(): python/ registers its pytest files in CTest
  add_subdirectory(python)
endif()
if(DT3_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(DT3_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
