#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Wall time of `rcpack phi` with its default (the N -> infinity limit to
1e-4, automatic cap), process start included, against phi at the paper's
fixed N: the Table 1 lognormals, the 60-class measured distribution of
tests/data/psd (0.1 to 1000 um) and the 50/50 mixture of size ratio 1e5.
Median of REPEATS runs each, the two modes alternated.

  python3 bench/cli_default.py build/cli/rcpack [REPEATS]
"""
import json
import os
import statistics
import subprocess
import sys
import time

EXE = sys.argv[1]
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 5
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "psd")
CASES = [("lognormal sigma 0", ["--lognormal", "1,0,1"], "64000"),
         ("lognormal sigma 0.5", ["--lognormal", "1,0.5,1"], "64000"),
         ("lognormal sigma 1", ["--lognormal", "1,1,1"], "64000"),
         ("60-class PSD 0.1-1000 um", ["--psd", os.path.join(os.path.normpath(DATA), "plain_laser.csv")], "64000"),
         ("mono 1 + mono 1e5, 50/50", ["--mono", "1,0.5", "--mono", "100000,0.5"], "16000")]


def timed(args):
    t0 = time.perf_counter()
    p = subprocess.run([EXE, "phi"] + args + ["--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    dt = time.perf_counter() - t0
    if p.returncode not in (0, 1):
        sys.exit("%s: exit %d: %s" % (args, p.returncode, p.stderr))
    return dt, json.loads(p.stdout)


print("rcpack phi: default (limit, tol 1e-4) against -n N; wall time with process start, median of %d" % REPEATS)
print("%-26s %-22s %9s %11s %9s | %-16s %9s" % ("case", "default: phi +- err", "N used", "converged",
                                                  "ms", "-n N: phi", "ms"))
for name, args, n in CASES:
    lim, fix = [], []
    for _ in range(REPEATS):
        dt, out_l = timed(args)
        lim.append(dt)
        dt, out_f = timed(args + ["-n", n])
        fix.append(dt)
    print("%-26s %.6f +- %.1e %11d %11s %9.1f | %-6s %.6f %9.1f" % (
        name, out_l["phi"], out_l["err"] if out_l["err"] is not None else float("inf"), out_l["n"],
        "yes" if out_l["converged"] else "no", 1e3 * statistics.median(lim), n, out_f["phi"],
        1e3 * statistics.median(fix)))
