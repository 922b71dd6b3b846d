#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest exported_symbols: librcpack.so exports exactly the functions of
include/rcpack.h - every one of them, and nothing else (no C++ kernel,
standard-library or Boost symbol that could clash inside a host program).

Usage: check_exports.py NM LIBRARY HEADER   (python3 stdlib)
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "capi", "fortran"))
import gen_fortran  # noqa: E402  (its header parser)


def main():
    nm, lib, header = sys.argv[1:4]
    out = subprocess.run([nm, "-D", "--defined-only", lib], check=True, stdout=subprocess.PIPE,
                         text=True).stdout
    exported = set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 3 and parts[1] != "A":  # "A": a version node, not a symbol
            exported.add(parts[2].split("@")[0])
    with open(header, encoding="utf-8") as fh:
        declared = {f.name for f in gen_fortran.parse_header(fh.read()).functions}
    failures = 0
    for name in sorted(exported - declared):
        print("exported but not in %s: %s" % (os.path.basename(header), name))
        failures += 1
    for name in sorted(declared - exported):
        print("declared but not exported (is rcpack.h included through capi/capi_util.hpp?): " + name)
        failures += 1
    for name in sorted(n for n in exported if not n.startswith("rcp_")):
        print("exported symbol without the rcp_ prefix: " + name)
        failures += 1
    print("%d symbols exported, %d functions declared, %d problems" % (len(exported), len(declared), failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
