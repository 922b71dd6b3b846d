# SPDX-License-Identifier: MIT
# The CTest suite, one section per kind of test (one subfolder each):
#   unit       white-box tests of the kernels (link rcpack_core)
#   api        the C API through include/rcpack.h, by concept
#   bindings   C99, Fortran and Julia against the header and the library
#   cli        the command line
#   packaging  exported symbols, ABI, install, subproject build, the function table
#   reference  against independent implementations and stored limits
# tests/fuzz is a separate project (clang, libFuzzer), run by .ci/run.
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(GoogleTest)
set(TESTS ${CMAKE_CURRENT_SOURCE_DIR})

# A GoogleTest program: of the C API (rcpack_api_test: links librcpack) or
# white-box (rcpack_unit_test: links the kernels, rcpack_core).
function(rcpack_gtest name library)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${TESTS}/common ${TESTS})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main Threads::Threads)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
macro(rcpack_api_test name)
  rcpack_gtest(${name} rcpack ${ARGN})
endmacro()
macro(rcpack_unit_test name)
  rcpack_gtest(${name} rcpack_core ${ARGN})
endmacro()

# ---- unit: the kernels --------------------------------------------------------
rcpack_unit_test(rcpack_kernel_tests unit/test_fast_paths.cpp)
rcpack_unit_test(rcpack_order_list_tests unit/test_order_list.cpp)
rcpack_unit_test(rcpack_psd_kernel_tests unit/test_psd_kernels.cpp)
rcpack_unit_test(rcpack_convergence_kernel_tests unit/test_convergence_kernel.cpp)
# Special functions against high precision (Boost.Multiprecision).
rcpack_unit_test(rcpack_normal_tests unit/test_normal.cpp)
# The 3-D reference packer (libsrc/pack3d): its event engine against brute force, the protocol.
rcpack_unit_test(rcpack_pack3d_tests unit/test_pack3d_core.cpp unit/test_pack3d_packing.cpp)
# The number distribution of every component kind against integrals of its density.
rcpack_unit_test(rcpack_sphere_kernel_tests unit/test_sphere_diameters.cpp)
# Numerics at the extremes that need no extended reference (the public API,
# and libsrc/packing/summation.hpp).
rcpack_api_test(rcpack_numerics_tests unit/test_numerics.cpp)
target_include_directories(rcpack_numerics_tests PRIVATE ${PROJECT_SOURCE_DIR}/libsrc)
if(RCPACK_HAVE_GSL)
  rcpack_unit_test(rcpack_share_map_tests unit/test_share_map.cpp)
  target_link_libraries(rcpack_share_map_tests PRIVATE rcpack_design)
endif()

# ---- api: the C API, by section of the header -----------------------------------
# Conventions and status, rods and packing: reference values, hand-made rod
# sets, identities, statuses, threads, what a distribution keeps between calls.
rcpack_api_test(rcpack_tests api/test_reference_values.cpp api/test_packer.cpp api/test_identities.cpp
  api/test_status.cpp api/test_threads.cpp api/test_plans.cpp)
rcpack_api_test(rcpack_positions_tests api/test_positions.cpp)
# Distributions: every component kind; size-distribution files on the export
# corpus of tests/data/psd, and the manual's table of refusals.
rcpack_api_test(rcpack_psd_tests api/test_psd_api.cpp api/test_psd_text.cpp api/test_psd_exports.cpp)
target_compile_definitions(rcpack_psd_tests PRIVATE RCPACK_TEST_DATA_DIR="${TESTS}/data")
add_test(NAME psd_doc_messages
  COMMAND Python3::Interpreter ${TESTS}/api/check_psd_doc.py $<TARGET_FILE:rcpack_psd_tests>
    ${PROJECT_SOURCE_DIR}/docs/psd-files.md)
