# cmake --install: the shared library (SONAME librcpack.so.<major>), the
# header, the Fortran module source, the Julia module, the CLI, a pkg-config
# file rcpack.pc and a CMake package (find_package(rcpack) ->
# rcpack::rcpack). Included from the top-level CMakeLists.txt.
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
install(FILES ${PROJECT_SOURCE_DIR}/capi/fortran/rcpack.f90 DESTINATION ${RCPACK_FORTRAN_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/capi/julia/RCPack.jl DESTINATION ${RCPACK_JULIA_DIR})
install(TARGETS rcpack_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# pkg-config: paths relative to the .pc file (${pcfiledir}), so that
# `cmake --install --prefix P` gives a correct file for any P.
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
