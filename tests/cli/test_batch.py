#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest cli_batch_*: rcpack batch.

  cli_batch_values     each row is what rcpack phi --json gives for the job;
                       CSV and JSON Lines input and output agree; "columns":
                       "each" makes a job of each sample of a file
  cli_batch_threads    the same bytes with 1, 2, 5 and the default (all) threads
  cli_batch_resume     a run killed with SIGKILL at several moments leaves only
                       whole rows, and --resume completes it to the bytes of
                       an uninterrupted run (also one whose jobs expand into
                       columns); a row cut short is dropped
  cli_batch_bad        bad jobs get rows naming their line (the batch runs on);
                       a bad input, output or --resume: exit 2, nothing touched
  cli_batch_progress   the progress line on a terminal only
  cli_batch_outputs    -o through a symlink (new, --overwrite, --resume): the
                       file it names is written, the link kept, as rcpack phi
                       --rods does (test_cli.py Outputs)
  cli_batch_mpi_identical  2 MPI ranks give the bytes of 1 process, jobs
                       expanded into columns too (needs MPIEXEC; run only
                       when rcpack is built with MPI)

Usage: test_batch.py RCPACK_EXECUTABLE DATA_DIR WORKDIR [MPIEXEC] TestCase...
(python3 stdlib)
"""
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import unittest

EXE = DATA = WORK = MPIEXEC = None


def run(args, **kw):
    return subprocess.run([EXE] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=900, **kw)


def path(name):
    return os.path.join(WORK, name)


def write(name, text):
    with open(path(name), "w") as f:
        f.write(text)
    return path(name)


def read(name):
    with open(path(name), "rb") as f:
        return f.read()


def lognormal(d43, sigma, volume=1.0):
    return {"kind": "lognormal", "d43": d43, "sigma": sigma, "volume": volume}


def random_jobs(count, seed, tol=None, n=None):
    """Random lognormals and bimodal lognormal mixtures (sigma 0 to 2, size
    ratios up to 100), as the benchmark's."""
    rng = random.Random(seed)
    lines = []
    for i in range(count):
        if rng.random() < 0.5:
            comps = [lognormal(1.0, round(rng.uniform(0, 2), 3))]
        else:
            comps = [lognormal(1.0, round(rng.uniform(0, 1), 3), round(rng.uniform(0.05, 1), 3)),
                     lognormal(round(10 ** rng.uniform(0, 2), 4), round(rng.uniform(0, 1), 3),
                               round(rng.uniform(0.05, 1), 3))]
        job = {"id": "job-%04d" % i, "components": comps}
        if tol:
            job["tol"] = tol
        if n:
            job["n"] = n
        lines.append(json.dumps(job))
    return "\n".join(lines) + "\n"


def csv_rows(data):
    """The rows of a CSV output (after its '#' line and column names)."""
    import csv
    import io
    lines = data.decode().splitlines(True)
    assert lines[0].startswith("# rcpack batch "), lines[0]
    return list(csv.DictReader(io.StringIO("".join(lines[1:]))))


