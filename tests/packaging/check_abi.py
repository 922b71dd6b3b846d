#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest abi_compatible: compares librcpack.so with the committed ABI baseline
abi/librcpack.so.0.abi (libabigail; Debian package abigail-tools).

Fails when
  - abidiff reports ABIDIFF_ABI_INCOMPATIBLE_CHANGE (exit bit 8: a function or
    variable removed, ...) or an error (bits 1, 2);
  - with added symbols left out (--no-added-syms), any change remains: an
    existing function whose parameter or return types changed (libabigail
    reports that as ABIDIFF_ABI_CHANGE, bit 4, only).
Added functions are compatible and pass.

  check_abi.py ABIDIFF BASELINE LIBRARY HEADERS_DIR   the check
  check_abi.py --self-test ABIDIFF ABIDW CC WORKDIR   the check on tiny
      libraries: an addition passes; a removal and a changed parameter fail

Refresh the baseline (only for an intended change; an incompatible one also
needs a new SONAME major, RCPACK_VERSION_MAJOR / project VERSION):
  abidw --headers-dir include --drop-private-types --no-corpus-path --no-comp-dir-path --no-show-locs \\
        --drop-undefined-syms --out-file abi/librcpack.so.0.abi build/librcpack.so
"""
import os
import subprocess
import sys

INCOMPATIBLE = 8


def check(abidiff, baseline, library, headers):
    common = [abidiff, "--no-default-suppression", "--drop-private-types", "--hd2", headers, baseline, library]
    full = subprocess.run(common, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print("$ " + " ".join(common) + "   -> exit %d" % full.returncode)
    print(full.stdout)
    problems = []
    if full.returncode & (1 | 2):
        problems.append("abidiff failed (exit %d)" % full.returncode)
    if full.returncode & INCOMPATIBLE:
        problems.append("ABIDIFF_ABI_INCOMPATIBLE_CHANGE: an incompatible ABI change")
    changed = subprocess.run([abidiff, "--no-added-syms"] + common[1:], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
    if changed.returncode != 0:
        print("$ abidiff --no-added-syms ...   -> exit %d" % changed.returncode)
        print(changed.stdout)
        problems.append("existing functions changed (beyond added symbols)")
    for p in problems:
        print("ABI check: " + p)
    if not problems:
        print("ABI check: compatible with the baseline%s" % (" (symbols added)" if full.returncode else ""))
    return 1 if problems else 0


def self_test(abidiff, abidw, cc, work):
    os.makedirs(work, exist_ok=True)
    versions = {
        "base": "int rcp_a(long n, double *x) { return (int)n + (int)x[0]; }\nint rcp_b(void) { return 1; }\n",
        "added": "int rcp_a(long n, double *x) { return (int)n + (int)x[0]; }\nint rcp_b(void) { return 1; }\n"
                 "int rcp_c(double y) { return (int)y; }\n",
        "removed": "int rcp_a(long n, double *x) { return (int)n + (int)x[0]; }\n",
        "changed": "int rcp_a(int n, double *x) { return n + (int)x[0]; }\nint rcp_b(void) { return 1; }\n",
    }
    libs = {}
    for name, code in versions.items():
        d = os.path.join(work, name)
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "t.h"), "w") as fh:
            fh.write("int rcp_a(%s n, double *x);\nint rcp_b(void);\nint rcp_c(double y);\n"
                     % ("int" if name == "changed" else "long"))
        with open(os.path.join(d, "t.c"), "w") as fh:
            fh.write('#include "t.h"\n' + code)
        lib = os.path.join(d, "libt.so")
        subprocess.run([cc, "-g", "-shared", "-fPIC", "-o", lib, os.path.join(d, "t.c")], check=True)
        libs[name] = (lib, d)
    baseline = os.path.join(work, "base.abi")
    subprocess.run([abidw, "--headers-dir", libs["base"][1], "--no-corpus-path", "--out-file", baseline,
                    libs["base"][0]], check=True)
    expect = {"base": 0, "added": 0, "removed": 1, "changed": 1}
    bad = 0
    for name, want in expect.items():
        got = check(abidiff, baseline, libs[name][0], libs[name][1])
        print("self-test: %-8s -> %s (expected %s)\n" % (name, "fail" if got else "pass", "fail" if want else "pass"))
        bad += got != want
    return 1 if bad else 0


if __name__ == "__main__":
    import shutil
    tools = sys.argv[2:4] if sys.argv[1:2] == ["--self-test"] else sys.argv[1:2]
    for tool in tools:
        if not shutil.which(tool):
            print("check_abi.py: '%s' not found: apt-get install abigail-tools" % tool)
            sys.exit(1)
    if sys.argv[1:2] == ["--self-test"]:
        sys.exit(self_test(*sys.argv[2:6]))
    sys.exit(check(*sys.argv[1:5]))
