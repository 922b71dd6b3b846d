#!/bin/sh
# CTest fortran_program_design: compile the committed Fortran module and
# tests/fortran_design.f90 with gfortran, link librcpack, run.
# Usage: fortran_design.sh GFORTRAN MODULE.f90 PROGRAM.f90 LIBDIR WORKDIR
set -eu
fc=$1 module=$2 program=$3 libdir=$4 work=$5
command -v "$fc" >/dev/null 2>&1 || { echo "gfortran not found ($fc): apt-get install gfortran" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$fc" -std=f2008 -Wall -Wextra -pedantic -Werror -c "$module" -o rcpack.o
"$fc" -std=f2008 -Wall -Wextra -pedantic -Werror -Wno-compare-reals -c "$program" -o program.o
"$fc" -o fortran_design rcpack.o program.o -L"$libdir" -lrcpack -Wl,-rpath,"$libdir"
./fortran_design