class Values(unittest.TestCase):
    JOBS = [
        {"id": "mix", "components": [lognormal(1.0, 0.3, 0.5), {"kind": "mono", "d": 2.0, "volume": 0.5}]},
        {"id": "fixed", "components": [lognormal(1.0, 0.5)], "n": 16000},
        {"id": "capped", "components": [lognormal(1.0, 1.0)], "tol": 1e-5, "n": 2000000},
        {"id": "psd", "components": [{"kind": "psd", "path": "psd/microtrac_pass.csv", "volume": 1}]},
        {"id": 17, "components": [lognormal(1.0, 0.5, 2), {"kind": "psd", "path": "psd/sieve_en933_passing.csv",
                                                            "volume": 1, "format": "auto", "unit": "mm"}]},
    ]
    PHI_ARGS = [
        ["--lognormal", "1.0,0.3,0.5", "--mono", "2.0,0.5"],
        ["--lognormal", "1.0,0.5,1", "-n", "16000"],
        ["--lognormal", "1.0,1.0,1", "--tol", "1e-5", "-n", "2000000"],
        ["--psd", os.path.join("{data}", "psd/microtrac_pass.csv")],
        ["--lognormal", "1.0,0.5,2", "--psd-unit", "mm", "--psd", os.path.join("{data}", "psd/sieve_en933_passing.csv")],
    ]

    def test_rows_equal_rcpack_phi(self):
        jobs = write("values.jsonl", "".join(json.dumps(j) + "\n" for j in self.JOBS))
        p = run(["batch", jobs, "--output-format", "jsonl", "--psd-dir", DATA])
        self.assertEqual(p.returncode, 0, p.stderr)
        lines = p.stdout.decode().splitlines()
        head = json.loads(lines[0])
        self.assertEqual(head["jobs"], len(self.JOBS))
        rows = [json.loads(l) for l in lines[1:]]
        self.assertEqual([r["id"] for r in rows], ["mix", "fixed", "capped", "psd", "17"])
        self.assertEqual([r["line"] for r in rows], [1, 2, 3, 4, 5])
        for row, args in zip(rows, self.PHI_ARGS):
            args = [a.replace("{data}", DATA) for a in args]
            q = run(["phi", "--json"] + args)
            self.assertEqual(q.returncode, 0, q.stderr)
            ref = json.loads(q.stdout)
            self.assertEqual(row["status"], "ok", row)
            self.assertEqual(row["phi"], ref["phi"], (row, args))  # the same double
            self.assertEqual(row["n_used"], ref["n"])
            self.assertEqual(row["mode"], "limit" if ref["limit"] else "fixed")
            self.assertEqual(row["err"], ref.get("err"))
            self.assertEqual(row["warnings"], ref["warnings"])
        self.assertAlmostEqual(rows[1]["phi"], 0.707259088814, delta=5e-13)  # docs/algorithm.md

    def test_a_directory_of_instrument_exports(self):
        """A quality-control lab's directory: every export of the corpus
        (laser diffraction, sieves, image analysis; good and bad) as a job,
        against rcpack phi --psd on the same file."""
        src = os.path.join(DATA, "psd")
        names = sorted(n for n in os.listdir(src) if not n.endswith(".py"))
        self.assertGreater(len(names), 15)
        jobs = write("lab.jsonl", "".join(json.dumps({"id": n, "components": [
            {"kind": "psd", "path": n, "volume": 1}]}) + "\n" for n in names))
        p = run(["batch", jobs, "--psd-dir", src, "--output-format", "jsonl"])
        self.assertEqual(p.returncode, 1, p.stderr)  # the corpus has bad files
        rows = [json.loads(l) for l in p.stdout.decode().splitlines()[1:]]
        self.assertEqual([r["id"] for r in rows], names)
        bad = 0
        for row in rows:
            q = run(["phi", "--json", "--psd", os.path.join(src, row["id"])])
            if q.returncode == 0:
                ref = json.loads(q.stdout)
                self.assertEqual((row["status"], row["phi"], row["err"], row["n_used"]),
                                 ("ok", ref["phi"], ref["err"], ref["n"]), row["id"])
            else:
                bad += 1
                self.assertEqual(q.returncode, 2, q.stderr)
                self.assertEqual(row["status"], "bad_job", row)
                reason = q.stderr.decode().split("': ", 1)[1].strip()
                # the reader's own words, then each its spelling of the option that would decide
                words = reason.split(" with --psd-", 1)[0]
                self.assertTrue(row["message"].endswith(reason) if words == reason else
                                words + ' with "' in row["message"], (row["message"], reason))
                self.assertNotIn("--psd-", row["message"])
                self.assertNotIn("RCP_", row["message"])
        self.assertGreater(bad, 5)
        self.assertGreater(len(rows) - bad, 5)

    def test_columns_each_makes_a_job_of_each_sample(self):
        """A day's measurements in one export: "columns": "each" makes one
        job, and one row, of each sample column, ID#K, each what rcpack phi
        --psd-column K gives; "column" picks one."""
        two = "psd/two_samples.csv"
        psd = lambda path, **kw: dict({"kind": "psd", "path": path}, **kw)
        jobs = [
            {"id": "day", "components": [psd(two, columns="each")], "n": 16000},
            {"id": "one", "components": [psd("psd/plain_powder.csv", columns="each")], "n": 16000},
            {"id": "A", "components": [psd(two, column="Sample A (%)")], "n": 16000},
            {"id": "B", "components": [psd(two, column=4)], "n": 16000},
            {"id": "mixed", "components": [lognormal(3.0, 0.2, 0.5), psd(two, columns="each", volume=0.5)],
             "n": 16000},
            {"id": "records", "components": [psd("psd/mastersizer3000_records.csv", columns="each")], "n": 16000},
            {"id": "decided", "components": [psd(two, columns="each", decimal="point", format="classes")],
             "n": 16000},
        ]
        p = run(["batch", write("each.jsonl", "".join(json.dumps(j) + "\n" for j in jobs)), "--output-format",
                 "jsonl", "--psd-dir", DATA])
        self.assertEqual(p.returncode, 0, p.stderr)
        lines = p.stdout.decode().splitlines()
        rows = [json.loads(l) for l in lines[1:]]
        self.assertEqual(json.loads(lines[0])["jobs"], len(rows))  # the head counts the rows
        self.assertEqual([(r["id"], r["line"]) for r in rows],
                         [("day#3", 1), ("day#4", 1), ("one#3", 2), ("A", 3), ("B", 4), ("mixed#3", 5),
                          ("mixed#4", 5), ("records#2", 6), ("records#3", 6), ("decided#3", 7), ("decided#4", 7)])
        self.assertTrue(all(r["status"] == "ok" for r in rows), rows)
        by_id = {r["id"]: r for r in rows}
        for ids, args in ((("day#3", "A", "decided#3"), ["--psd-column", "3", "--psd", two]),
                          (("day#4", "B", "decided#4"), ["--psd-column", "4", "--psd", two]),
                          (("one#3",), ["--psd", "psd/plain_powder.csv"]),
                          (("mixed#3",), ["--lognormal", "3,0.2,0.5", "--psd-column", "3", "--psd", two + ",0.5"]),
                          (("mixed#4",), ["--lognormal", "3,0.2,0.5", "--psd-column", "4", "--psd", two + ",0.5"]),
                          (("records#2",), ["--psd-column", "2", "--psd", "psd/mastersizer3000_records.csv"]),
                          (("records#3",), ["--psd-column", "3", "--psd", "psd/mastersizer3000_records.csv"])):
            q = run(["phi", "--json", "-n", "16000"] + args, cwd=DATA)
            self.assertEqual(q.returncode, 0, q.stderr)
            ref = json.loads(q.stdout)
            for i in ids:
                self.assertEqual((by_id[i]["phi"], by_id[i]["n_used"], by_id[i]["warnings"]),
                                 (ref["phi"], ref["n"], ref["warnings"]), (i, args))  # the same double
        twins = [json.loads(run(["phi", "--json", "-n", "16000", "--psd", os.path.join(DATA, "psd", f)]).stdout)["phi"]
                 for f in ("plain_powder.csv", "plain_powder_q.csv")]
        self.assertAlmostEqual(by_id["day#3"]["phi"], twins[0], delta=1e-12)
        self.assertAlmostEqual(by_id["day#4"]["phi"], twins[1], delta=1e-12)
        self.assertNotEqual(by_id["day#3"]["phi"], by_id["day#4"]["phi"])
        # CSV output: the same rows
        c = run(["batch", path("each.jsonl"), "--psd-dir", DATA])
        self.assertEqual(c.returncode, 0, c.stderr)
        self.assertEqual([(r["id"], int(r["line"]), float(r["phi"])) for r in csv_rows(c.stdout)],
                         [(r["id"], r["line"], r["phi"]) for r in rows])

    def test_optimize_jobs_equal_rcpack_optimize(self):
        job = {"id": "opt", "task": "optimize", "n": 4000,
               "components": [{"kind": "mono", "d": 1}, {"kind": "lognormal", "d43": 5, "sigma": 0.2},
                              {"kind": "mono", "d": 30}], "lower": [0.1, 0, 0]}
        p = run(["batch", write("opt.jsonl", json.dumps(job) + "\n"), "--output-format", "jsonl"])
        self.assertEqual(p.returncode, 0, p.stderr)
        row = json.loads(p.stdout.decode().splitlines()[1])
        q = run(["optimize", "--mono", "1", "--lognormal", "5,0.2", "--mono", "30", "--lower", "0.1,0,0", "-n", "4000",
                 "--json"])
        self.assertEqual(q.returncode, 0, q.stderr)
        ref = json.loads(q.stdout)
        self.assertEqual((row["status"], row["mode"], row["n_used"]), ("ok", "optimize", 4000))
        self.assertEqual(row["phi"], ref["phi"])
        self.assertEqual(row["shares"], [c["share"] for c in ref["components"]])

    def test_csv_input_and_output(self):
        csv_in = write("values.csv", "id,d43_1,sigma_1,volume_1,d43_2,sigma_2,volume_2,n\n"
                                     "a,1,0.3,0.5,2,0,0.5,\n"
                                     "\"b, quoted\",1,0.5,1,,,,16000\n")
        jsonl = write("values2.jsonl",
                      json.dumps({"id": "a", "components": [lognormal(1, 0.3, 0.5), lognormal(2, 0, 0.5)]}) + "\n" +
                      json.dumps({"id": "b, quoted", "components": [lognormal(1, 0.5, 1)], "n": 16000}) + "\n")
        a = run(["batch", csv_in])
        b = run(["batch", jsonl, "--output-format", "csv"])
        self.assertEqual(a.returncode, 0, a.stderr)
        self.assertEqual(b.returncode, 0, b.stderr)
        ra, rb = csv_rows(a.stdout), csv_rows(b.stdout)
        self.assertEqual([r["id"] for r in ra], ["a", "b, quoted"])
        for x, y in zip(ra, rb):
            for k in ("id", "status", "phi", "err", "n_used", "mode"):
                self.assertEqual(x[k], y[k], k)
        # the CSV row's n applies: rcpack phi's double at N = 16000, printed as CSV prints it
        q = run(["phi", "--json", "--lognormal", "1.0,0.5,1", "-n", "16000"])
        self.assertEqual(q.returncode, 0, q.stderr)
        ref = json.loads(q.stdout)["phi"]
        self.assertEqual(float(ra[1]["phi"]), ref)
        self.assertAlmostEqual(ref, 0.707259088814, delta=5e-13)  # docs/algorithm.md
        self.assertEqual(ra[1]["err"], "")
        # a single lognormal a row, volume optional
        c = run(["batch", write("one.csv", "id,d43,sigma\nx,1,0.5\n"), "-n", "16000"])
        self.assertEqual(c.returncode, 0, c.stderr)
        self.assertEqual(float(csv_rows(c.stdout)[0]["phi"]), ref)


