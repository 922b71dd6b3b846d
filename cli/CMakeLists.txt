# SPDX-License-Identifier: MIT
# The rcpack command line: C11 (for the lifetime of temporaries: num(x).s is
# passed to printf), sees only include/rcpack.h, links the shared
# library. The argument parser is its own library so tests and the fuzzers
# (tests/fuzz) can drive cli_parse() directly. Built with RCPACK_BUILD_CLI
# (the top-level CMakeLists.txt): only then are cJSON and MPI looked for.
find_package(Threads REQUIRED)
include(GNUInstallDirs)

add_library(rcpack_cli_args STATIC ${RCPACK_CLI_PARSER_SOURCES})
target_include_directories(rcpack_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcpack_cli_args PUBLIC rcpack m)
target_compile_options(rcpack_cli_args PRIVATE -Wall -Wextra -pedantic)
set_target_properties(rcpack_cli_args PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)

# rcpack batch reads JSON Lines with cJSON (Debian: libcjson-dev), and
# with MPI (optional) shares its jobs among the ranks of mpirun.
find_package(cJSON)
if(NOT cJSON_FOUND)
  message(FATAL_ERROR "rcpack: the command line needs cJSON (Debian: apt-get install libcjson-dev); "
    "without it, configure with -DRCPACK_BUILD_CLI=OFF -DRCPACK_BUILD_TESTS=OFF (the library alone)")
endif()
find_package(MPI COMPONENTS C)
add_executable(rcpack_cli ${RCPACK_CLI_SOURCES})
target_link_libraries(rcpack_cli PRIVATE rcpack_cli_args rcpack Threads::Threads ${CJSON_LIBRARIES})
target_include_directories(rcpack_cli PRIVATE ${CJSON_INCLUDE_DIRS})
if(MPI_C_FOUND)
  target_link_libraries(rcpack_cli PRIVATE MPI::MPI_C)
  target_compile_definitions(rcpack_cli PRIVATE RCPACK_WITH_MPI=1)
endif()
target_compile_options(rcpack_cli PRIVATE -Wall -Wextra -pedantic)
# Installed, it finds the library relative to itself ($ORIGIN on ELF,
# @loader_path on Apple).
if(APPLE)
  set(rcpack_cli_origin "@loader_path")
else()
  set(rcpack_cli_origin "$ORIGIN")
endif()
set_target_properties(rcpack_cli PROPERTIES
  OUTPUT_NAME rcpack C_STANDARD 11 C_EXTENSIONS OFF
  INSTALL_RPATH "${rcpack_cli_origin}/../${CMAKE_INSTALL_LIBDIR}")
