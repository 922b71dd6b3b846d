# SPDX-License-Identifier: MIT
# cmake --install: the shared library (SONAME librcpack.so.<major>), the
# header, the Fortran module source, the Julia module, the CLI (when built:
# RCPACK_BUILD_CLI), a pkg-config file rcpack.pc, a CMake package
# (find_package(rcpack) -> rcpack::rcpack) and the Python package. Included
# from the top-level CMakeLists.txt.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

target_include_directories(rcpack PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

set(RCPACK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rcpack)
set(RCPACK_FORTRAN_DIR ${CMAKE_INSTALL_DATADIR}/rcpack/fortran)
set(RCPACK_JULIA_DIR ${CMAKE_INSTALL_DATADIR}/rcpack/julia)

install(TARGETS rcpack EXPORT rcpackTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/rcpack.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The terms: MIT, and what a build linked with GSL is distributed under (NOTICE).
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/NOTICE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/capi/fortran/rcpack.f90 DESTINATION ${RCPACK_FORTRAN_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/capi/julia/RCPack.jl DESTINATION ${RCPACK_JULIA_DIR})
if(RCPACK_BUILD_CLI)
  install(TARGETS rcpack_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# pkg-config: paths relative to the .pc file (${pcfiledir}), so that
# `cmake --install --prefix P` gives a correct file for any P. Libs carries
# an rpath (-Wl,-rpath: ELF and Apple linkers, through the compiler driver),
# so that a program linked with `pkg-config --libs rcpack` finds the library
# wherever the prefix is, without LD_LIBRARY_PATH or ldconfig.
if(UNIX)
  set(RCPACK_PC_RPATH " -Wl,-rpath,\${libdir}")
else()
  set(RCPACK_PC_RPATH "")
endif()
foreach(kind LIBDIR INCLUDEDIR DATADIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${kind}}")
    set(RCPACK_PC_${kind} "${CMAKE_INSTALL_${kind}}")
  else()
    set(RCPACK_PC_${kind} "\${prefix}/${CMAKE_INSTALL_${kind}}")
  endif()
endforeach()
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(RCPACK_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH rel "/root/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/root")
  string(REGEX REPLACE "/$" "" rel "${rel}")
  set(RCPACK_PC_PREFIX "\${pcfiledir}/${rel}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/rcpack.pc.in ${PROJECT_BINARY_DIR}/rcpack.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rcpack.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# CMake package.
install(EXPORT rcpackTargets NAMESPACE rcpack:: DESTINATION ${RCPACK_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rcpackConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rcpackConfig.cmake
  INSTALL_DESTINATION ${RCPACK_CMAKE_DIR}
  PATH_VARS RCPACK_FORTRAN_DIR RCPACK_JULIA_DIR)
# One SONAME per major version: a package of the same major is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rcpackConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rcpackConfig.cmake ${PROJECT_BINARY_DIR}/rcpackConfigVersion.cmake
  DESTINATION ${RCPACK_CMAKE_DIR})

# The Python package (python/rcpack) into the site-packages of the
# interpreter that has numpy (RCPACK_PYTHON, found in tests/ or given), with
# _install.py naming the installed library, written at install time so that
# `cmake --install --prefix P` points it at P.
find_package(Python3 COMPONENTS Interpreter)
set(RCPACK_PYTHON_CANDIDATES ${Python3_EXECUTABLE} /usr/bin/python3)
if(NOT RCPACK_PYTHON)
  foreach(py ${RCPACK_PYTHON_CANDIDATES})
    execute_process(COMMAND ${py} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(RCPACK_PYTHON ${py} CACHE FILEPATH "Python interpreter (with numpy) for the rcpack package")
      break()
    endif()
  endforeach()
endif()
if(RCPACK_PYTHON)
  execute_process(COMMAND ${RCPACK_PYTHON} -c
    "import sys; v = '%d.%d' % sys.version_info[:2]; print('lib/python%s/%s' % (v, 'dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages'))"
    OUTPUT_VARIABLE rcpack_py_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(RCPACK_PYTHON_DIR ${rcpack_py_dir} CACHE STRING "Where the Python package goes, relative to the prefix")
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/rcpack DESTINATION ${RCPACK_PYTHON_DIR}
          PATTERN "__pycache__" EXCLUDE PATTERN "_install.py" EXCLUDE)
  install(CODE "file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${RCPACK_PYTHON_DIR}/rcpack/_install.py\"
    \"# Written by cmake --install: the library this package uses.\\nLIBRARY = '\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/librcpack.so.${PROJECT_VERSION_MAJOR}'\\n\")")
  message(STATUS "rcpack: Python package with ${RCPACK_PYTHON} into <prefix>/${RCPACK_PYTHON_DIR}")
else()
  message(STATUS "rcpack: no Python interpreter with numpy: the Python package is not installed (apt-get install python3-numpy)")
endif()
