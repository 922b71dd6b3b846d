# SPDX-License-Identifier: MIT
# CTest subproject_library_only: a tiny outer project that takes rcpack in
# with add_subdirectory, as a project vendoring it would, and links its C
# program (tests/packaging/install/consumer.c) to the target rcpack. As a
# subproject rcpack builds its library alone: RCPACK_BUILD_CLI,
# RCPACK_BUILD_BENCHMARKS and RCPACK_BUILD_TESTS default to OFF.
# test_subproject.cmake configures, checks the targets and builds it.
cmake_minimum_required(VERSION 3.21)
project(rcpack_outer LANGUAGES C)
if(NOT RCPACK_SOURCE_DIR)
  message(FATAL_ERROR "give -DRCPACK_SOURCE_DIR=<the rcpack checkout>")
endif()
add_subdirectory(${RCPACK_SOURCE_DIR} rcpack)
add_executable(outer ${CMAKE_CURRENT_SOURCE_DIR}/../install/consumer.c)
target_link_libraries(outer PRIVATE rcpack m)