class Threads(unittest.TestCase):
    def test_same_bytes_any_thread_count(self):
        jobs = write("threads.jsonl", random_jobs(120, seed=3))
        outs = []
        for j in ("1", "2", "5", None):  # None: the default, every core
            p = run(["batch", jobs, "-o", path("threads_%s.csv" % j)] + (["-j", j] if j else []))
            self.assertEqual(p.returncode, 0, p.stderr)
            outs.append(read("threads_%s.csv" % j))
        for other in outs[1:]:
            self.assertEqual(outs[0], other)
        rows = csv_rows(outs[0])
        self.assertEqual(len(rows), 120)
        self.assertEqual([r["id"] for r in rows], ["job-%04d" % i for i in range(120)])
        self.assertTrue(all(r["status"] == "ok" for r in rows))


class Resume(unittest.TestCase):
    def kill_and_resume(self, fmt, rows_before_kill, tag, jobs=None, full=None):
        jobs = jobs or path("resume.jsonl")
        full = full or self.full
        out = path("resume_%s.%s" % (tag, fmt))
        if os.path.exists(out):
            os.remove(out)
        proc = subprocess.Popen([EXE, "batch", jobs, "-j", "2", "-o", out], stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE)
        deadline = time.time() + 300
        rows = 0
        while time.time() < deadline and proc.poll() is None:
            if os.path.exists(out):
                with open(out, "rb") as f:
                    rows = f.read().count(b"\n")
                if rows >= rows_before_kill:
                    break
            time.sleep(0.002)
        self.assertIsNone(proc.poll(), "the run ended before it could be killed")
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        with open(out, "rb") as f:
            cut = f.read()
        self.assertTrue(cut.endswith(b"\n"), "a half row at the end")
        self.assertLess(cut.count(b"\n"), full[fmt].count(b"\n"), "killed too late to test anything")
        self.assertTrue(full[fmt].startswith(cut), "the rows written before the kill differ")
        p = run(["batch", jobs, "-j", "2", "-o", out, "--resume"])
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(out, "rb") as f:
            self.assertEqual(f.read(), full[fmt])

    @classmethod
    def setUpClass(cls):
        # N = 1e6 rods a job, some 10 to 30 ms: long enough to be killed midway
        write("resume.jsonl", random_jobs(300, seed=5, n=1000000))
        cls.full = {}
        for fmt in ("csv", "jsonl"):
            p = run(["batch", path("resume.jsonl"), "-o", path("resume_full." + fmt)])
            assert p.returncode == 0, p.stderr
            cls.full[fmt] = read("resume_full." + fmt)

    def test_sigkill_then_resume_gives_the_same_bytes(self):
        for k, rows in enumerate((3, 40, 150)):
            self.kill_and_resume("csv", rows, "csv%d" % k)
        self.kill_and_resume("jsonl", 60, "jsonl")

    def test_sigkill_then_resume_of_jobs_expanded_into_columns(self):
        """Jobs that expand ("columns": "each") into two rows each: killed
        midway (between the two rows of a job, too) and resumed, the bytes
        of an uninterrupted run; the file changed, resuming is refused."""
        two = os.path.join(DATA, "psd", "two_samples.csv")
        shutil.copy(two, path("two.csv"))
        rng = random.Random(9)
        jobs = write("resume_each.jsonl", "".join(json.dumps({"id": "lot-%03d" % i, "n": 1000000, "components": [
            {"kind": "psd", "path": "two.csv", "columns": "each", "volume": 1},
            lognormal(round(10 ** rng.uniform(0, 2), 3), round(rng.uniform(0, 1), 3), round(rng.uniform(0.1, 1), 3))]})
            + "\n" for i in range(80)))
        full = {}
        for fmt in ("csv", "jsonl"):
            p = run(["batch", jobs, "-o", path("resume_each_full." + fmt)])
            self.assertEqual(p.returncode, 0, p.stderr)
            full[fmt] = read("resume_each_full." + fmt)
        rows = csv_rows(full["csv"])
        self.assertEqual([r["id"] for r in rows[:4]], ["lot-000#3", "lot-000#4", "lot-001#3", "lot-001#4"])
        self.assertEqual(len(rows), 160)
        self.assertIn(b", 160 jobs;", full["csv"].split(b"\n")[0])
        for k, n_rows in enumerate((4, 31, 90)):  # lines of the file, its 2 head lines included
            self.kill_and_resume("csv", n_rows, "each%d" % k, jobs, full)
        self.kill_and_resume("jsonl", 51, "each_jsonl", jobs, full)
        # cut between the two rows of a job (row 29 of 160 is lot-014#3): resumed from lot-014#4
        for fmt, head in (("csv", 2), ("jsonl", 1)):
            out = path("resume_each_odd." + fmt)
            with open(out, "wb") as f:
                f.write(b"".join(full[fmt].splitlines(True)[:head + 29]))
            p = run(["batch", jobs, "-o", out, "--resume"])
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(read("resume_each_odd." + fmt), full[fmt])
        # the file's content is in the first line: changed, --resume refuses
        out = path("resume_each_changed.csv")
        with open(out, "wb") as f:
            f.write(b"".join(full["csv"].splitlines(True)[:10]))
        with open(path("two.csv"), "ab") as f:
            f.write(b"\n")
        q = run(["batch", jobs, "-o", out, "--resume"])
        self.assertEqual(q.returncode, 2, q.stderr)
        self.assertIn(b"first line differs", q.stderr)

    def test_row_cut_short_is_dropped(self):
        full = self.full["csv"]
        cut_at = full.index(b"\n", len(full) // 2) + 20  # inside a row
        out = write("resume_partial.csv", "")
        with open(out, "wb") as f:
            f.write(full[:cut_at])
        p = run(["batch", path("resume.jsonl"), "-o", out, "--resume"])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn(b"cut short", p.stderr)
        self.assertEqual(read("resume_partial.csv"), full)

    def test_resume_refused_when_the_psd_files_changed(self):
        src = os.path.join(DATA, "psd")
        for d, name in (("A", "microtrac_pass.csv"), ("B", "sieve_en933_passing.csv")):
            os.makedirs(path(d), exist_ok=True)
            shutil.copy(os.path.join(src, name), os.path.join(path(d), "p.csv"))
        jobs = write("psd.jsonl", "".join(json.dumps({"id": "p%d" % i, "components": [
            {"kind": "psd", "path": "p.csv", "volume": 1}, lognormal(1, 0.1 * i)]}) + "\n" for i in range(4)))
        out = path("psd_out.csv")
        p = run(["batch", jobs, "-o", out, "--psd-dir", path("A")])
        self.assertEqual(p.returncode, 0, p.stderr)
        full = read("psd_out.csv")
        lines = full.splitlines(True)
        with open(out, "wb") as f:
            f.write(b"".join(lines[:4]))  # the head, 2 rows
        cut = read("psd_out.csv")
        # another directory; the same one spelt otherwise (its paths, which messages name, differ)
        for args in (["--psd-dir", path("B")], ["--psd-dir", path("A") + "/."]):
            q = run(["batch", jobs, "-o", out, "--resume"] + args)
            self.assertEqual(q.returncode, 2, q.stderr)
            self.assertIn(b"first line differs", q.stderr)
            self.assertEqual(read("psd_out.csv"), cut)
        with open(os.path.join(path("A"), "p.csv"), "ab") as f:  # the same path, new content
            f.write(b"\n")
        q = run(["batch", jobs, "-o", out, "--resume", "--psd-dir", path("A")])
        self.assertEqual(q.returncode, 2, q.stderr)
        self.assertEqual(read("psd_out.csv"), cut)

    def test_a_second_run_on_the_same_output_is_refused(self):
        out = path("locked.csv")
        if os.path.exists(out):
            os.remove(out)
        proc = subprocess.Popen([EXE, "batch", path("resume.jsonl"), "-j", "1", "-o", out], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        try:
            deadline = time.time() + 60
            while time.time() < deadline and not (os.path.exists(out) and read("locked.csv").count(b"\n") >= 3):
                time.sleep(0.005)
            before = read("locked.csv")
            q = run(["batch", path("resume.jsonl"), "-o", out, "--resume"])
            self.assertIsNone(proc.poll(), "the first run ended before the second started")
            self.assertEqual(q.returncode, 2, q.stderr)
            self.assertIn(b"another rcpack batch run is writing it", q.stderr)
            q = run(["batch", path("resume.jsonl"), "-o", out, "--overwrite"])
            self.assertEqual(q.returncode, 2, q.stderr)
            self.assertTrue(read("locked.csv").startswith(before))
        finally:
            proc.kill()
            proc.wait()

    def test_resume_of_a_complete_output_runs_nothing(self):
        out = write("resume_done.csv", "")
        with open(out, "wb") as f:
            f.write(self.full["csv"])
        p = run(["batch", path("resume.jsonl"), "-o", out, "--resume"])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(read("resume_done.csv"), self.full["csv"])


class Bad(unittest.TestCase):
    def test_bad_jobs_get_rows_and_the_batch_runs_on(self):
        lines = [
            json.dumps({"id": "good1", "components": [lognormal(1, 0.5)], "n": 2000}),
            "this is not json",
            json.dumps({"id": "kind", "components": [{"kind": "lognormel", "d43": 1, "sigma": 0, "volume": 1}]}),
            json.dumps({"id": "missing", "components": [{"kind": "lognormal", "d43": 1, "volume": 1}]}),
            '{"id": "number", "components": [{"kind": "mono", "d": "two", "volume": 1}]}',
            '{"id": "number2", "components": [{"kind": "mono", "d": 1e999, "volume": 1}]}',
            json.dumps({"id": "field", "components": [lognormal(1, 0.5)], "tolerance": 1e-3}),
            json.dumps({"id": "good1", "components": [lognormal(1, 0.5)]}),
            json.dumps({"components": [lognormal(1, 0.5)]}),
            json.dumps({"id": "range", "components": [lognormal(1, 7)]}),
            json.dumps({"id": "nofile", "components": [{"kind": "psd", "path": "no/such.csv"}]}),
            json.dumps({"id": "empty", "components": [lognormal(1, 0.5, 0)]}),
            json.dumps({"id": "n", "components": [lognormal(1, 0.5)], "n": 2.5}),
            "[1, 2]",
            json.dumps({"id": "good2", "components": [lognormal(2, 0.1)], "n": 2000}),
        ]
        jobs = write("bad.jsonl", "\n".join(lines) + "\n")
        p = run(["batch", jobs, "--output-format", "jsonl"])
        self.assertEqual(p.returncode, 1, p.stderr)
        rows = [json.loads(l) for l in p.stdout.decode().splitlines()[1:]]
        self.assertEqual([r["line"] for r in rows], list(range(1, len(lines) + 1)))
        status = {r["line"]: r for r in rows}
        self.assertEqual(status[1]["status"], "ok")
        self.assertEqual(status[15]["status"], "ok")
        expect = {2: "not JSON", 3: "unknown kind", 4: '"sigma" is missing', 5: "finite number",
                  6: "finite number", 7: 'unknown field "tolerance"', 8: "id of line 1",
                  9: '"id" is missing', 10: "supported range", 11: "no/such.csv", 12: "volume is 0",
                  13: "whole number", 14: "JSON object"}
        for line, words in expect.items():
            self.assertEqual(status[line]["status"], "bad_job", status[line])
            self.assertIn(words, status[line]["message"], status[line])
            self.assertIsNone(status[line]["phi"])

    def test_bad_column_fields(self):
        """One bad_job row for a job whose "column"/"columns" is wrong or
        whose file cannot be read; expanded ids that collide are refused
        as any equal ids are."""
        two = os.path.join(DATA, "psd", "two_samples.csv")
        garbage = write("garbage.csv", "this is,not\na table,of sizes\n")
        psd = lambda **kw: dict({"kind": "psd", "path": two}, **kw)
        lines = [
            {"id": "both", "components": [psd(column=3, columns="each")]},
            {"id": "all", "components": [psd(columns="all")]},
            {"id": "true", "components": [psd(columns=True)]},
            {"id": "twice", "components": [psd(columns="each"), psd(columns="each")]},
            {"id": "zero", "components": [psd(column=0)]},
            {"id": "half", "components": [psd(column=2.5)]},
            {"id": "empty", "components": [psd(column="")]},
            {"id": "decimal", "components": [psd(decimal="dot")]},
            {"id": "nofile", "components": [dict(psd(columns="each"), path=os.path.join(WORK, "none.csv"))]},
            {"id": "unreadable", "components": [dict(psd(columns="each"), path=garbage)]},
            {"id": "ambiguous", "components": [psd()], "n": 2000},
            {"id": "notthere", "components": [psd(column="Sample C (%)")], "n": 2000},
            {"id": "x", "components": [psd(columns="each")], "n": 2000},
            {"id": "x#4", "components": [lognormal(1, 0.5)], "n": 2000},
            {"id": "y#3", "components": [lognormal(1, 0.5)], "n": 2000},
            {"id": "y", "components": [psd(columns="each")], "n": 2000},
            {"id": "sample", "components": [dict(psd(columns="each"),
                                                 path=os.path.join(DATA, "psd", "sample_diameters.txt"))]},
        ]
        p = run(["batch", write("bad_columns.jsonl", "".join(json.dumps(l) + "\n" for l in lines)),
                 "--output-format", "jsonl"])
        self.assertEqual(p.returncode, 1, p.stderr)
        rows = [json.loads(l) for l in p.stdout.decode().splitlines()[1:]]
        self.assertEqual([(r["id"], r["line"]) for r in rows],
                         [(l["id"], i + 1) for i, l in enumerate(lines[:12])] +
                         [("x#3", 13), ("x#4", 13), ("x#4", 14), ("y#3", 15), ("y#3", 16), ("y#4", 16),
                          ("sample", 17)])
        by_line = {}
        for r in rows:
            by_line.setdefault(r["line"], []).append(r)
        expect = {1: '"column" and "columns": give one', 2: '"columns" must be "each"', 3: '"columns" must be "each"',
                  4: 'components[1]: "columns": "each" again', 5: '"column" must be', 6: '"column" must be',
                  7: '"column" must be', 8: '"decimal" must be "point" or "comma"', 9: "none.csv",
                  10: "components[0] (psd) '%s': " % garbage, 11: '"column": NAME or INDEX', 12: "Sample C",
                  17: "no value columns (a sample of diameters has none)"}
        for line, words in expect.items():
            (row,) = by_line[line]
            self.assertEqual(row["status"], "bad_job", row)
            self.assertIn(words, row["message"], row)
            self.assertIsNone(row["phi"])
        self.assertIn("Sample A (%)", by_line[11][0]["message"])  # the candidates are listed
        self.assertTrue(by_line[9][0]["message"].startswith("components[0] (psd) '%s'" % os.path.join(WORK, "none.csv")),
                        by_line[9][0])
        self.assertEqual([r["status"] for r in by_line[13] + by_line[14]], ["ok", "ok", "bad_job"])
        self.assertIn("id 'x#4' is the id of line 13 too", by_line[14][0]["message"])
        self.assertEqual([r["status"] for r in by_line[15] + by_line[16]], ["ok", "bad_job", "ok"])
        self.assertIn("id 'y#3' is the id of line 15 too", by_line[16][0]["message"])

    def test_refusals_name_the_jobs_fields(self):
        """A file the reader refuses for want of an option: the row says
        which field of the job decides it, in the batch's words (never the
        command line's --psd-format, nor the C API's RCP_PSD_*)."""
        one_column = write("one_column.txt", "3\n1.5\n2\n")
        cases = [
            ("psd/bad_size_volume_ambiguous.csv",
             'Say so with "format": "lower-edges" or "format": "upper-edges"'),
            ("psd/bad_no_header_two_columns.csv",
             'say which with "format": KIND (classes, lower-edges, upper-edges, undersize, oversize or sample)'),
            ("psd/bad_thousands_undecided.csv", 'say which with "decimal": "point" or "decimal": "comma"'),
            ("psd/two_samples.csv", 'choose one with "column": NAME or INDEX'),
            ("psd/mastersizer3000_records.csv", 'choose one with "column": NAME or INDEX'),
            (one_column, 'or say so with "format": "sample"'),
        ]
        # each as a job, and (but the files of several samples, which expand) as a job of each sample
        jobs = [("r%d" % i, {"kind": "psd", "path": f}, w) for i, (f, w) in enumerate(cases)]
        jobs += [("e%d" % i, {"kind": "psd", "path": f, "columns": "each"}, w) for i, (f, w) in enumerate(cases)
                 if "samples" not in f and "records" not in f]
        lines = [json.dumps({"id": i, "n": 1000, "components": [c]}) for i, c, _ in jobs]
        p = run(["batch", write("refusals.jsonl", "\n".join(lines) + "\n"), "--output-format", "jsonl",
                 "--psd-dir", DATA])
        self.assertEqual(p.returncode, 1, p.stderr)
        rows = {r["id"]: r for r in map(json.loads, p.stdout.decode().splitlines()[1:])}
        self.assertEqual(len(rows), len(jobs))
        for i, _, words in jobs:
            row = rows[i]
            self.assertEqual(row["status"], "bad_job", row)
            self.assertTrue(row["message"].endswith(words), (row["message"], words))
            self.assertNotIn("--psd-", row["message"])
            self.assertNotIn("RCP_", row["message"])

    def test_nul_escapes_and_utf8(self):
        lines = [
            '{"id": "a\\u0000b", "components": [{"kind": "mono", "d": 1, "volume": 1}]}',
            '{"id": "k", "components": [{"kind": "mono\\u0000x", "d": 1, "volume": 1}]}',
            json.dumps({"id": "\u00e9" * 30, "components": [{"kind": "\u00e9" * 40, "d": 1}]}, ensure_ascii=False),
            json.dumps({"id": "\u00e9" * 20, "components": [lognormal(1, 0.5)], "n": 1000}, ensure_ascii=False),
        ]
        with open(path("utf8.jsonl"), "wb") as f:
            f.write(("\n".join(lines) + "\n").encode())
            f.write(b'{"id": "bad\xff", "components": [{"kind": "mono", "d": 1, "volume": 1}]}\n')
        for fmt in ("jsonl", "csv"):
            p = run(["batch", path("utf8.jsonl"), "--output-format", fmt])
            self.assertEqual(p.returncode, 1, p.stderr)
            text = p.stdout.decode("utf-8")  # valid UTF-8, whatever was cut short
            if fmt == "jsonl":
                rows = [json.loads(l) for l in text.splitlines()[1:]]
                self.assertEqual([r["status"] for r in rows], ["bad_job", "bad_job", "bad_job", "ok", "bad_job"])
                self.assertIn("NUL character", rows[0]["message"])
                self.assertIn("NUL character", rows[1]["message"])
                self.assertEqual(rows[3]["id"], "\u00e9" * 20)
                self.assertIn('"id" must be', rows[4]["message"])

    def test_stdout_dash_and_overwrite_that_fails_keeps_the_old_file(self):
        jobs = write("ok3.jsonl", random_jobs(3, seed=4, n=1000))
        p = run(["batch", jobs, "-o", "-"])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(p.stdout.startswith(b"# rcpack batch "))
        self.assertFalse(os.path.exists(os.path.join(os.getcwd(), "-")))
        out = path("keep.csv")
        self.assertEqual(run(["batch", jobs, "-o", out]).returncode, 0)
        before = read("keep.csv")
        # a file size limit of 0: the new file's first write fails (EFBIG)
        q = subprocess.run(["sh", "-c", "trap '' XFSZ; ulimit -f 0; exec \"$0\" batch \"$1\" -o \"$2\" --overwrite",
                            EXE, jobs, out], stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)
        self.assertEqual(q.returncode, 2, q.stderr)
        self.assertIn(b"the old one is kept", q.stderr)
        self.assertEqual(read("keep.csv"), before)
        self.assertEqual([f for f in os.listdir(WORK) if ".rcpack-" in f], [])

    def test_csv_rows_with_errors(self):
        p = run(["batch", write("bad.csv", "id,d43,sigma,volume\na,1,0.5,1\nb,1,x,1\nc,1,0.5\nd,-1,0.5,1\n"), "-n",
                 "1000"])
        self.assertEqual(p.returncode, 1, p.stderr)
        rows = csv_rows(p.stdout)
        self.assertEqual([r["status"] for r in rows], ["ok", "bad_job", "bad_job", "bad_job"])
        self.assertIn("sigma 'x' is not a finite number", rows[1]["message"])
        self.assertIn("3 fields where the header has 4", rows[2]["message"])
        self.assertIn("d43 '-1' must be > 0", rows[3]["message"])

    def assert_refused(self, args, words, untouched=None):
        before = None
        if untouched:
            with open(untouched, "rb") as f:
                before = f.read()
        p = run(["batch"] + args)
        self.assertEqual(p.returncode, 2, (args, p.stderr))
        self.assertIn(words, p.stderr.decode(), args)
        self.assertEqual(p.stderr.decode().count("\n"), 1, p.stderr)
        if untouched:
            with open(untouched, "rb") as f:
                self.assertEqual(f.read(), before, "the existing output was changed")
        return p

    def test_bad_inputs_outputs_and_resumes(self):
        jobs = write("ok.jsonl", random_jobs(4, seed=1))
        other = write("other.jsonl", random_jobs(5, seed=2))
        self.assert_refused([path("none.jsonl")], "cannot open")
        self.assert_refused([WORK], "is a directory")
        self.assert_refused([write("hdr.csv", "id,d43,sigam\na,1,1\n")], "unknown column 'sigam'")
        self.assert_refused([write("noid.csv", "d43,sigma\n1,1\n")], "no id column")
        self.assertFalse(os.path.exists(path("never.csv")))
        self.assert_refused([path("none.jsonl"), "-o", path("never.csv")], "cannot open")
        self.assertFalse(os.path.exists(path("never.csv")), "an output was made for an unreadable input")
        self.assert_refused([jobs, "-o", WORK], "is a directory")
        self.assert_refused([jobs, "-o", path("no/such/dir/out.csv")], "cannot open for writing")
        if os.path.exists("/dev/full"):
            self.assert_refused([jobs, "-o", "/dev/full"], "No space left")
        self.assert_refused([jobs, "-o", jobs], "is the input file", untouched=jobs)
        self.assert_refused([jobs, "--resume"], "needs -o")
        out = path("prev.csv")
        p = run(["batch", jobs, "-o", out])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assert_refused([jobs, "-o", out], "--resume continues it", untouched=out)
        self.assert_refused([other, "-o", out, "--resume"], "first line differs", untouched=out)
        self.assert_refused([jobs, "-o", out, "--resume", "--tol", "1e-3"], "first line differs", untouched=out)
        self.assert_refused([jobs, "-o", out, "--resume", "--output-format", "jsonl"], "first line differs",
                            untouched=out)
        self.assert_refused([jobs, "-o", write("notours.csv", "a,b\n1,2\n"), "--resume"], "not the output",
                            untouched=path("notours.csv"))
        # the same head but rows of other jobs
        with open(out, "rb") as f:
            text = f.read()
        forged = write("forged.csv", "")
        with open(forged, "wb") as f:
            f.write(text.replace(b"job-0001,2,", b"job-0009,2,"))
        self.assert_refused([jobs, "-o", forged, "--resume"], "row 2 is not job 2", untouched=forged)
        # a JSON Lines output whose line number is not a whole number in range
        jout = path("prev.jsonl")
        p = run(["batch", jobs, "-o", jout, "--output-format", "jsonl"])
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(jout, "rb") as f:
            jtext = f.read()
        rows = jtext.split(b"\n")
        self.assertIn(b'"line":', rows[1])
        for bad in (b"155555555555555555555555", b"-3", b"2.5"):
            head, rest = rows[1].split(b'"line":', 1)
            tail = rest[rest.index(b","):]
            bad_row = head + b'"line":' + bad + tail
            forged_j = write("forged_line.jsonl", "")
            with open(forged_j, "wb") as f:
                f.write(b"\n".join([rows[0], bad_row] + rows[2:]))
            self.assert_refused([jobs, "-o", forged_j, "--resume", "--output-format", "jsonl"],
                                "row 1 cannot be read", untouched=forged_j)
        q = run(["batch", jobs, "-o", out, "--overwrite"])
        self.assertEqual(q.returncode, 0, q.stderr)
        self.assertEqual(read("prev.csv"), text)

    def test_bad_arguments(self):
        jobs = write("ok2.jsonl", random_jobs(2, seed=1))
        for args, words in ([[], "no INPUT"], [[jobs, "-j", "0"], "-j '0'"], [[jobs, "--frobnicate"], "unknown option"],
                            [[jobs, "--output-format", "xml"], "expected csv or jsonl"],
                            [[jobs, jobs], "a second INPUT"], [[jobs, "--tol", "-1"], "--tol '-1'"],
                            [[jobs, "-o", path("x.csv"), "--resume", "--overwrite"], "give one"]):
            self.assert_refused(args, words)


class Outputs(unittest.TestCase):
    """-o goes through the one writer every command uses: a symlink is
    written through, never replaced, whether the run starts the file,
    replaces it (--overwrite: a temporary beside the file, renamed onto it)
    or continues it (--resume)."""

    def setUp(self):
        self.links, self.real = path("out_links"), path("out_real")
        for d in (self.links, self.real):
            shutil.rmtree(d, ignore_errors=True)
            os.makedirs(d)
        self.jobs = write("outputs.jsonl", random_jobs(6, seed=21, n=2000))
        self.other = write("outputs_other.jsonl", random_jobs(4, seed=22, n=2000))
        self.full = {}
        for name, jobs in (("jobs", self.jobs), ("other", self.other)):
            p = run(["batch", jobs, "-o", path("outputs_%s.csv" % name), "--overwrite"])
            self.assertEqual(p.returncode, 0, p.stderr)
            self.full[name] = read("outputs_%s.csv" % name)

    def target(self):
        with open(os.path.join(self.real, "out.csv"), "rb") as f:
            return f.read()

    def check_link(self, link):
        self.assertTrue(os.path.islink(link), "the link was replaced")
        self.assertEqual(os.readlink(link), os.path.join("..", "out_real", "out.csv"))
        self.assertEqual([n for d in (self.links, self.real) for n in os.listdir(d) if ".rcpack-" in n], [])

    def test_new_overwrite_and_resume_write_through_a_symlink(self):
        link = os.path.join(self.links, "out.csv")
        os.symlink(os.path.join("..", "out_real", "out.csv"), link)  # its file not there yet
        p = run(["batch", self.jobs, "-o", link])  # a new file: the one the link names
        self.assertEqual(p.returncode, 0, p.stderr)
        self.check_link(link)
        self.assertEqual(self.target(), self.full["jobs"])
        # there now, it is refused without --resume or --overwrite, and kept
        p = run(["batch", self.other, "-o", link])
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn(b"--resume continues it, --overwrite replaces it", p.stderr)
        self.assertEqual(self.target(), self.full["jobs"])
        # --overwrite replaces the file, not the link, and keeps its mode
        os.chmod(os.path.join(self.real, "out.csv"), 0o640)
        p = run(["batch", self.other, "-o", link, "--overwrite"])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.check_link(link)
        self.assertEqual(self.target(), self.full["other"])
        self.assertEqual(os.stat(os.path.join(self.real, "out.csv")).st_mode & 0o777, 0o640)
        # --resume continues the file through the link
        lines = self.full["jobs"].splitlines(True)
        with open(os.path.join(self.real, "out.csv"), "wb") as f:
            f.write(b"".join(lines[:4]))  # the head and 2 rows
        p = run(["batch", self.jobs, "-o", link, "--resume"])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.check_link(link)
        self.assertEqual(self.target(), self.full["jobs"])
        # a --resume that is refused leaves the file as it was
        p = run(["batch", self.other, "-o", link, "--resume"])
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn(b"first line differs", p.stderr)
        self.check_link(link)
        self.assertEqual(self.target(), self.full["jobs"])

    def test_overwrite_through_a_chain_of_links_and_dash(self):
        first = os.path.join(self.links, "first.csv")
        os.symlink(os.path.join("..", "out_real", "out.csv"), first)
        second = os.path.join(self.links, "second.csv")
        os.symlink("first.csv", second)
        with open(os.path.join(self.real, "out.csv"), "wb") as f:
            f.write(b"not a batch output\n")
        p = run(["batch", self.jobs, "-o", second, "--overwrite"])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(os.path.islink(first) and os.path.islink(second))
        self.assertEqual(self.target(), self.full["jobs"])
        p = run(["batch", self.jobs, "-o", "-", "--overwrite"])  # stdout: nothing to replace
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout, self.full["jobs"])


class Progress(unittest.TestCase):
    def test_progress_line_on_a_terminal_only(self):
        jobs = write("progress.jsonl", random_jobs(120, seed=7, n=1000000))
        script = shutil.which("script")
        self.assertIsNotNone(script, "script(1) (package bsdutils) is needed to give stderr a terminal")
        cmd = " ".join([EXE, "batch", jobs, "-j", "1", "-o", path("progress.csv")])
        p = subprocess.run([script, "-qec", cmd, "/dev/null"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=600)
        self.assertEqual(p.returncode, 0, p.stdout)
        tty = p.stdout.decode(errors="replace")
        self.assertRegex(tty, r"rcpack batch: \d+/120 jobs, 0 not ok, [0-9.]+ jobs/s, \d+ (s|min) left")
        self.assertIn("120/120 jobs, 0 not ok", tty)
        q = run(["batch", jobs, "-j", "1", "-o", path("progress2.csv")])
        self.assertEqual(q.returncode, 0, q.stderr)
        self.assertEqual(q.stderr, b"")
        self.assertEqual(read("progress.csv"), read("progress2.csv"))


class Mpi(unittest.TestCase):
    def test_two_ranks_give_the_same_bytes(self):
        jobs = write("mpi.jsonl", random_jobs(150, seed=11))
        p = run(["batch", jobs, "-j", "1", "-o", path("mpi_serial.csv")])
        self.assertEqual(p.returncode, 0, p.stderr)
        env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        version = subprocess.run([MPIEXEC, "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 env=env).stdout.decode()
        extra = ["--oversubscribe"] if ("Open MPI" in version or "OpenRTE" in version) else []
        q = subprocess.run([MPIEXEC, "-n", "2"] + extra + [EXE, "batch", jobs, "-j", "1", "-o", path("mpi_2.csv")],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=900, env=env)
        self.assertEqual(q.returncode, 0, q.stderr)
        self.assertEqual(read("mpi_serial.csv"), read("mpi_2.csv"))
        # a failing job: rank 0's exit status is the run's
        bad = write("mpi_bad.jsonl", random_jobs(6, seed=12) + "not json\n")
        r = subprocess.run([MPIEXEC, "-n", "2"] + extra + [EXE, "batch", bad, "-j", "1"], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, timeout=900, env=env)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(r.stdout, run(["batch", bad]).stdout)
        # jobs that expand into columns: rank 0 reads the columns, every rank runs the same jobs
        two = os.path.join(DATA, "psd", "two_samples.csv")
        each = write("mpi_each.jsonl", "".join(json.dumps({"id": "e%d" % i, "n": 4000, "components": [
            {"kind": "psd", "path": two, "columns": "each"}, lognormal(1 + i, 0.2)]}) + "\n" for i in range(20)))
        r = subprocess.run([MPIEXEC, "-n", "2"] + extra + [EXE, "batch", each, "-j", "1"], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, timeout=900, env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, run(["batch", each]).stdout)
        self.assertEqual(len(csv_rows(r.stdout)), 40)


if __name__ == "__main__":
    EXE = os.path.abspath(sys.argv.pop(1))
    DATA = os.path.abspath(sys.argv.pop(1))
    WORK = os.path.abspath(sys.argv.pop(1))
    if len(sys.argv) > 1 and os.path.sep in sys.argv[1]:
        MPIEXEC = sys.argv.pop(1)
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    unittest.main(verbosity=2)
