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

# ---- Issue 6: positions, bindings, CLI, install, symbols, ABI ---------------
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(rcpack_positions_tests test_positions.cpp)
target_link_libraries(rcpack_positions_tests PRIVATE rcpack GTest::gtest_main Threads::Threads)
gtest_discover_tests(rcpack_positions_tests DISCOVERY_TIMEOUT 60)
# White-box: the order-maintenance list of the positions kernel.
add_executable(rcpack_order_list_tests test_order_list.cpp)
target_link_libraries(rcpack_order_list_tests PRIVATE rcpack_core GTest::gtest_main Threads::Threads)
gtest_discover_tests(rcpack_order_list_tests DISCOVERY_TIMEOUT 60)

# Symbol hygiene: the shared library exports exactly the header's functions.
find_program(NM_EXECUTABLE NAMES nm REQUIRED)
add_test(NAME exported_symbols
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.py ${NM_EXECUTABLE}
    $<TARGET_FILE:rcpack> ${PROJECT_SOURCE_DIR}/include/rcpack.h)

# Fortran: the committed module is what the generator makes of the header
# (no drift); the generator handles every declaration kind of the header's
# style; a gfortran program runs against the library.
find_program(GFORTRAN_EXECUTABLE gfortran)
if(NOT GFORTRAN_EXECUTABLE)
  set(GFORTRAN_EXECUTABLE gfortran)  # the tests then fail, naming it
endif()
add_test(NAME fortran_module_up_to_date
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/capi/fortran/gen_fortran.py
    --header ${PROJECT_SOURCE_DIR}/include/rcpack.h
    --output ${PROJECT_SOURCE_DIR}/capi/fortran/rcpack.f90 --check)
add_test(NAME fortran_generator
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_gen_fortran.py
    ${CMAKE_CURRENT_BINARY_DIR}/gen_fortran_work)
add_test(NAME fortran_program
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fortran/run_fortran_program.sh ${GFORTRAN_EXECUTABLE}
    ${PROJECT_SOURCE_DIR}/capi/fortran/rcpack.f90 ${CMAKE_CURRENT_SOURCE_DIR}/fortran/test_rcpack.f90
    $<TARGET_FILE_DIR:rcpack> ${CMAKE_CURRENT_BINARY_DIR}/fortran_program)
# Julia (not installable here): RCPack.jl's ccall signatures and constants
# match rcpack.h, and the library called through ctypes with exactly those
# signatures (dlopen by path, no header) gives the reference values.
add_test(NAME julia_module_matches_header
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_ctypes.py $<TARGET_FILE:rcpack>
    JuliaMatchesHeader)
add_test(NAME julia_abi_via_ctypes
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_ctypes.py $<TARGET_FILE:rcpack>
    LibraryThroughJuliaSignatures)
