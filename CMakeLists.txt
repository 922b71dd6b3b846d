# SPDX-License-Identifier: MIT
# 3.21: PROJECT_IS_TOP_LEVEL (Debian 12 has 3.25).
cmake_minimum_required(VERSION 3.21)
# C++ only: the library (libsrc/, capi/) is C++17 behind a C header. C is
# enabled below for what is written in C: the command line and the tests.
project(rcpack VERSION 0.1.0 LANGUAGES CXX)

# ---- Options ----------------------------------------------------------------
# What is built besides the library: on when rcpack is the top-level project
# (the README's commands build everything), off as a subproject
# (add_subdirectory: the library alone). A library-only build
# (-DRCPACK_BUILD_CLI=OFF -DRCPACK_BUILD_BENCHMARKS=OFF -DRCPACK_BUILD_TESTS=OFF)
# needs a C++ compiler, CMake and Boost, nothing else (.ci/run checks it).
#   RCPACK_BUILD_CLI: the rcpack command line (C; cJSON required, MPI if found).
#   RCPACK_BUILD_BENCHMARKS: the programs of bench/ (table1, the main job).
#   RCPACK_BUILD_TESTS: the CTest suite (GTest, Python 3; needs the CLI; the
#     tests of bench/fig6 are skipped without the benchmarks).
# RCPACK_SANITIZE: a -fsanitize= list for every target (.ci/run builds with
# address,undefined and with thread). RCPACK_EXTENDED_TESTS: the tests and
# bench/stiff against the extended-precision reference (quad-precision
# templates that compile slowly; the sanitizer builds turn them off).
# RCPACK_WITH_GSL: the composition optimizer where GSL is found.
# RCPACK_LONG_TESTS: register the long tests (CTest label long).
option(RCPACK_BUILD_CLI "Build the rcpack command line (needs cJSON)" ${PROJECT_IS_TOP_LEVEL})
option(RCPACK_BUILD_BENCHMARKS "Build the benchmark programs (bench/)" ${PROJECT_IS_TOP_LEVEL})
option(RCPACK_BUILD_TESTS "Build the CTest suite (tests/; needs GTest, Python 3 and the CLI)" ${PROJECT_IS_TOP_LEVEL})
set(RCPACK_SANITIZE "" CACHE STRING "-fsanitize= list for every target (empty: none)")
option(RCPACK_EXTENDED_TESTS "Build the tests against the extended-precision reference" ON)
option(RCPACK_WITH_GSL "Build the composition optimizer if GSL is found" ON)
option(RCPACK_LONG_TESTS "Register the long tests (CTest label long)" OFF)
if(RCPACK_BUILD_TESTS AND NOT RCPACK_BUILD_CLI)
  message(FATAL_ERROR "rcpack: the tests run the command line: configure with -DRCPACK_BUILD_CLI=ON, "
    "or without the tests (-DRCPACK_BUILD_TESTS=OFF)")
endif()
if(RCPACK_BUILD_CLI OR RCPACK_BUILD_TESTS)
  enable_language(C)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
# Release by default, when rcpack is the top-level project (a parent
# project's build type is its own).
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(RCPACK_SANITIZE)
  add_compile_options(-fsanitize=${RCPACK_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RCPACK_SANITIZE})
  add_compile_definitions(RCPACK_NO_TARGET_CLONES)
endif()

# No FMA contraction anywhere: AVX-512 has FMA, which rounds differently,
# and the kernels' inline code is compiled into the C layer and the tests
# too; rods and phi are then the same bits on every CPU.
add_compile_options(-ffp-contract=off)

find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math
set(RCPACK_TOP ${CMAKE_CURRENT_SOURCE_DIR})
include(cmake/sources.cmake)

# ---- The kernels (libsrc/): no I/O, no public header -------------------------
# A static library, linked into the shared one and into white-box tests.
add_library(rcpack_core STATIC ${RCPACK_KERNEL_SOURCES})
target_include_directories(rcpack_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/libsrc)
target_link_libraries(rcpack_core PUBLIC Boost::headers)
# -fno-math-errno: the kernels never read errno, and sqrt then vectorises
# (the quantile tables' interpolation variable).
target_compile_options(rcpack_core PRIVATE -Wall -Wextra -fno-math-errno)

