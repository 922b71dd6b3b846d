# SPDX-License-Identifier: MIT
# CTest subproject_library_only (cmake -P): configure tests/packaging/subproject
# (rcpack by add_subdirectory) with cJSON, GTest, MPI and GSL looked for as
# absent (CMAKE_DISABLE_FIND_PACKAGE_*: a REQUIRED search of one fails the
# configure), check through the CMake file API that its only targets are the
# library's and the outer program's, build it and run the program.
# Usage: cmake -DSRC=<checkout> -DWORK=<dir> -DCC=<C compiler> -DCXX=<C++ compiler>
#              [-DGENERATOR=<generator>] -P test_subproject.cmake
foreach(v SRC WORK CC CXX)
  if(NOT ${v})
    message(FATAL_ERROR "test_subproject.cmake: -D${v}= is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
file(WRITE ${WORK}/.cmake/api/v1/query/codemodel-v2 "")
set(gen)
if(GENERATOR)
  set(gen -G ${GENERATOR})
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SRC}/tests/packaging/subproject -B ${WORK} ${gen}
    -DRCPACK_SOURCE_DIR=${SRC} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_C_COMPILER=${CC} -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_DISABLE_FIND_PACKAGE_cJSON=ON -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON -DCMAKE_DISABLE_FIND_PACKAGE_GSL=ON
  RESULT_VARIABLE rc OUTPUT_FILE ${WORK}/configure.log ERROR_FILE ${WORK}/configure.err)
if(NOT rc EQUAL 0)
  file(READ ${WORK}/configure.err err)
  message(FATAL_ERROR "configure of the outer project failed (${WORK}/configure.log):\n${err}")
endif()

# The targets of the build system (file API reply): the library's, and outer.
file(GLOB index ${WORK}/.cmake/api/v1/reply/index-*.json)
list(GET index 0 index)
file(READ ${index} json)
string(JSON codemodel GET ${json} reply codemodel-v2 jsonFile)
file(READ ${WORK}/.cmake/api/v1/reply/${codemodel} json)
string(JSON ntargets LENGTH ${json} configurations 0 targets)
set(targets)
math(EXPR last "${ntargets} - 1")
foreach(i RANGE ${last})
  string(JSON name GET ${json} configurations 0 targets ${i} name)
  list(APPEND targets ${name})
endforeach()
list(SORT targets)
set(want outer rcpack rcpack_core)
if(NOT targets STREQUAL want)
  message(FATAL_ERROR "as a subproject rcpack should add only its library: targets are '${targets}', "
    "want '${want}'")
endif()
message(STATUS "targets: ${targets}")
file(STRINGS ${WORK}/CMakeCache.txt opts REGEX "^RCPACK_BUILD_[A-Z]+:BOOL=")
message(STATUS "options: ${opts}")

execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK} -j2
  RESULT_VARIABLE rc OUTPUT_FILE ${WORK}/build.log ERROR_FILE ${WORK}/build.err)
if(NOT rc EQUAL 0)
  file(READ ${WORK}/build.log log)
  message(FATAL_ERROR "build of the outer project failed:\n${log}")
endif()
execute_process(COMMAND ${WORK}/outer RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message(STATUS "outer: ${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the outer program failed (${rc})")
endif()
message(STATUS "subproject_library_only: rcpack built its library alone")
