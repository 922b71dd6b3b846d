#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The size-distribution reader on long lists (docs/performance.md).

An image-analysis export has a row per particle: a lognormal diameter list
(median 60 um, sigma 0.5, three decimals, header diameter_um; made here,
from a fixed seed, in the temporary directory) of 1e3 to 1e7 rows is read
and packed by

  rcpack phi -n 1000 --psd FILE         the command line
  rcp_dist_add_psd_file + rcp_phi       the C API (through ctypes)
  rcpack.Distribution().add_psd_file    the Python package

each in a process of its own, against awk '{s+=$1}' on the same file. For
each: the best wall time of --repeat runs (for the C API and Python, of the
call and rcp_phi alone, timed inside the process), the CPU time (user +
system, in the 10 ms steps of /usr/bin/time) of the whole process, and the resident memory above the same command's on a 10-row
file (max RSS from /usr/bin/time), in bytes a row. With --old RCPACK, an older
build's command line is run side by side (up to --old-max-rows rows).

With --old-library, the corpus of tests/data/psd (tables and cumulative
curves) is first read by both libraries, alternated, in microseconds a read.

  bench/psd_reader.py --rcpack BUILD/cli/rcpack --library BUILD/librcpack.so \
      [--old OLD/cli/rcpack --old-library OLD/librcpack.so] [--plot bench/results/psd_reader.png]
