#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest python_reference: the naive, independent Python implementation of
docs/algorithm.md (tests/reference/rp_reference.py) and `rcpack phi -n N`
agree to 1e-12 on single lognormals and on Table 2's mixtures at N = 2000.
Usage: check_rp_reference.py RCPACK_CLI"""
import json
import os
import subprocess
import sys

CLI = sys.argv[1]
REF = os.path.join(os.path.dirname(os.path.abspath(__file__)), "rp_reference.py")
CASES = [["1,0,1"], ["1,0.5,1"], ["1,1,1"], ["1,2,1"], ["1,0.3,0.5", "2,0,0.5"], ["1,0,0.5", "2,0.3,0.5"],
         ["1,0.3,0.5", "2,0.3,0.5"]]
N = "2000"
worst = 0.0
for comps in CASES:
    ref = float(subprocess.run([sys.executable, REF, "phi", N] + comps, check=True, capture_output=True,
                               text=True).stdout)
    args = sum((["--lognormal", c] for c in comps), [])
    ours = json.loads(subprocess.run([CLI, "phi", "-n", N, "--json"] + args, check=True, capture_output=True,
                                     text=True).stdout)["phi"]
    print("%-28s reference %.15f  rcpack %.15f  diff %+.1e" % (" ".join(comps), ref, ours, ours - ref))
    worst = max(worst, abs(ours - ref))
if worst > 1e-12:
    sys.exit("rcpack and the Python reference differ by %.1e > 1e-12" % worst)
print("largest difference %.1e" % worst)