# The command line: the argument parser driven directly (a table and
# 200,000 fuzzed argument vectors, under ASan and UBSan where the compiler
# has them), then the executable.
add_executable(test_cli_parse test_cli_parse.c ${RCPACK_CLI_PARSER_SOURCES})
target_include_directories(test_cli_parse PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(test_cli_parse PRIVATE rcpack m)
set_target_properties(test_cli_parse PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
target_compile_options(test_cli_parse PRIVATE -Wall -Wextra -pedantic)
include(CheckCSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=address,undefined")
check_c_source_compiles("int main(void) { return 0; }" RCPACK_HAVE_SANITIZERS)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(RCPACK_HAVE_SANITIZERS)
  target_compile_options(test_cli_parse PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all)
  target_link_options(test_cli_parse PRIVATE -fsanitize=address,undefined)
endif()
add_test(NAME cli_parse COMMAND test_cli_parse)
foreach(part values:Values bad_args:BadArguments progress:Progress tol:Tolerance design:Design
    wide_limit_long:WideLimit)
  string(REPLACE ":" ";" part ${part})
  list(GET part 0 name)
  list(GET part 1 case)
  add_test(NAME cli_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py $<TARGET_FILE:rcpack_cli>
      ${CMAKE_CURRENT_BINARY_DIR}/cli_${name} ${case})
endforeach()
# cmake --install into a temporary prefix; an external C program built
# against it with pkg-config and with find_package(rcpack).
find_program(PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf REQUIRED)
find_program(OBJDUMP_EXECUTABLE NAMES objdump REQUIRED)
add_test(NAME install_consumers
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_consumers ${CMAKE_C_COMPILER})
# ABI stability: librcpack.so against the committed baseline (abidiff);
# the checker itself on tiny libraries (an addition passes; a removal and a
# changed parameter type fail). How to refresh: README, "ABI baseline".
find_program(ABIDIFF_EXECUTABLE abidiff)
find_program(ABIDW_EXECUTABLE abidw)
if(NOT ABIDIFF_EXECUTABLE OR NOT ABIDW_EXECUTABLE)
  set(ABIDIFF_EXECUTABLE abidiff)  # the tests then fail, naming the package
  set(ABIDW_EXECUTABLE abidw)
endif()
add_test(NAME abi_compatible
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_abi.py ${ABIDIFF_EXECUTABLE}
    ${PROJECT_SOURCE_DIR}/abi/librcpack.so.0.abi $<TARGET_FILE:rcpack> ${PROJECT_SOURCE_DIR}/include)
add_test(NAME abi_check_self_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_abi.py --self-test ${ABIDIFF_EXECUTABLE}
    ${ABIDW_EXECUTABLE} ${CMAKE_C_COMPILER} ${CMAKE_CURRENT_BINARY_DIR}/abi_self_test)

# Against the extended-precision reference (issue 3); RCPACK_EXTENDED_TESTS.
if(RCPACK_EXTENDED_TESTS)
  add_executable(rcpack_extended_tests test_extended_reference.cpp)
  target_include_directories(rcpack_extended_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rcpack_extended_tests PRIVATE rcpack GTest::gtest_main Threads::Threads)
  gtest_discover_tests(rcpack_extended_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# ---- Issue 9: inverse design (optimizer, viscosity, sweeps) ------------------
if(RCPACK_HAVE_GSL)
  add_executable(rcpack_design_tests test_design.cpp)
  # GSL::gsl: the test plays a caller with its own (shared) GSL.
  target_link_libraries(rcpack_design_tests PRIVATE rcpack GSL::gsl GTest::gtest_main Threads::Threads)
  gtest_discover_tests(rcpack_design_tests DISCOVERY_TIMEOUT 60)
  add_executable(rcpack_share_map_tests test_share_map.cpp)
  target_link_libraries(rcpack_share_map_tests PRIVATE rcpack_design GTest::gtest_main)
  gtest_discover_tests(rcpack_share_map_tests DISCOVERY_TIMEOUT 60)
else()
  message(WARNING "rcpack: GSL not found: the optimizer tests are skipped (install libgsl-dev)")
  add_executable(test_design_nogsl test_design_nogsl.c)
  target_link_libraries(test_design_nogsl PRIVATE rcpack)
  add_test(NAME design_without_gsl COMMAND test_design_nogsl)
endif()
# bench/fig6 (Fig. 6 sweep): the CSV does not depend on how the grid points
# are distributed, over OpenMP threads or over MPI ranks. Skipped (not run)
# only if OpenMP or MPI is missing; the README's install command has both.
find_package(OpenMP COMPONENTS CXX)
find_package(MPI COMPONENTS CXX)
set(fig6_work ${CMAKE_CURRENT_BINARY_DIR}/fig6_identical)
if(RCPACK_HAVE_GSL AND OpenMP_CXX_FOUND)
  add_test(NAME fig6_openmp_identical COMMAND ${CMAKE_COMMAND} -DFIG6=$<TARGET_FILE:fig6>
    -DWORK=${fig6_work}/openmp -DMODE=openmp -P ${CMAKE_CURRENT_SOURCE_DIR}/fig6_identical.cmake)
else()
  add_test(NAME fig6_openmp_identical COMMAND ${CMAKE_COMMAND} -E echo "skipped: no OpenMP or GSL")
  set_tests_properties(fig6_openmp_identical PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()
if(RCPACK_HAVE_GSL AND MPI_CXX_FOUND)
  add_test(NAME fig6_mpi_identical COMMAND ${CMAKE_COMMAND} -DFIG6=$<TARGET_FILE:fig6>
    -DWORK=${fig6_work}/mpi -DMODE=mpi -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DNPFLAG=${MPIEXEC_NUMPROC_FLAG}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/fig6_identical.cmake)
else()
  add_test(NAME fig6_mpi_identical COMMAND ${CMAKE_COMMAND} -E echo "skipped: no MPI or GSL")
  set_tests_properties(fig6_mpi_identical PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()
# The optimizer and the viscosity law through the generated Fortran module.
# Named fortran_program_* so that .ci/run's sanitizer stage leaves it out like
# fortran_program (an uninstrumented program cannot load the ASan library).
find_program(RCPACK_GFORTRAN NAMES gfortran)
if(NOT RCPACK_GFORTRAN)
  set(RCPACK_GFORTRAN gfortran)  # the test then fails, naming it
endif()
add_test(NAME fortran_program_design
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fortran_design.sh ${RCPACK_GFORTRAN}
    ${PROJECT_SOURCE_DIR}/capi/fortran/rcpack.f90 ${CMAKE_CURRENT_SOURCE_DIR}/fortran_design.f90
    $<TARGET_FILE_DIR:rcpack> ${CMAKE_CURRENT_BINARY_DIR}/fortran_design)
set_tests_properties(fortran_program_design PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
# ---- end of issue 9 section --------------------------------------------------

# Injected allocation failures (issue 7): replaces operator new in this program.
add_executable(rcpack_alloc_tests test_alloc_failure.cpp)
target_link_libraries(rcpack_alloc_tests PRIVATE rcpack GTest::gtest_main)
gtest_discover_tests(rcpack_alloc_tests DISCOVERY_TIMEOUT 60)

# Caller-owned workspace (issue 6): replaces malloc and mmap in this program
# to count what the calls allocate (not under sanitizers, which own malloc).
add_executable(rcpack_workspace_tests test_workspace.cpp)
target_link_libraries(rcpack_workspace_tests PRIVATE rcpack GTest::gtest_main)
if(RCPACK_SANITIZE)
  target_compile_definitions(rcpack_workspace_tests PRIVATE RCPACK_NO_INTERPOSE)
endif()
gtest_discover_tests(rcpack_workspace_tests DISCOVERY_TIMEOUT 60)

# Bad input, function by function (issue 7); the README table is checked against it.
add_executable(rcpack_bad_input_tests test_bad_input.cpp)
target_link_libraries(rcpack_bad_input_tests PRIVATE rcpack GTest::gtest)
gtest_discover_tests(rcpack_bad_input_tests DISCOVERY_TIMEOUT 60)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME readme_bad_input_table
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_input_table.py
          $<TARGET_FILE:rcpack_bad_input_tests> ${PROJECT_SOURCE_DIR}/README.md)

# ---- Issue 8: measured and parametric distributions -------------------------
# White-box: each kind's F, Q, dF/dL against quadrature of Eq. 25; brackets;
# rods of every kind against exact solves.
add_executable(rcpack_psd_kernel_tests test_psd_kernels.cpp)
target_link_libraries(rcpack_psd_kernel_tests PRIVATE rcpack_core GTest::gtest_main)
gtest_discover_tests(rcpack_psd_kernel_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# The public API; the size-distribution reader on the export corpus of
# tests/data/psd.
add_executable(rcpack_psd_tests test_psd_api.cpp test_psd_text.cpp)
target_compile_definitions(rcpack_psd_tests PRIVATE RCPACK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(rcpack_psd_tests PRIVATE rcpack GTest::gtest_main)
gtest_discover_tests(rcpack_psd_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# The manual's table of refusals is what the reader says.
add_test(NAME psd_doc_messages
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_psd_doc.py $<TARGET_FILE:rcpack_psd_tests>
    ${PROJECT_SOURCE_DIR}/docs/psd-files.md)
# The command line: rcpack phi --psd FILE on the example files.
add_test(NAME cli_psd
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_psd.py $<TARGET_FILE:rcpack_cli>
    ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/cli_psd_work)
# ---- end of issue 8 section --------------------------------------------------

# ---- Issue 5: error control (rcp_phi_converged) ------------------------------
# convergence_limits (tests/reference/limits.cpp) made
# tests/reference/convergence_limits.csv; it took 21 minutes, so it
# is built here but not run by ctest.
add_executable(convergence_limits reference/limits.cpp)
target_include_directories(convergence_limits PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/reference)
target_link_libraries(convergence_limits PRIVATE rcpack rcpack_core)
add_executable(rcpack_convergence_tests test_convergence.cpp)
target_include_directories(rcpack_convergence_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rcpack_convergence_tests PRIVATE
  RCPACK_LIMITS_CSV="${CMAKE_CURRENT_SOURCE_DIR}/reference/convergence_limits.csv")
target_link_libraries(rcpack_convergence_tests PRIVATE rcpack GTest::gtest_main)
gtest_discover_tests(rcpack_convergence_tests DISCOVERY_TIMEOUT 60)
# The long coverage check (7 minutes on the 2-core machine under load):
# cmake -DRCPACK_LONG_TESTS=ON,
# then ctest -L long.
option(RCPACK_LONG_TESTS "Register the long tests (CTest label long)" OFF)
if(RCPACK_LONG_TESTS)
  add_executable(rcpack_convergence_long_tests test_convergence.cpp)
  target_include_directories(rcpack_convergence_long_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(rcpack_convergence_long_tests PRIVATE RCPACK_COVERAGE_LONG=1
    RCPACK_LIMITS_CSV="${CMAKE_CURRENT_SOURCE_DIR}/reference/convergence_limits.csv")
  target_link_libraries(rcpack_convergence_long_tests PRIVATE rcpack GTest::gtest_main)
  add_test(NAME convergence_coverage_long COMMAND rcpack_convergence_long_tests)
  set_tests_properties(convergence_coverage_long PROPERTIES LABELS long TIMEOUT 3600)
endif()
add_executable(rcpack_convergence_kernel_tests test_convergence_kernel.cpp)
target_link_libraries(rcpack_convergence_kernel_tests PRIVATE rcpack_core GTest::gtest_main)
gtest_discover_tests(rcpack_convergence_kernel_tests DISCOVERY_TIMEOUT 60)
# ---- end of issue 5 section --------------------------------------------------
