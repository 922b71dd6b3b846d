# SPDX-License-Identifier: MIT
# The benchmark programs: built with RCPACK_BUILD_BENCHMARKS (the
# top-level CMakeLists.txt). The paper's method (Eq. 26 as printed,
# bisection, binary heap): a baseline for side-by-side timing, clearly not
# part of the library.
add_library(paper_method STATIC paper_method.cpp)
target_link_libraries(paper_method PUBLIC Boost::headers)

add_executable(table1 table1.cpp)
target_link_libraries(table1 PRIVATE rcpack paper_method)

# Micro-benchmarks of the rod generator and the packer (Google Benchmark).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(micro micro.cpp)
  target_link_libraries(micro PRIVATE rcpack benchmark::benchmark)
endif()

add_executable(scaling scaling.cpp)
target_link_libraries(scaling PRIVATE rcpack)
target_compile_definitions(scaling PRIVATE RCPACK_SCALING_TABLE="${PROJECT_SOURCE_DIR}/tests/data/psd/plain_laser.csv")

# What embedding costs: phi of a changing distribution at small N against
# packing its rods; packing at sigma = 3 against sigma = 0.
add_executable(embedding embedding.cpp)
target_link_libraries(embedding PRIVATE rcpack paper_method)

# The packer of several builds side by side in one process (dlopen).
if(UNIX)
  add_executable(ab_pack ab_pack.cpp)
  target_link_libraries(ab_pack PRIVATE ${CMAKE_DL_LIBS})
endif()

# Numerics report: rods of the stiff cases against the extended-precision reference.
if(RCPACK_EXTENDED_TESTS)
  add_executable(stiff stiff.cpp)
  target_include_directories(stiff PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  find_package(Threads REQUIRED)
  target_link_libraries(stiff PRIVATE rcpack Threads::Threads)
endif()

# The 3-D reference packer (libsrc/pack3d): speed, memory, Table 2 rows 1-2.
add_executable(pack3d pack3d.cpp)
target_link_libraries(pack3d PRIVATE rcpack_core)
# The paper's Table 2 and single lognormals (Fig. 2) in 3-D, through the C
# API (docs/pack3d.md).
foreach(prog table2_3d fig2_3d)
  add_executable(${prog} ${prog}.cpp)
  target_link_libraries(${prog} PRIVATE rcpack)
endforeach()

# Soak run (not a CTest test: .ci/run runs it under ASan + LSan).
add_executable(soak soak.cpp)
target_link_libraries(soak PRIVATE rcpack)

# ---- Design: figures, sweeps, benchmarks --------------------------------------
# OpenMP is optional here. fig6 runs its grid through rcpack batch (threads,
# and MPI ranks under a launcher), so it is built with the command line
# (RCPACK_BUILD_CLI); its identity tests are tests/reference.
find_package(OpenMP COMPONENTS CXX)
if(TARGET rcpack_cli)
  add_executable(fig6 fig6.cpp)
  target_link_libraries(fig6 PRIVATE rcpack)
  target_compile_definitions(fig6 PRIVATE RCPACK_CLI_PATH="$<TARGET_FILE:rcpack_cli>")
  add_dependencies(fig6 rcpack_cli)
endif()
# Figures and timings (docs/design.md); OpenMP where it helps.
foreach(prog optimize_time fig5 fig1_2 practical packed_line)
  add_executable(${prog} ${prog}.cpp)
  target_link_libraries(${prog} PRIVATE rcpack)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(${prog} PRIVATE OpenMP::OpenMP_CXX)
  endif()
endforeach()
# ---- The limit: error against run time, Eq. 27 against the limits --------------
add_executable(error_vs_time error_vs_time.cpp)
target_link_libraries(error_vs_time PRIVATE rcpack)
target_compile_definitions(error_vs_time PRIVATE
  RCPACK_LIMITS_CSV="${PROJECT_SOURCE_DIR}/tests/reference/convergence_limits.csv")

# The command line's default against fixed N: bench/cli_default.py (Python,
# run by hand: docs/command-line.md).