# ---- The composition optimizer (needs GSL) ------------------------------------
# Linked into librcpack only when GSL is found; otherwise rcp_optimize_shares
# is still exported (one symbol set for every build) and returns
# RCP_EUNSUPPORTED. A static libgsl (Debian's is PIC) is preferred: it becomes
# a private copy inside librcpack (the version script hides its symbols), so
# switching its error handler off cannot touch a caller's own GSL.
set(RCPACK_HAVE_GSL OFF)
if(RCPACK_WITH_GSL)
  find_package(GSL 2.0)
  if(GSL_FOUND)
    set(RCPACK_HAVE_GSL ON)
    find_library(RCPACK_GSL_STATIC NAMES libgsl.a)
    add_library(rcpack_design STATIC ${RCPACK_DESIGN_SOURCES})
    target_include_directories(rcpack_design PRIVATE ${GSL_INCLUDE_DIRS})
    if(RCPACK_GSL_STATIC)
      # libgslcblas.a is not PIC on Debian: CBLAS stays shared (it has no
      # error handler or other state of its own).
      target_link_libraries(rcpack_design PUBLIC rcpack_core ${RCPACK_GSL_STATIC} GSL::gslcblas m)
      message(STATUS "rcpack: optimizer with a private static GSL (${RCPACK_GSL_STATIC})")
    else()
      target_link_libraries(rcpack_design PUBLIC rcpack_core GSL::gsl)
      message(STATUS "rcpack: optimizer with the shared GSL (no static libgsl found)")
    endif()
    target_compile_options(rcpack_design PRIVATE -Wall -Wextra)
  else()
    message(STATUS "rcpack: GSL not found: rcp_optimize_shares returns RCP_EUNSUPPORTED")
  endif()
endif()
# The terms of this build (NOTICE): the rcpack sources are MIT; a library
# linked with GSL (GPL-3.0-or-later), and a program linked with it, is
# distributed under the GPL's terms as a whole. rcpack.pc and the CMake
# package say which.
if(RCPACK_HAVE_GSL)
  set(RCPACK_BUILD_LICENSE "GPL-3.0-or-later as a whole (linked with GSL; the rcpack sources are MIT)")
else()
  set(RCPACK_BUILD_LICENSE "MIT (no GSL)")
endif()
message(STATUS "rcpack: license of this build: ${RCPACK_BUILD_LICENSE}")

# ---- librcpack.so: the C API (capi/) ------------------------------------------
add_library(rcpack SHARED ${RCPACK_CAPI_SOURCES})
target_include_directories(rcpack PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rcpack PRIVATE rcpack_core)
if(RCPACK_HAVE_GSL)
  target_link_libraries(rcpack PRIVATE rcpack_design)
  set_source_files_properties(${RCPACK_TOP}/capi/design.cpp PROPERTIES COMPILE_DEFINITIONS RCPACK_HAVE_GSL=1)
endif()
target_compile_options(rcpack PRIVATE -Wall -Wextra)
set_target_properties(rcpack PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# Export only the rcp_* functions of include/rcpack.h: hidden visibility by
# default (capi/capi_util.hpp re-enables it for the header) and a version
# script. -g: DWARF of the C layer, which abidiff needs to compare types
# (with source paths relative to the checkout, so that builds match).
set(rcpack_static_parts rcpack_core)
if(RCPACK_HAVE_GSL)
  list(APPEND rcpack_static_parts rcpack_design)
endif()
set_target_properties(${rcpack_static_parts} PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(${rcpack_static_parts} rcpack PROPERTIES
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(rcpack PRIVATE -g "-ffile-prefix-map=${CMAKE_CURRENT_SOURCE_DIR}/=")
# The version script and --no-undefined are options of the GNU-style
# linkers (GNU ld, gold, lld on ELF): used where the linker takes them.
# Elsewhere (Apple's ld64, for one) hidden visibility alone keeps the
# exports to the rcp_* functions.
include(CheckLinkerFlag)
set(rcpack_map ${CMAKE_CURRENT_SOURCE_DIR}/capi/rcpack.map)
check_linker_flag(CXX "LINKER:--version-script=${rcpack_map}" RCPACK_LINKER_VERSION_SCRIPT)
check_linker_flag(CXX "LINKER:--no-undefined" RCPACK_LINKER_NO_UNDEFINED)
if(RCPACK_LINKER_VERSION_SCRIPT)
  target_link_options(rcpack PRIVATE "LINKER:--version-script=${rcpack_map}")
  set_property(TARGET rcpack APPEND PROPERTY LINK_DEPENDS ${rcpack_map})
else()
  message(STATUS "rcpack: the linker takes no version script: exports by visibility alone")
endif()
if(RCPACK_LINKER_NO_UNDEFINED)
  target_link_options(rcpack PRIVATE "LINKER:--no-undefined")
endif()

# ---- The command line, install, benchmarks, tests -----------------------------
if(RCPACK_BUILD_CLI)
  add_subdirectory(cli)
endif()
include(cmake/install.cmake)  # library, header, Fortran source, Julia module, CLI, pkg-config, CMake package
if(RCPACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(RCPACK_BUILD_TESTS)
  include(CTest)
  add_subdirectory(tests)
endif()