"""
import argparse
import math
import os
import random
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))

C_API_CHILD = r'''
import ctypes, sys, time
lib = ctypes.CDLL(sys.argv[1])
class Info(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_int64), ("pad", ctypes.c_char * 1024)]
lib.rcp_dist_create.argtypes = [ctypes.POINTER(ctypes.c_void_p)]
lib.rcp_dist_add_psd_file.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_int,
                                      ctypes.c_double, ctypes.c_void_p]
lib.rcp_phi.argtypes = [ctypes.c_void_p, ctypes.c_int64, ctypes.POINTER(ctypes.c_double)]
d = ctypes.c_void_p()
assert lib.rcp_dist_create(ctypes.byref(d)) == 0
t = time.perf_counter()
s = lib.rcp_dist_add_psd_file(d, sys.argv[2].encode(), 0, 0, 1.0, None)
phi = ctypes.c_double()
assert s == 0 and lib.rcp_phi(d, 1000, ctypes.byref(phi)) == 0, s
print("%.9f %.17g" % (time.perf_counter() - t, phi.value))
'''

CORPUS_CHILD = r'''
import ctypes, sys, time
lib = ctypes.CDLL(sys.argv[1])
lib.rcp_dist_create.argtypes = [ctypes.POINTER(ctypes.c_void_p)]
lib.rcp_dist_destroy.argtypes = [ctypes.c_void_p]
lib.rcp_dist_add_psd.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int64, ctypes.c_int, ctypes.c_int,
                                 ctypes.c_double, ctypes.c_void_p]
reps = int(sys.argv[2])
for path in sys.argv[3:]:
    text = open(path, "rb").read()
    d = ctypes.c_void_p()
    lib.rcp_dist_create(ctypes.byref(d))
    t = time.perf_counter()
    for _ in range(reps):
        lib.rcp_dist_add_psd(d, text, len(text), 0, 0, 1.0, None)
    print("%.9f" % ((time.perf_counter() - t) / reps))
    lib.rcp_dist_destroy(d)
'''

PYTHON_CHILD = r'''
import sys, time
sys.path.insert(0, sys.argv[1])
import rcpack
t = time.perf_counter()
d = rcpack.Distribution().add_psd_file(sys.argv[2])
phi = d.phi(1000)
print("%.9f %.17g" % (time.perf_counter() - t, phi))
'''


def make_list(path, rows):
    """rows lognormal diameters, deterministic, unless the file is there already."""
    if os.path.exists(path) and os.path.getsize(path) > 0:
        return
    rng = random.Random(20260101 + rows)
    mu = math.log(60.0)
    with open(path + ".part", "w") as f:
        f.write("diameter_um\n")
        left = rows
        while left:
            k = min(left, 100000)
            f.write("".join("%.3f\n" % math.exp(mu + 0.5 * rng.gauss(0.0, 1.0)) for _ in range(k)))
            left -= k
    os.replace(path + ".part", path)


def run(cmd, env=None):
    """Wall seconds, CPU seconds, max RSS in bytes, stdout of one run. The
    command runs under /usr/bin/time, whose own small process forks it: a
    child forked from this interpreter would count the interpreter's pages
    in its max RSS."""
    with tempfile.NamedTemporaryFile("r") as rep:
        t = time.perf_counter()
        p = subprocess.run(["/usr/bin/time", "-o", rep.name, "-f", "%M %U %S"] + cmd, capture_output=True, env=env)
        wall = time.perf_counter() - t
        if p.returncode != 0:
            sys.exit("failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr.decode(errors="replace")))
        rss_kb, user, system = rep.read().split()[-3:]
    return wall, float(user) + float(system), int(rss_kb) * 1024, p.stdout.decode()


def best(cmd, repeat, env=None):
    runs = [run(cmd, env) for _ in range(repeat)]
    return min(runs, key=lambda r: r[0])


def corpus_side_by_side(a, reps=200, rounds=5):
    """rcp_dist_add_psd on each file of tests/data/psd (the tables and curves,
    tens to thousands of rows), the two libraries alternated; best of rounds."""
    data = os.path.join(HERE, "..", "tests", "data", "psd")
    files = sorted(os.path.join(data, f) for f in os.listdir(data) if f.endswith((".csv", ".txt", ".tsv")))
    times = {"old": [float("inf")] * len(files), "new": [float("inf")] * len(files)}
    for _ in range(rounds):
        for k, lib in (("old", a.old_library), ("new", a.library)):
            out = subprocess.run([a.python, "-c", CORPUS_CHILD, os.path.abspath(lib), str(reps)] + files,
                                 capture_output=True, check=True).stdout.decode().split()
            times[k] = [min(t, float(x)) for t, x in zip(times[k], out)]
    print("# corpus: rcp_dist_add_psd, microseconds a read (best of %d rounds of %d, libraries alternated)" %
          (rounds, reps))
    print("file old_us new_us new/old")
    logs = []
    for f, o, n in zip(files, times["old"], times["new"]):
        logs.append(math.log(n / o))
        print("%s %.1f %.1f %.3f" % (os.path.basename(f), 1e6 * o, 1e6 * n, n / o))
    print("# corpus: geometric mean new/old %.3f over %d files" % (math.exp(sum(logs) / len(logs)), len(files)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rcpack", required=True)
    ap.add_argument("--library", required=True, help="the librcpack of the same build")
    ap.add_argument("--old", help="an older build's rcpack, run side by side")
    ap.add_argument("--old-max-rows", type=float, default=2e6)
    ap.add_argument("--rows", default="1e3,1e4,1e5,1e6,2e6,1e7")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--dir", default=os.path.join(tempfile.gettempdir(), "rcpack_psd_reader"))
    ap.add_argument("--python", default=sys.executable, help="the interpreter for the Python package")
    ap.add_argument("--plot", help="a PNG of time and memory a row (gnuplot)")
    ap.add_argument("--old-library", help="an older build's librcpack: the corpus of tests/data/psd read by both")
    a = ap.parse_args()
    os.makedirs(a.dir, exist_ok=True)
    sizes = [int(float(x)) for x in a.rows.split(",")]
    env = dict(os.environ, RCPACK_LIBRARY=os.path.abspath(a.library))
    pkg = os.path.join(HERE, "..", "python")

    def tools(path, rows):
        t = {
            "cli": [a.rcpack, "phi", "-n", "1000", "--psd", path],
            "capi": [a.python, "-c", C_API_CHILD, os.path.abspath(a.library), path],
            "python": [a.python, "-c", PYTHON_CHILD, pkg, path],
        }
        if a.old and rows <= a.old_max_rows:
            t["old"] = [a.old, "phi", "-n", "1000", "--psd", path]
        return t

    if a.old_library:
        corpus_side_by_side(a)
    base_file = os.path.join(a.dir, "diameters_10.txt")
    make_list(base_file, 10)
    base = {k: best(c, a.repeat, env)[2] for k, c in tools(base_file, 10).items()}
    if a.old:
        base["old"] = best([a.old, "phi", "-n", "1000", "--psd", base_file], a.repeat)[2]
    print("# rcpack psd reader: %s; base RSS (10 rows): %s" %
          (a.rcpack, ", ".join("%s %.1f MB" % (k, v / 1e6) for k, v in base.items())))
    cols = ["rows", "MB", "awk_s", "awk_cpu"]
    for k in ["cli", "capi", "python", "old"]:
        if k != "old" or a.old:
            cols += [k + "_s", k + "_cpu", k + "_x_awk", k + "_cpu_x_awk", k + "_B_row"]
    print(" ".join(cols))
    table = []
    for rows in sizes:
        path = os.path.join(a.dir, "diameters_%d.txt" % rows)
        make_list(path, rows)
        awk = best(["awk", "{s+=$1}", path], a.repeat)
        line = {"rows": rows, "MB": os.path.getsize(path) / 1e6, "awk_s": awk[0], "awk_cpu": awk[1]}
        phis = {}
        for k, cmd in tools(path, rows).items():
            w, c, rss, out = best(cmd, a.repeat, env)
            phis[k] = out.split()[-1] if k in ("capi", "python") else out.split("=")[1].split()[0]
            if k in ("capi", "python"):  # the call's own wall time, without the interpreter's start
                w = float(out.split()[0])
            ratio = lambda x, y: x / y if y > 0 else float("nan")  # CPU times are in 10 ms steps
            line.update({k + "_s": w, k + "_cpu": c, k + "_x_awk": ratio(w, awk[0]), k + "_cpu_x_awk": ratio(c, awk[1]),
                         k + "_B_row": (rss - base[k]) / rows})
        print(" ".join(("%d" % line[c] if c == "rows" else "%.4g" % line[c]) if c in line else "-" for c in cols),
              flush=True)
        # One reader: the C API and Python give the same phi, and so do the two command lines.
        if phis["capi"] != phis["python"] or ("old" in phis and phis["old"] != phis["cli"]):
            sys.exit("phi differs between the ways of reading the %d-row list: %s" % (rows, phis))
        table.append(line)
    if a.plot:
        dat = os.path.join(a.dir, "psd_reader.dat")
        with open(dat, "w") as f:
            for line in table:
                f.write(" ".join("%.6g" % line.get(c, float("nan")) for c in cols) + "\n")
        ix = {c: i + 1 for i, c in enumerate(cols)}
        series = [("cli", "rcpack phi"), ("capi", "C API"), ("python", "Python")] + ([("old", "before")] if a.old else [])
        time_plots = ", ".join("'%s' u 1:(1e6*$%d/$1) w lp t '%s'" % (dat, ix[k + "_s"], t) for k, t in series)
        time_plots += ", '%s' u 1:(1e6*$%d/$1) w lp t 'awk' dt 2" % (dat, ix["awk_s"])
        mem_plots = ", ".join("'%s' u 1:%d w lp t '%s'" % (dat, ix[k + "_B_row"], t) for k, t in series)
        script = "\n".join([
            "set terminal pngcairo size 1100,450",
            "set output '%s'" % a.plot,
            "set multiplot layout 1,2",
            "set logscale x; set format x '10^{%L}'; set xlabel 'rows'; set grid; set key top right",
            "set xrange [500:2e7]",
            "set logscale y; set ylabel 'wall time per row (us)'",
            "plot " + time_plots,
            "set key bottom left",
            "set ylabel 'resident bytes per row above a 10-row file'; set yrange [1:*]",
            "plot " + mem_plots,
            "unset multiplot",
        ])
        subprocess.run(["gnuplot"], input=script.encode(), check=True)
        print("# plot: %s" % a.plot)


if __name__ == "__main__":
    main()
