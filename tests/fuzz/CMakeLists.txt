# SPDX-License-Identifier: MIT
# libFuzzer harnesses: a separate project, built with clang, that compiles
# the library's sources (cmake/sources.cmake, the lists the main build uses)
# straight into each fuzzer with -fsanitize=fuzzer,address,undefined. Run by
# .ci/run for a bounded time:
#   CC=clang CXX=clang++ cmake -S tests/fuzz -B build-fuzz && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.18)
project(rcpack_fuzz C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Boost 1.74 REQUIRED)
find_package(GSL REQUIRED)
get_filename_component(RCPACK_TOP ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
include(${RCPACK_TOP}/cmake/sources.cmake)
set(LIB_SOURCES ${RCPACK_KERNEL_SOURCES} ${RCPACK_DESIGN_SOURCES} ${RCPACK_CAPI_SOURCES})
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1
               -ffp-contract=off)

# fuzz_capi: random call sequences on the C API; fuzz_cli: the command
# line's argument parser; fuzz_psd: the size-distribution reader.
foreach(h capi cli psd)
  add_executable(fuzz_${h} fuzz_${h}.cpp ${LIB_SOURCES})
  target_include_directories(fuzz_${h} PRIVATE ${RCPACK_TOP}/include ${RCPACK_TOP}/libsrc ${RCPACK_TOP}/capi
                             ${GSL_INCLUDE_DIRS})
  target_compile_definitions(fuzz_${h} PRIVATE RCPACK_HAVE_GSL=1)
  target_compile_options(fuzz_${h} PRIVATE ${FUZZ_FLAGS})
  target_link_options(fuzz_${h} PRIVATE ${FUZZ_FLAGS})
  target_link_libraries(fuzz_${h} PRIVATE Boost::headers GSL::gsl)
endforeach()
target_sources(fuzz_cli PRIVATE ${RCPACK_CLI_PARSER_SOURCES})
target_include_directories(fuzz_cli PRIVATE ${RCPACK_TOP}/cli)

# fuzz_batch: rcpack batch's input reader (JSON Lines through cJSON, CSV)
# and its --resume check.
find_package(cJSON REQUIRED)
find_package(Threads REQUIRED)
set(FUZZ_BATCH_SOURCES cli_progress.c cli_json.c cli_dist.c cli_compute.c batch_jobs.c batch_rows.c)
list(TRANSFORM FUZZ_BATCH_SOURCES PREPEND "${RCPACK_TOP}/cli/")
add_executable(fuzz_batch fuzz_batch.cpp ${LIB_SOURCES} ${RCPACK_CLI_PARSER_SOURCES} ${FUZZ_BATCH_SOURCES})
target_include_directories(fuzz_batch PRIVATE ${RCPACK_TOP}/include ${RCPACK_TOP}/libsrc ${RCPACK_TOP}/capi
                           ${RCPACK_TOP}/cli ${GSL_INCLUDE_DIRS} ${CJSON_INCLUDE_DIRS})
target_compile_definitions(fuzz_batch PRIVATE RCPACK_HAVE_GSL=1)
target_compile_options(fuzz_batch PRIVATE ${FUZZ_FLAGS})
target_link_options(fuzz_batch PRIVATE ${FUZZ_FLAGS})
target_link_libraries(fuzz_batch PRIVATE Boost::headers GSL::gsl ${CJSON_LIBRARIES} Threads::Threads m)
