cmake_minimum_required(VERSION 3.25)
project(stabgeom VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact verification of claims about the geometry of stability domains")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STABGEOM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(STABGEOM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(STABGEOM_BUILD_FUZZ "Build the libFuzzer targets (clang only; see fuzz/)" OFF)
option(STABGEOM_UNITY_BUILD "Compile the built-in catalogue and each test program as one unit (CPU: about a third)" ON)
option(STABGEOM_ASSERTIONS "Keep assertions (CGAL's, Boost's, assert()) in Release builds; tools/test.sh's tree has them" OFF)
option(STABGEOM_BUILD_PYTHON "Build the Python module (pybind11; python/), where pybind11 and Python's headers are found" ON)
set(STABGEOM_SANITIZE "" CACHE STRING
    "Comma-separated sanitizers for every target, e.g. address,undefined")

# The tests' Release tree (tools/test.sh) keeps assertions, so that the full-scale pass
# checks CGAL's preconditions too, not only the sanitizer pass at a tenth of the cases.
# Eigen's per-coefficient range checks stay off (EIGEN_NO_DEBUG): they would slow the
# margins' eigenvalue loops several times over for checks of our own fixed-size indexing.
# Measured: verify --all costs 113 s of CPU instead of 89 with them.
if(STABGEOM_ASSERTIONS)
  string(REGEX REPLACE "(^| )-DNDEBUG( |$)" " " CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
  add_compile_definitions(EIGEN_NO_DEBUG)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(STABGEOM_SANITIZE)
  add_compile_options(-fsanitize=${STABGEOM_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  # Not position-independent: a PIE stabgeom carries 1.6 million relative relocations
  # (CGAL's and the sanitizers' tables), which the loader applied at every start, about
  # 0.2 of the 0.65 s that each process of the sanitizer pass took before its first line.
  add_link_options(-fsanitize=${STABGEOM_SANITIZE} -no-pie)
endif()
# Under the sanitizers, units that cost far more to compile than their code costs the tests
# at run time compile at -O0 (the rest of the libraries stay at the build's -O1): the CLI's
# options and output, the report writers, the claim-file parser, and the three CGAL units
# (geom/CMakeLists.txt). Every check stays; -O0 hides none. bench/README.md has the numbers.
set(STABGEOM_SANITIZE_O0 "")
if(STABGEOM_SANITIZE)
  set(STABGEOM_SANITIZE_O0 -O0)
endif()
# Every executable of an AddressSanitizer build gets tools/lsan_startup.cpp: LeakSanitizer
# then ignores what shared libraries allocate in their own initialisation (libcln's leak in
# every process, which cost 0.16 s of symbolisation at each exit).
set(STABGEOM_LSAN_STARTUP "")
if(STABGEOM_SANITIZE MATCHES "address")
  set(STABGEOM_LSAN_STARTUP ${PROJECT_SOURCE_DIR}/tools/lsan_startup.cpp)
endif()

# The Python module links the libraries into a shared object: they are compiled
# position-independent (as Debian's default PIE executables nearly are). Not under the
# sanitizers, which would need the interpreter preloaded with them.
if(STABGEOM_SANITIZE)
  set(STABGEOM_BUILD_PYTHON OFF)
endif()
if(STABGEOM_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(cmake/Dependencies.cmake)
include(cmake/Version.cmake)

# Warnings for our own targets only.
add_library(stabgeom_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives inside std::string's operator+ (GCC PR 105329).
# -Werror=switch: a switch over a closed enum (a built-in of the claim language, a Method, a
# root region's decomposition) that misses a value does not compile.
target_compile_options(stabgeom_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror=switch
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

add_subdirectory(geom)
add_subdirectory(aero)
add_subdirectory(proofs)
add_subdirectory(reports)
add_subdirectory(run)
add_subdirectory(cli)
add_subdirectory(tools)
if(STABGEOM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/Install.cmake)

if(STABGEOM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STABGEOM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(STABGEOM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STABGEOM_BUILD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_subdirectory(fuzz)
endif()
