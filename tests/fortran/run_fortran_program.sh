#!/bin/sh
# CTest fortran_program: compiles the committed module capi/fortran/rcpack.f90
# and tests/fortran/test_rcpack.f90 with gfortran, links librcpack, runs it.
# Usage: run_fortran_program.sh GFORTRAN MODULE.f90 PROGRAM.f90 LIBDIR WORKDIR
set -eu
fc=$1 module=$2 program=$3 libdir=$4 work=$5
command -v "$fc" >/dev/null 2>&1 || { echo "gfortran not found ($fc): apt-get install gfortran" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$fc" -std=f2008 -Wall -Wextra -pedantic -Werror -c "$module"
"$fc" -std=f2008 -Wall -Wextra -pedantic -Werror -Wno-compare-reals -c "$program"
"$fc" -o test_rcpack rcpack.o test_rcpack.o -L"$libdir" -lrcpack -Wl,-rpath,"$libdir"
./test_rcpack
