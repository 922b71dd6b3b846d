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

add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
