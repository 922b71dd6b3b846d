#!/bin/sh
# SPDX-License-Identifier: MIT
# .ci/run's library-only stage: the library needs a C++ compiler, CMake and
# Boost, nothing else. Configures rcpack with the command line, the
# benchmarks and the tests off, with cJSON, GTest, MPI, GSL and the rest
# looked for as absent (CMAKE_DISABLE_FIND_PACKAGE_*: a REQUIRED search of
# one fails the configure) and with no C compiler (CMAKE_C_COMPILER names
# none: enabling C would fail); builds it; checks that only the library was
# configured; then tests/packaging/install/test_install.sh --no-cli installs
# it and builds and runs a C program against the prefix (pkg-config and
# find_package, moved prefix too).
# Usage: library_only.sh SOURCE_DIR WORK_DIR [C_COMPILER for the consumer]
set -eu
src=$1 work=$2 cc=${3:-cc}
rm -rf "$work" && mkdir -p "$work"
# Absolute paths: the install test configures consumers in other folders.
src=$(cd "$src" && pwd) work=$(cd "$work" && pwd)
build=$work/build
t0=$(date +%s)
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DRCPACK_BUILD_CLI=OFF -DRCPACK_BUILD_BENCHMARKS=OFF -DRCPACK_BUILD_TESTS=OFF \
  -DCMAKE_C_COMPILER=/nonexistent/no-c-compiler \
  -DCMAKE_DISABLE_FIND_PACKAGE_cJSON=ON -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON -DCMAKE_DISABLE_FIND_PACKAGE_GSL=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_Threads=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_OpenMP=ON >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; echo "FAILED: library-only configure" >&2; exit 1; }
for d in cli bench tests; do
  [ ! -e "$build/$d" ] || { echo "FAILED: a library-only configure added $d/" >&2; exit 1; }
done
if ls "$build"/CMakeFiles/*/CMakeCCompiler.cmake >/dev/null 2>&1; then
  echo "FAILED: a library-only configure enabled C" >&2; exit 1
fi
t1=$(date +%s)
cmake --build "$build" -j2 >"$work/build.log" 2>&1 ||
  { tail -n 40 "$work/build.log"; echo "FAILED: library-only build" >&2; exit 1; }
t2=$(date +%s)
echo "library only: configure $((t1 - t0)) s, build $((t2 - t1)) s (no cJSON, GTest, MPI, GSL, C compiler)"
sh "$src/tests/packaging/install/test_install.sh" cmake "$build" "$src" "$work/install" "$cc" --no-cli
