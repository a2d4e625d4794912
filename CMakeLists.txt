cmake_minimum_required(VERSION 3.22)
project(uavsim VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UAVSIM_WERROR "Treat warnings as errors" OFF)
option(UAVSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UAVSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(UAVSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(UAVSIM_BUILD_PYTHON "Build the Python module (needs pybind11-dev and python3-dev)" ON)
if(UAVSIM_BUILD_PYTHON)
  # The libraries are linked into the module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
option(UAVSIM_FUZZ "Build only the libFuzzer harnesses of the loaders (clang; tools/fuzz.sh)" OFF)
# A sanitizer build with clang builds the harnesses too, so CI compiles the libraries once for
# the unit tests under the sanitizers and for fuzzing.
if(UAVSIM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(UAVSIM_FUZZ_HARNESSES ON)
endif()

# No -march=native: it changes Eigen's alignment against the packaged libfcl.
add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O3 reports std::string copies as overlapping memcpy (GCC bug 105329) and, once
  # <string> comes from a precompiled header, string concatenations as out-of-bounds or
  # oversized memcpy; the sanitizer stage checks bounds at run time.
  add_compile_options(-Wno-restrict -Wno-stringop-overflow -Wno-array-bounds)
endif()
if(UAVSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(UAVSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  if(UAVSIM_FUZZ_HARNESSES)
    # Edge counters for libFuzzer's coverage; without -fsanitize=fuzzer-no-link's comparison
    # tracing, which would slow the unit tests' hot loops several times over.
    add_compile_options(-fsanitize-coverage=inline-8bit-counters,pc-table)
  endif()
  # GCC documents -Wmaybe-uninitialized as unreliable under the sanitizers (false positives
  # inside libstdc++'s <regex>); the Release build keeps it as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)  # double precision
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)  # COIN-OR Clp: the MPC's QP (control/)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx>=2.7)  # uavsim tune's optimiser (sim/tune)
pkg_check_modules(UTF8PROC REQUIRED IMPORTED_TARGET libutf8proc)  # names in NFC (sim/scenario)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ccd REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(assimp 5 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ompl 1.5 REQUIRED)  # OMPL_INCLUDE_DIR (no imported target)
find_package(octomap 1.9 REQUIRED)  # octomap, octomath (the online map, sim/mapping)
find_package(nanoflann 1.4 REQUIRED)  # header-only KD-tree: a large grid's distance field
find_package(embree 3.13 REQUIRED)  # the range sensor's ray casting (sim/physics)
find_package(muparser 2.3 REQUIRED CONFIG)  # uavsim tune's objective expressions (sim/tune)
# libompl.so alone, as uavsim::ompl: it carries its own dependencies.
include(cmake/uavsimOmpl.cmake)
find_package(Threads REQUIRED)

# Shared data that tests read in place (never copied into the project).
set(UAVSIM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the checkout")

include(GNUInstallDirs)

# The version and git commit, written at every build (the commit moves without a re-configure).
set(UAVSIM_VERSION_SOURCE "${PROJECT_BINARY_DIR}/generated/uavsim_version.cc")
add_custom_target(uavsim_version_source
  BYPRODUCTS "${UAVSIM_VERSION_SOURCE}"
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${UAVSIM_VERSION_SOURCE}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  COMMENT "uavsim version and git commit" VERBATIM)
# Eigen's and the standard headers parsed once per library or test suite, not once per source
# (about a third of a source's compile time); worth its own build from four sources on.
option(UAVSIM_PCH "Precompile the common headers of each library and test suite" ON)
set(UAVSIM_PCH_HEADERS <Eigen/Core> <Eigen/Geometry> <algorithm> <cmath> <cstdint> <limits>
    <memory> <optional> <sstream> <stdexcept> <string> <vector>)
function(uavsim_precompile target)  # ARGN: more headers for this target
  get_target_property(sources ${target} SOURCES)
  list(LENGTH sources source_count)
  if(UAVSIM_PCH AND source_count GREATER_EQUAL 4)
    target_precompile_headers(${target} PRIVATE ${UAVSIM_PCH_HEADERS} ${ARGN})
  endif()
endfunction()

if(UAVSIM_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(control)
add_subdirectory(planning)
add_subdirectory(sim)
add_subdirectory(apps)
include(cmake/install.cmake)
include(cmake/package.cmake)

if(UAVSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UAVSIM_FUZZ_HARNESSES)
  add_subdirectory(tests/fuzz)
endif()
if(UAVSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
