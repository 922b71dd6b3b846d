#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""bench/batch_throughput.py: jobs per second of rcpack batch.

  batch_throughput.py RCPACK [JOBS (10000)] [REPEATS (3)] [MPIEXEC]

JOBS random distributions, half one lognormal (sigma 0 to 2), half a
bimodal lognormal mixture (sigmas 0 to 1, size ratio 1 to 100, random
volumes), at the default tolerance (the N -> infinity limit to 1e-4). Runs,
alternated REPEATS times: 1 thread, 2 threads, and (with MPIEXEC) 2 MPI
ranks of 1 thread each; prints the median wall time of each, jobs per
second, the parallel efficiency against 1 thread, and checks the outputs
are the same bytes. Then the cost of a job inside a batch against the same
job as its own `rcpack phi` process (start-up included), on the first 300
jobs, one thread, medians of REPEATS.
"""
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time


def jobs_text(count, seed=2026):
    rng = random.Random(seed)
    lines = []
    for i in range(count):
        if rng.random() < 0.5:
            comps = [{"kind": "lognormal", "d43": 1.0, "sigma": round(rng.uniform(0, 2), 4), "volume": 1}]
        else:
            comps = [{"kind": "lognormal", "d43": 1.0, "sigma": round(rng.uniform(0, 1), 4),
                      "volume": round(rng.uniform(0.05, 1), 4)},
                     {"kind": "lognormal", "d43": round(10 ** rng.uniform(0, 2), 5), "sigma": round(rng.uniform(0, 1), 4),
                      "volume": round(rng.uniform(0.05, 1), 4)}]
        lines.append(json.dumps({"id": "j%05d" % i, "components": comps}))
    return "\n".join(lines) + "\n"


def timed(cmd, env=None):
    t = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    dt = time.perf_counter() - t
    if p.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr.decode()))
    return dt


def main():
    exe = os.path.abspath(sys.argv[1])
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 10000
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    mpiexec = sys.argv[4] if len(sys.argv) > 4 else None
    work = tempfile.mkdtemp(prefix="rcpack-batch-bench-")
    jobs = os.path.join(work, "jobs.jsonl")
    with open(jobs, "w") as f:
        f.write(jobs_text(count))
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    variants = [("1 thread", [exe, "batch", jobs, "-j", "1", "--overwrite", "-o"]),
                ("2 threads", [exe, "batch", jobs, "-j", "2", "--overwrite", "-o"])]
    if mpiexec:
        extra = []
        v = subprocess.run([mpiexec, "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env)
        if b"Open MPI" in v.stdout or b"OpenRTE" in v.stdout:
            extra = ["--oversubscribe"]
        variants.append(("2 MPI ranks x 1 thread",
                         [mpiexec, "-n", "2"] + extra + [exe, "batch", jobs, "-j", "1", "--overwrite", "-o"]))
    times = {name: [] for name, _ in variants}
    for r in range(repeats):
        for k, (name, cmd) in enumerate(variants):
            times[name].append(timed(cmd + [os.path.join(work, "out%d.csv" % k)], env))
    outs = []
    for k in range(len(variants)):
        with open(os.path.join(work, "out%d.csv" % k), "rb") as f:
            outs.append(f.read())
    same = all(o == outs[0] for o in outs)
    not_ok = sum(1 for line in outs[0].decode().splitlines()[2:] if ",ok," not in line)
    print("rcpack batch, %d jobs (half one lognormal, sigma 0-2; half bimodal, ratios 1-100), default tol 1e-4;"
          " median of %d alternated runs (wall time)" % (count, repeats))
    print("%-24s %10s %10s %11s" % ("run", "seconds", "jobs/s", "efficiency"))
    base = statistics.median(times[variants[0][0]])
    for name, _ in variants:
        t = statistics.median(times[name])
        workers = 1 if name.startswith("1 ") else 2
        print("%-24s %10.2f %10.1f %10.0f%%" % (name, t, count / t, 100.0 * base / (t * workers)))
    print("outputs identical: %s; jobs not ok: %d" % ("yes" if same else "NO", not_ok))

    # One job a process against the same jobs in one batch.
    m = min(300, count)
    sub = os.path.join(work, "sub.jsonl")
    lines = jobs_text(count).splitlines()[:m]
    with open(sub, "w") as f:
        f.write("\n".join(lines) + "\n")
    argvs = []
    for line in lines:
        args = [exe, "phi"]
        for c in json.loads(line)["components"]:
            args += ["--lognormal", "%r,%r,%r" % (c["d43"], c["sigma"], c["volume"])]
        argvs.append(args)
    per_process, in_batch = [], []
    for r in range(repeats):
        t = time.perf_counter()
        for a in argvs:
            subprocess.run(a, stdout=subprocess.DEVNULL, check=True)
        per_process.append((time.perf_counter() - t) / m)
        in_batch.append(timed([exe, "batch", sub, "-j", "1", "--overwrite", "-o", os.path.join(work, "sub.csv")]) / m)
    a, b = statistics.median(per_process), statistics.median(in_batch)
    print("a job as its own rcpack phi process: %.2f ms; in one batch (1 thread): %.2f ms; ratio %.2fx "
          "(first %d jobs, median of %d)" % (1e3 * a, 1e3 * b, a / b, m, repeats))


if __name__ == "__main__":
    main()