# The sphere diameters of a 3-D packing (rcp_spheres): every kind, mixtures, refusals.
rcpack_api_test(rcpack_spheres_tests api/test_spheres.cpp)
# Caller workspace: replaces malloc and mmap in this program to count what
# the calls allocate (not under sanitizers, which own malloc).
rcpack_api_test(rcpack_workspace_tests api/test_workspace.cpp)
if(RCPACK_SANITIZE)
  target_compile_definitions(rcpack_workspace_tests PRIVATE RCPACK_NO_INTERPOSE)
endif()
# The limit N -> infinity, against tests/reference/convergence_limits.csv.
rcpack_api_test(rcpack_convergence_tests api/test_convergence.cpp)
target_compile_definitions(rcpack_convergence_tests PRIVATE
  RCPACK_LIMITS_CSV="${TESTS}/reference/convergence_limits.csv")
# 3-D packing: the options, a quick packing checked as a packing, threads,
# caps, cancellation, refusals.
rcpack_api_test(rcpack_pack3d_api_tests api/test_pack3d_api.cpp)
# Design and viscosity.
if(RCPACK_HAVE_GSL)
  rcpack_api_test(rcpack_design_tests api/test_design.cpp)
  # GSL::gsl: the test plays a caller with its own (shared) GSL.
  target_link_libraries(rcpack_design_tests PRIVATE GSL::gsl)
else()
  message(WARNING "rcpack: GSL not found: the optimizer tests are skipped (install libgsl-dev)")
  add_executable(test_design_nogsl api/test_design_nogsl.c)
  target_link_libraries(test_design_nogsl PRIVATE rcpack)
  add_test(NAME design_without_gsl COMMAND test_design_nogsl)
endif()
# Every function against every class of bad input; the manual's table
# (docs/c-api.md) is what the program prints.
add_executable(rcpack_bad_input_tests api/test_bad_input.cpp)
target_link_libraries(rcpack_bad_input_tests PRIVATE rcpack GTest::gtest)
gtest_discover_tests(rcpack_bad_input_tests DISCOVERY_TIMEOUT 60)
add_test(NAME bad_input_table
  COMMAND Python3::Interpreter ${TESTS}/api/check_bad_input_table.py
          $<TARGET_FILE:rcpack_bad_input_tests> ${PROJECT_SOURCE_DIR}/docs/c-api.md)
# The manual's table of every function (docs/c-api.md) is what
# packaging/gen_capi_table.py makes of the header (run it to regenerate).
add_test(NAME capi_function_table
  COMMAND Python3::Interpreter ${TESTS}/packaging/gen_capi_table.py --check
    --header ${PROJECT_SOURCE_DIR}/include/rcpack.h --doc ${PROJECT_SOURCE_DIR}/docs/c-api.md)
add_test(NAME capi_function_table_self_test
  COMMAND Python3::Interpreter ${TESTS}/packaging/gen_capi_table.py --self-test)
# Injected allocation failures: replaces operator new in this program.
rcpack_api_test(rcpack_alloc_tests api/test_alloc_failure.cpp)

