#!/bin/sh
# SPDX-License-Identifier: MIT
# CTest install_consumers: `cmake --install` into a temporary prefix, check
# the layout (SONAME, header, Fortran source, rcpack.pc, CMake package), build
# tests/packaging/install/consumer.c against it through pkg-config and through
# find_package(rcpack), run both, run the installed CLI; then move the prefix
# and do it again (the .pc file and the CMake package are relocatable).
# With --no-cli (a library-only build: tests/packaging/library_only.sh),
# the CLI must not be installed.
# Usage: test_install.sh CMAKE BUILD_DIR SOURCE_DIR WORK_DIR C_COMPILER [--no-cli]
set -eu
cmake=$1 build=$2 src=$3 work=$4 cc=$5 cli=${6:-}
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log"

check() { "$@" || { echo "FAILED: $*" >&2; exit 1; }; }

consume() {
  p=$1 tag=$2
  lib=$(ls "$p"/lib*/librcpack.so.* 2>/dev/null | head -n 1)
  check test -n "$lib"
  libdir=$(dirname "$lib")
  soname=$(objdump -p "$libdir/librcpack.so" | awk '$1 == "SONAME" {print $2}')
  echo "$tag: SONAME $soname"
  check test "$soname" = "librcpack.so.0"
  check test -L "$libdir/librcpack.so.0"
  check test -f "$p/include/rcpack.h"
  check test -f "$p/share/rcpack/fortran/rcpack.f90"
  check test -f "$p/share/rcpack/julia/RCPack.jl"
  check test -f "$libdir/pkgconfig/rcpack.pc"
  check test -f "$libdir/cmake/rcpack/rcpackConfig.cmake"

  # 1. pkg-config
  flags=$(PKG_CONFIG_PATH="$libdir/pkgconfig" pkg-config --cflags --libs rcpack)
  echo "$tag: pkg-config --cflags --libs rcpack: $flags"
  check test "$(PKG_CONFIG_PATH="$libdir/pkgconfig" pkg-config --modversion rcpack)" = "0.1.0"
  # shellcheck disable=SC2086
  "$cc" -std=c99 -Wall -Werror "$src/tests/packaging/install/consumer.c" $flags -lm -o "$work/consumer_pc_$tag"
  # From a fresh environment (no LD_LIBRARY_PATH): the rpath of the .pc's Libs.
  env -i PATH=/usr/bin:/bin "$work/consumer_pc_$tag"

  # 2. find_package(rcpack)
  rm -rf "$work/cmake_$tag"
  "$cmake" -S "$src/tests/packaging/install" -B "$work/cmake_$tag" -DCMAKE_PREFIX_PATH="$p" \
    -DCMAKE_C_COMPILER="$cc" >"$work/cmake_$tag.log"
  "$cmake" --build "$work/cmake_$tag" >>"$work/cmake_$tag.log"
  env -i PATH=/usr/bin:/bin "$work/cmake_$tag/consumer"

  # 3. the installed command line (RPATH $ORIGIN/../lib), or none
  if [ "$cli" = --no-cli ]; then
    check test ! -e "$p/bin/rcpack"
    echo "$tag: no command line installed (library only)"
    return 0
  fi
  out=$("$p/bin/rcpack" phi --lognormal 1,0.5,1 -n 16000)
  echo "$tag: $out"
  case $out in "phi = 0.707259088814 "*) ;; *) echo "FAILED: installed rcpack printed '$out'" >&2; exit 1;; esac
}

consume "$prefix" installed
mv "$prefix" "$work/moved"
consume "$work/moved" moved
echo "install_consumers: all checks passed"
