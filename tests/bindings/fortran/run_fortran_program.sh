#!/bin/sh
# SPDX-License-Identifier: MIT
# CTest fortran_program_*: compiles the committed module capi/fortran/rcpack.f90
# and one program of tests/bindings/fortran with gfortran, links librcpack,
# runs it.
# Usage: run_fortran_program.sh GFORTRAN MODULE.f90 PROGRAM.f90 LIBDIR WORKDIR [FLAG...]
set -eu
fc=$1 module=$2 program=$3 libdir=$4 work=$5
shift 5  # the rest: extra compiler flags (e.g. -fopenmp)
command -v "$fc" >/dev/null 2>&1 || { echo "gfortran not found ($fc): apt-get install gfortran" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$fc" -std=f2008 -Wall -Wextra -pedantic -Werror -c "$module"
"$fc" -std=f2008 -Wall -Wextra -pedantic -Werror -Wno-compare-reals "$@" -c "$program" -o program.o
"$fc" "$@" -o program rcpack.o program.o -L"$libdir" -lrcpack -Wl,-rpath,"$libdir"
./program