# ---- bindings: C99, Fortran, Julia ------------------------------------------------
# A C99 program that sees only include/rcpack.h and librcpack.so.
add_executable(test_c99 api/test_c99.c)
set_target_properties(test_c99 PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(test_c99 PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(test_c99 PRIVATE rcpack m)
add_test(NAME c99_program COMMAND test_c99)
# Fortran: the committed module is what the generator makes of the header
# (no drift); the generator handles every declaration kind of the header's
# style; gfortran programs run against the library. The programs are named
# fortran_program_* so that .ci/run's sanitizer stage leaves them out (an
# uninstrumented program cannot load the ASan library).
find_program(GFORTRAN_EXECUTABLE gfortran)
if(NOT GFORTRAN_EXECUTABLE)
  set(GFORTRAN_EXECUTABLE gfortran)  # the tests then fail, naming it
endif()
add_test(NAME fortran_module_up_to_date
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/capi/fortran/gen_fortran.py
    --header ${PROJECT_SOURCE_DIR}/include/rcpack.h
    --output ${PROJECT_SOURCE_DIR}/capi/fortran/rcpack.f90 --check)
add_test(NAME fortran_generator
  COMMAND Python3::Interpreter ${TESTS}/bindings/test_gen_fortran.py ${CMAKE_CURRENT_BINARY_DIR}/gen_fortran_work)
set(fortran_programs core:test_rcpack openmp:test_openmp:-fopenmp psd:test_psd_columns pack3d:test_pack3d)
if(RCPACK_HAVE_GSL)
  list(APPEND fortran_programs design:test_design)
endif()
foreach(part ${fortran_programs})
  string(REPLACE ":" ";" part ${part})
  list(GET part 0 name)
  list(GET part 1 source)
  set(flags)
  list(LENGTH part nparts)
  if(nparts GREATER 2)
    list(SUBLIST part 2 -1 flags)
  endif()
  add_test(NAME fortran_program_${name}
    COMMAND sh ${TESTS}/bindings/fortran/run_fortran_program.sh ${GFORTRAN_EXECUTABLE}
      ${PROJECT_SOURCE_DIR}/capi/fortran/rcpack.f90 ${TESTS}/bindings/fortran/${source}.f90
      $<TARGET_FILE_DIR:rcpack> ${CMAKE_CURRENT_BINARY_DIR}/fortran_${name} ${flags})
endforeach()
set_tests_properties(fortran_program_psd PROPERTIES ENVIRONMENT RCPACK_DATA=${TESTS}/data)
# Julia (not installable here): RCPack.jl's ccall signatures, constants and
# structs match rcpack.h, and the library called through ctypes with exactly
# those signatures (dlopen by path, no header) gives the reference values.
add_test(NAME julia_module_matches_header
  COMMAND Python3::Interpreter ${TESTS}/bindings/test_ctypes.py $<TARGET_FILE:rcpack> JuliaMatchesHeader)
add_test(NAME julia_syntax
  COMMAND sh ${TESTS}/bindings/julia/check_julia_syntax.sh ${PROJECT_SOURCE_DIR}/capi/julia/RCPack.jl
    ${CMAKE_CURRENT_BINARY_DIR}/julia_syntax)
set_tests_properties(julia_syntax PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:" TIMEOUT 600)
add_test(NAME julia_abi_via_ctypes
  COMMAND Python3::Interpreter ${TESTS}/bindings/test_ctypes.py $<TARGET_FILE:rcpack>
    LibraryThroughJuliaSignatures)

# Python (python/rcpack over the C ABI): with the interpreter that has numpy
# (RCPACK_PYTHON, cmake/install.cmake), under pytest where it has it.
if(RCPACK_PYTHON)
  execute_process(COMMAND ${RCPACK_PYTHON} -c "import pytest" RESULT_VARIABLE rcpack_no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(rcpack_no_pytest EQUAL 0)
    set(rcpack_py_runner -m pytest -q -p no:cacheprovider)
  else()
    set(rcpack_py_runner)
  endif()
  add_test(NAME python_package
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python RCPACK_LIBRARY=$<TARGET_FILE:rcpack>
      RCPACK_CLI=$<TARGET_FILE:rcpack_cli> RCPACK_DATA=${TESTS}/data RCPACK_BUILD=${PROJECT_BINARY_DIR}
      PYTHONDONTWRITEBYTECODE=1 ${RCPACK_PYTHON} ${rcpack_py_runner} ${TESTS}/bindings/test_python.py)
  add_test(NAME python_pack3d
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python RCPACK_LIBRARY=$<TARGET_FILE:rcpack>
      PYTHONDONTWRITEBYTECODE=1 ${RCPACK_PYTHON} ${rcpack_py_runner} ${TESTS}/bindings/test_python_pack3d.py)
else()
  add_test(NAME python_package COMMAND ${CMAKE_COMMAND} -E echo "skipped: no Python with numpy (apt-get install python3-numpy)")
  set_tests_properties(python_package PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
  add_test(NAME python_pack3d COMMAND ${CMAKE_COMMAND} -E echo "skipped: no Python with numpy (apt-get install python3-numpy)")
  set_tests_properties(python_pack3d PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()

# ---- cli: the command line ----------------------------------------------------------
# The argument parser driven directly (a table and 200,000 fuzzed argument
# vectors, under ASan and UBSan where the compiler has them), then the
# executable.
add_executable(test_cli_parse cli/test_cli_parse.c ${RCPACK_CLI_PARSER_SOURCES})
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
    outputs:Outputs wide_limit_long:WideLimit)
  string(REPLACE ":" ";" part ${part})
  list(GET part 0 name)
  list(GET part 1 case)
  add_test(NAME cli_${name}
    COMMAND Python3::Interpreter ${TESTS}/cli/test_cli.py $<TARGET_FILE:rcpack_cli>
      ${CMAKE_CURRENT_BINARY_DIR}/cli_${name} ${case})
  set_tests_properties(cli_${name} PROPERTIES ENVIRONMENT RCPACK_EXPECT_OPTIMIZER=${RCPACK_HAVE_GSL})
endforeach()
add_test(NAME cli_psd
  COMMAND Python3::Interpreter ${TESTS}/cli/test_cli_psd.py $<TARGET_FILE:rcpack_cli>
    ${TESTS}/data ${CMAKE_CURRENT_BINARY_DIR}/cli_psd_work)
# rcpack pack3d: its output, files and bad arguments, and batch pack3d jobs
# (a few hundred spheres, two packings: seconds).
foreach(part values:Values files:Files bad_args:BadArguments progress:Progress batch:Batch)
  string(REPLACE ":" ";" part ${part})
  list(GET part 0 name)
  list(GET part 1 case)
  add_test(NAME cli_pack3d_${name}
    COMMAND Python3::Interpreter ${TESTS}/cli/test_cli_pack3d.py $<TARGET_FILE:rcpack_cli>
      ${CMAKE_CURRENT_BINARY_DIR}/cli_pack3d_${name} ${case})
endforeach()
# rcpack batch; the MPI case only where the command line is built with MPI
# (cli/CMakeLists.txt), else skipped.
foreach(part values:Values threads:Threads resume:Resume bad:Bad progress:Progress outputs:Outputs)
  string(REPLACE ":" ";" part ${part})
  list(GET part 0 name)
  list(GET part 1 case)
  add_test(NAME cli_batch_${name}
    COMMAND Python3::Interpreter ${TESTS}/cli/test_batch.py $<TARGET_FILE:rcpack_cli> ${TESTS}/data
      ${CMAKE_CURRENT_BINARY_DIR}/cli_batch_${name} ${case})
endforeach()
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli_batch_mpi_identical
    COMMAND Python3::Interpreter ${TESTS}/cli/test_batch.py $<TARGET_FILE:rcpack_cli> ${TESTS}/data
      ${CMAKE_CURRENT_BINARY_DIR}/cli_batch_mpi ${MPIEXEC_EXECUTABLE} Mpi)
else()
  add_test(NAME cli_batch_mpi_identical COMMAND ${CMAKE_COMMAND} -E echo "skipped: no MPI")
  set_tests_properties(cli_batch_mpi_identical PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()

# ---- packaging: symbols, ABI, install ---------------------------------------------
# The shared library exports exactly the header's functions.
find_program(NM_EXECUTABLE NAMES nm REQUIRED)
add_test(NAME exported_symbols
  COMMAND Python3::Interpreter ${TESTS}/packaging/check_exports.py ${NM_EXECUTABLE}
    $<TARGET_FILE:rcpack> ${PROJECT_SOURCE_DIR}/include/rcpack.h)
# ABI stability: librcpack.so against the committed baseline (abidiff); the
# checker itself on tiny libraries (an addition passes; a removal and a
# changed parameter type fail). How to refresh: docs/install-and-abi.md.
find_program(ABIDIFF_EXECUTABLE abidiff)
find_program(ABIDW_EXECUTABLE abidw)
if(NOT ABIDIFF_EXECUTABLE OR NOT ABIDW_EXECUTABLE)
  set(ABIDIFF_EXECUTABLE abidiff)  # the tests then fail, naming the package
  set(ABIDW_EXECUTABLE abidw)
endif()
add_test(NAME abi_compatible
  COMMAND Python3::Interpreter ${TESTS}/packaging/check_abi.py ${ABIDIFF_EXECUTABLE}
    ${PROJECT_SOURCE_DIR}/abi/librcpack.so.0.abi $<TARGET_FILE:rcpack> ${PROJECT_SOURCE_DIR}/include)
# libsrc/ in layers (libsrc/README.md): every include goes down a layer.
add_test(NAME libsrc_layers
  COMMAND Python3::Interpreter ${TESTS}/packaging/check_layers.py ${PROJECT_SOURCE_DIR}/libsrc)
add_test(NAME libsrc_layers_self_test
  COMMAND Python3::Interpreter ${TESTS}/packaging/check_layers.py --self-test
    ${CMAKE_CURRENT_BINARY_DIR}/layers_self_test)
# Every source, script and CMake file of the checkout says its license,
# SPDX-License-Identifier: MIT (packaging/add_spdx.py inserts it); skipped
# outside a git checkout, which has no file list.
add_test(NAME spdx_headers
  COMMAND Python3::Interpreter ${TESTS}/packaging/check_spdx.py ${PROJECT_SOURCE_DIR})
set_tests_properties(spdx_headers PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
add_test(NAME spdx_headers_self_test
  COMMAND Python3::Interpreter ${TESTS}/packaging/check_spdx.py --self-test
    ${CMAKE_CURRENT_BINARY_DIR}/spdx_self_test)
# One version in CMakeLists.txt, rcpack.h, pyproject.toml, CITATION.cff and
# the newest release of CHANGELOG.md; the checker on files that differ.
add_test(NAME version_consistent
  COMMAND Python3::Interpreter ${TESTS}/packaging/check_version.py ${PROJECT_SOURCE_DIR})
add_test(NAME version_consistent_self_test
  COMMAND Python3::Interpreter ${TESTS}/packaging/check_version.py --self-test
    ${CMAKE_CURRENT_BINARY_DIR}/version_self_test)
add_test(NAME abi_check_self_test
  COMMAND Python3::Interpreter ${TESTS}/packaging/check_abi.py --self-test ${ABIDIFF_EXECUTABLE}
    ${ABIDW_EXECUTABLE} ${CMAKE_C_COMPILER} ${CMAKE_CURRENT_BINARY_DIR}/abi_self_test)
# cmake --install into a temporary prefix; an external C program built
# against it with pkg-config and with find_package(rcpack).
find_program(PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf REQUIRED)
find_program(OBJDUMP_EXECUTABLE NAMES objdump REQUIRED)
add_test(NAME install_consumers
  COMMAND sh ${TESTS}/packaging/install/test_install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_consumers ${CMAKE_C_COMPILER})
# rcpack as a subproject (add_subdirectory) builds its library alone, with
# cJSON, GTest, MPI and GSL hidden; a C program links the target rcpack.
add_test(NAME subproject_library_only
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/subproject
    -DCC=${CMAKE_C_COMPILER} -DCXX=${CMAKE_CXX_COMPILER} -DGENERATOR=${CMAKE_GENERATOR}
    -P ${TESTS}/packaging/subproject/test_subproject.cmake)
set_tests_properties(subproject_library_only PROPERTIES TIMEOUT 900)

# ---- reference: independent implementations, stored limits, determinism -----------
# Rods and phi against the extended-precision reference, and the reference
# checking itself (RCPACK_EXTENDED_TESTS: quad precision compiles slowly).
if(RCPACK_EXTENDED_TESTS)
  rcpack_api_test(rcpack_extended_tests reference/test_extended_reference.cpp)
  add_executable(extended_reference_check reference/extended_reference_check.cpp)
  target_link_libraries(extended_reference_check PRIVATE Boost::headers Threads::Threads)
  add_test(NAME extended_reference_self_check COMMAND extended_reference_check 2 --quick)
endif()
# The naive Python implementation of docs/algorithm.md against rcpack phi.
add_test(NAME python_reference
  COMMAND Python3::Interpreter ${TESTS}/reference/check_rp_reference.py $<TARGET_FILE:rcpack_cli>)
# convergence_limits (reference/limits.cpp) made reference/convergence_limits.csv;
# it took 21 minutes, so it is built here but not run by ctest.
add_executable(convergence_limits reference/limits.cpp)
target_include_directories(convergence_limits PRIVATE ${TESTS}/reference)
target_link_libraries(convergence_limits PRIVATE rcpack rcpack_core)
# The long coverage check of the limit's error bar (7 minutes on the 2-core
# machine): cmake -DRCPACK_LONG_TESTS=ON, then ctest -L long.
if(RCPACK_LONG_TESTS)
  rcpack_api_test(rcpack_convergence_long_tests api/test_convergence.cpp)
  target_compile_definitions(rcpack_convergence_long_tests PRIVATE RCPACK_COVERAGE_LONG=1
    RCPACK_LIMITS_CSV="${TESTS}/reference/convergence_limits.csv")
  add_test(NAME convergence_coverage_long COMMAND rcpack_convergence_long_tests)
  set_tests_properties(convergence_coverage_long PROPERTIES LABELS long TIMEOUT 3600)
  # The paper's Table 2 in 3-D: all six rows, three packings each, at the
  # default protocol, every row within 0.003 of the paper's phi_KTS
  # (bench/table2_3d; about 3 minutes on the 2 cores).
  if(TARGET table2_3d)
    add_test(NAME pack3d_table2_long
      COMMAND table2_3d -j 2 --max-difference 0.003 --out ${CMAKE_CURRENT_BINARY_DIR}/pack3d_table2_long)
    set_tests_properties(pack3d_table2_long PROPERTIES LABELS long TIMEOUT 3600)
  endif()
endif()
# bench/fig6 (Fig. 6 sweep, through rcpack batch): the CSV does not depend
# on how the grid points are spread, over threads or over MPI ranks (the
# latter only where rcpack is built with MPI). Skipped without the
# benchmarks (RCPACK_BUILD_BENCHMARKS=OFF).
set(fig6_work ${CMAKE_CURRENT_BINARY_DIR}/fig6_identical)
if(RCPACK_HAVE_GSL AND TARGET fig6)
  add_test(NAME fig6_threads_identical COMMAND ${CMAKE_COMMAND} -DFIG6=$<TARGET_FILE:fig6>
    -DWORK=${fig6_work}/threads -DMODE=threads -P ${TESTS}/reference/fig6_identical.cmake)
else()
  add_test(NAME fig6_threads_identical COMMAND ${CMAKE_COMMAND} -E echo "skipped: no GSL or no bench/fig6")
  set_tests_properties(fig6_threads_identical PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()
if(RCPACK_HAVE_GSL AND TARGET fig6 AND MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME fig6_mpi_identical COMMAND ${CMAKE_COMMAND} -DFIG6=$<TARGET_FILE:fig6>
    -DWORK=${fig6_work}/mpi -DMODE=mpi -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DNPFLAG=${MPIEXEC_NUMPROC_FLAG}
    -P ${TESTS}/reference/fig6_identical.cmake)
else()
  add_test(NAME fig6_mpi_identical COMMAND ${CMAKE_COMMAND} -E echo "skipped: no MPI, GSL or bench/fig6")
  set_tests_properties(fig6_mpi_identical PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()
