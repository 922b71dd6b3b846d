# SPDX-License-Identifier: MIT
# CTest driver: runs bench/fig6 (which runs its grid through rcpack batch)
# twice on a small grid to size ratio 100, the second time spread another
# way (2 threads, or 2 MPI ranks under mpiexec), and requires the two CSV
# files to be byte-identical.
#   cmake -DFIG6=... -DWORK=dir -DMODE=threads|mpi [-DMPIEXEC=... -DNPFLAG=-n] -P fig6_identical.cmake
# MODE=mpi runs 2 ranks of 1 thread each (Open MPI: as root allowed through
# its environment variables, --oversubscribe for machines with 1 core).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(args --grid 5 --n 1500 --no-plot)
execute_process(COMMAND ${FIG6} ${args} -j 1 --out ${WORK}/serial RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "serial run failed: ${rc}")
endif()
if(MODE STREQUAL "threads")
  execute_process(COMMAND ${FIG6} ${args} -j 2 --out ${WORK}/other RESULT_VARIABLE rc)
elseif(MODE STREQUAL "mpi")
  # Open MPI never frees some of its own allocations: under LeakSanitizer
  # (.ci/run's ASan stage) only the MPI run is spared leak detection.
  if(DEFINED ENV{ASAN_OPTIONS})
    set(ENV{ASAN_OPTIONS} "$ENV{ASAN_OPTIONS}:detect_leaks=0")
  else()
    set(ENV{ASAN_OPTIONS} "detect_leaks=0")
  endif()
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
  execute_process(COMMAND ${MPIEXEC} --version OUTPUT_VARIABLE version ERROR_QUIET)
  set(extra "")
  if(version MATCHES "Open MPI|OpenRTE")
    set(extra " --oversubscribe")
  endif()
  execute_process(COMMAND ${FIG6} ${args} -j 1 --launcher "${MPIEXEC} ${NPFLAG} 2${extra}" --out ${WORK}/other
                  RESULT_VARIABLE rc)
else()
  message(FATAL_ERROR "MODE must be threads or mpi")
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${MODE} run failed: ${rc}")
endif()
file(READ ${WORK}/serial.csv a)
file(READ ${WORK}/other.csv b)
string(LENGTH "${a}" len)
if(len LESS 200)
  message(FATAL_ERROR "serial.csv is too short to be a 5 x 5 grid")
endif()
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the ${MODE} run's CSV differs from the serial run's")
endif()
message(STATUS "${MODE}: CSV identical to the serial run (${len} bytes)")
