# libFuzzer harnesses (issue 7): a separate project, built with clang, that
# compiles the library sources straight into each fuzzer with
# -fsanitize=fuzzer,address,undefined. Run by .ci/run for a bounded time.
#   CC=clang CXX=clang++ cmake -S tests/fuzz -B build-fuzz && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.18)
project(rcpack_fuzz C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Boost 1.74 REQUIRED)
find_package(GSL REQUIRED)
get_filename_component(TOP ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
file(GLOB LIB_SOURCES ${TOP}/libsrc/*.cpp ${TOP}/capi/*.cpp)
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)

add_executable(fuzz_capi fuzz_capi.cpp ${LIB_SOURCES})
target_include_directories(fuzz_capi PRIVATE ${TOP}/include ${TOP}/libsrc ${TOP}/capi ${GSL_INCLUDE_DIRS})
target_compile_definitions(fuzz_capi PRIVATE RCPACK_HAVE_GSL=1)
target_compile_options(fuzz_capi PRIVATE ${FUZZ_FLAGS})
target_link_options(fuzz_capi PRIVATE ${FUZZ_FLAGS})
target_link_libraries(fuzz_capi PRIVATE Boost::headers GSL::gsl)

# The command line's argument parser (cli/, issue 6).
if(EXISTS ${TOP}/cli/cli_args.c)
  add_executable(fuzz_cli fuzz_cli.cpp ${TOP}/cli/cli_args.c ${TOP}/cli/cli_text.c ${LIB_SOURCES})
  target_include_directories(fuzz_cli PRIVATE ${TOP}/include ${TOP}/libsrc ${TOP}/capi ${TOP}/cli ${GSL_INCLUDE_DIRS})
  target_compile_definitions(fuzz_cli PRIVATE RCPACK_HAVE_GSL=1)
  target_compile_options(fuzz_cli PRIVATE ${FUZZ_FLAGS})
  target_link_options(fuzz_cli PRIVATE ${FUZZ_FLAGS})
  target_link_libraries(fuzz_cli PRIVATE Boost::headers GSL::gsl)
endif()

# The size-distribution reader (rcp_dist_add_psd on a buffer).
add_executable(fuzz_psd fuzz_psd.cpp ${LIB_SOURCES})
target_include_directories(fuzz_psd PRIVATE ${TOP}/include ${TOP}/libsrc ${TOP}/capi ${GSL_INCLUDE_DIRS})
target_compile_definitions(fuzz_psd PRIVATE RCPACK_HAVE_GSL=1)
target_compile_options(fuzz_psd PRIVATE ${FUZZ_FLAGS})
target_link_options(fuzz_psd PRIVATE ${FUZZ_FLAGS})
target_link_libraries(fuzz_psd PRIVATE Boost::headers GSL::gsl)
