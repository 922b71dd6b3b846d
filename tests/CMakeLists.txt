find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)

add_executable(rcpack_tests
  test_reference_values.cpp
  test_packer.cpp
  test_identities.cpp
  test_status.cpp
  test_threads.cpp)
target_link_libraries(rcpack_tests PRIVATE rcpack GTest::gtest_main Threads::Threads)
gtest_discover_tests(rcpack_tests DISCOVERY_TIMEOUT 60)

# A C99 program that sees only include/rcpack.h and librcpack.so.
add_executable(test_c99 test_c99.c)
set_target_properties(test_c99 PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(test_c99 PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(test_c99 PRIVATE rcpack m)
add_test(NAME c99_program COMMAND test_c99)

# White-box tests of the fast paths (link the kernels directly).
add_executable(rcpack_kernel_tests test_fast_paths.cpp)
target_link_libraries(rcpack_kernel_tests PRIVATE rcpack_core GTest::gtest_main)
gtest_discover_tests(rcpack_kernel_tests DISCOVERY_TIMEOUT 60)

# Numerics at the extremes (issue 3).
add_executable(rcpack_numerics_tests test_numerics.cpp)
target_include_directories(rcpack_numerics_tests PRIVATE ${PROJECT_SOURCE_DIR}/libsrc)
target_link_libraries(rcpack_numerics_tests PRIVATE rcpack GTest::gtest_main)
gtest_discover_tests(rcpack_numerics_tests DISCOVERY_TIMEOUT 60)
