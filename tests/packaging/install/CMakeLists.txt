# SPDX-License-Identifier: MIT
# An external consumer of an installed librcpack: find_package(rcpack).
cmake_minimum_required(VERSION 3.18)
project(rcpack_consumer LANGUAGES C)
find_package(rcpack 0.1 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE rcpack::rcpack m)
message(STATUS "rcpack ${rcpack_VERSION}; Fortran module source: ${rcpack_FORTRAN_MODULE_SOURCE}")
