cmake_minimum_required(VERSION 3.18)
project(rcpack VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math

# Sanitizer builds (issue 7, .ci/run): e.g. -DRCPACK_SANITIZE=address,undefined
# or =thread applies to every target of this build.
set(RCPACK_SANITIZE "" CACHE STRING "-fsanitize= list for every target (empty: none)")
if(RCPACK_SANITIZE)
  add_compile_options(-fsanitize=${RCPACK_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RCPACK_SANITIZE})
  add_compile_definitions(RCPACK_NO_TARGET_CLONES)
endif()
# Tests and bench/stiff against the extended-precision reference: its
# quad-precision templates compile slowly, so sanitizer builds turn it off.
option(RCPACK_EXTENDED_TESTS "Build the tests against the extended-precision reference" ON)

# The kernels (no I/O, no C API), linked into the shared library and into
# white-box tests.
add_library(rcpack_core STATIC
  libsrc/component.cpp
  libsrc/distribution.cpp
  libsrc/lognormal_rod_cdf.cpp
  libsrc/rod_cdf.cpp
  libsrc/quantile.cpp
  libsrc/mono_quantile.cpp
  libsrc/quantile_table.cpp
  libsrc/rod_generator.cpp
  libsrc/packer.cpp
  libsrc/rod_packing.cpp)
target_include_directories(rcpack_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/libsrc)
target_link_libraries(rcpack_core PUBLIC Boost::headers)
set_target_properties(rcpack_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(rcpack_core PRIVATE -Wall -Wextra)

add_library(rcpack SHARED capi/rcpack_capi.cpp)
target_include_directories(rcpack PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rcpack PRIVATE rcpack_core)
target_compile_options(rcpack PRIVATE -Wall -Wextra)
set_target_properties(rcpack PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# ---- Issue 6: rod positions, symbol hygiene, CLI, install -------------------
# Rod positions: an independent kernel and its extern "C" wrapper.
target_sources(rcpack_core PRIVATE libsrc/packer_positions.cpp)
target_sources(rcpack PRIVATE capi/rcpack_positions.cpp)
# Export only the rcp_* functions of include/rcpack.h: hidden visibility by
# default (capi/capi_util.hpp re-enables it for the header) and a version
# script. -g: DWARF of the C layer, which abidiff needs to compare types
# (with source paths relative to the checkout, so that builds match).
set_target_properties(rcpack_core rcpack PROPERTIES
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(rcpack PRIVATE -g "-ffile-prefix-map=${CMAKE_CURRENT_SOURCE_DIR}/=")
target_link_options(rcpack PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/capi/rcpack.map" "LINKER:--no-undefined")
set_property(TARGET rcpack APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/rcpack.map)
# The command line (cli/), and cmake --install: library, header, Fortran
# source, Julia module, CLI, pkg-config file and CMake package (cmake/).
add_subdirectory(cli)
include(cmake/install.cmake)
# ---- end of issue 6 section --------------------------------------------------

# ---- Issue 9: inverse design (optimizer, viscosity) ---------------------------
# rcp_kd_viscosity needs nothing; rcp_optimize_shares needs GSL (multimin).
# The optimizer kernel (libsrc/design.cpp) is a static library linked into
# librcpack only when GSL is found; otherwise rcp_optimize_shares is still
# exported (one symbol set for every build) and returns RCP_EUNSUPPORTED.
# A static libgsl (Debian's libgsl.a is PIC) is preferred: it becomes a
# private copy inside librcpack (the version script hides its symbols), so
# switching its error handler off cannot touch a caller's own GSL.
target_sources(rcpack_core PRIVATE libsrc/viscosity.cpp)
target_sources(rcpack PRIVATE capi/rcpack_design.cpp)
option(RCPACK_WITH_GSL "Build the composition optimizer if GSL is found" ON)
set(RCPACK_HAVE_GSL OFF)
if(RCPACK_WITH_GSL)
  find_package(GSL 2.0)
  if(GSL_FOUND)
    set(RCPACK_HAVE_GSL ON)
    find_library(RCPACK_GSL_STATIC NAMES libgsl.a)
    add_library(rcpack_design STATIC libsrc/design.cpp)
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
    set_target_properties(rcpack_design PROPERTIES POSITION_INDEPENDENT_CODE ON
      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    target_compile_options(rcpack_design PRIVATE -Wall -Wextra)
    target_link_libraries(rcpack PRIVATE rcpack_design)
    set_source_files_properties(capi/rcpack_design.cpp PROPERTIES COMPILE_DEFINITIONS RCPACK_HAVE_GSL=1)
  else()
    message(STATUS "rcpack: GSL not found: rcp_optimize_shares returns RCP_EUNSUPPORTED")
  endif()
endif()
# ---- end of issue 9 section --------------------------------------------------

# ---- Issue 8: measured and parametric distributions -------------------------
# Tables, samples, power law, Rosin-Rammler, truncated Gaussian (libsrc/shape.*,
# special functions libsrc/special.*) and their extern "C" layer.
target_sources(rcpack_core PRIVATE libsrc/shape.cpp libsrc/special.cpp libsrc/psd_text.cpp)
target_sources(rcpack PRIVATE capi/rcpack_psd.cpp capi/rcpack_psd_file.cpp)
# ---- end of issue 8 section --------------------------------------------------

# ---- Issue 5: error control (rcp_phi_converged, component rods, Eq. 27) ----
target_sources(rcpack_core PRIVATE libsrc/convergence.cpp)
target_sources(rcpack PRIVATE capi/rcpack_convergence.cpp)
# ---- end of issue 5 section --------------------------------------------------

add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
