#!/usr/bin/env python3
"""CTest cli_*: the rcpack command line.

  cli_values      real values (ALGORITHM.md), --json, --rods, --positions
  cli_bad_args    every bad invocation: exit status 2, one line on stderr
                  naming the argument, nothing on stdout, no crash, no file left
  cli_progress    the progress line: shown on a terminal (via script(1)) for a
                  run over a second, never when stderr is not a terminal

Usage: test_cli.py RCPACK_EXECUTABLE WORKDIR [TestCase ...]   (python3 stdlib)
"""
import json
import math
import os
import shutil
import stat
import subprocess
import sys
import time
import unittest

EXE = None
WORK = None
F = 0.7654


def run(args, **kw):
    return subprocess.run([EXE] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600, **kw)


def path(name):
    return os.path.join(WORK, name)


class Values(unittest.TestCase):
    def phi_text(self, args):
        p = run(args)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stderr, b"")
        return p.stdout.decode()

    def test_reference_value(self):
        out = self.phi_text(["phi", "--lognormal", "1.0,0.5,1", "-n", "16000"])
        self.assertTrue(out.startswith("phi = 0.707259088814 "), out)  # ALGORITHM.md section 3
        out = self.phi_text(["phi", "--lognormal", "1,1,1", "-n", "64000"])
        self.assertTrue(out.startswith("phi = 0.801379854980 "), out)

    def test_mixture_and_json(self):
        p = run(["phi", "--lognormal", "1.0,0.3,0.5", "--mono", "2.0,0.5", "--json"])
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        self.assertAlmostEqual(j["phi"], 0.70236, delta=5e-6)  # Table 2, row 4 (N = 16000 default)
        self.assertEqual(j["n"], 16000)
        self.assertEqual(j["f"], F)
        self.assertEqual(j["components"], [
            {"kind": "lognormal", "d43": 1.0, "sigma": 0.3, "volume": 0.5},
            {"kind": "mono", "d43": 2.0, "sigma": 0.0, "volume": 0.5}])
        self.assertIsNone(j["rods_file"])
        self.assertIsNone(j["positions_file"])

    def test_equivalent_spellings(self):
        base = self.phi_text(["phi", "--lognormal", "1,0.5,1", "--mono", "2,0.5", "-n", "1000"])
        for args in (["phi", "--lognormal=1,0.5,1", "--mono=2,0.5", "-n1000"],
                     ["phi", "-n", "1e3", "--lognormal", "1,0.5,1", "--mono", "2,0.5"],
                     ["phi", "--lognormal", "1,0.5,1", "--lognormal", "2,0,0.5", "-n", "1000"]):
            self.assertEqual(self.phi_text(args), base, args)

    def test_rods_and_positions_files(self):
        n = 3000
        args = ["phi", "--lognormal", "1,0.5,1", "--mono", "3,0.2", "-n", str(n), "--json"]
        plain = json.loads(run(args).stdout)
        p = run(args + ["--rods", path("rods.txt"), "--positions", path("pos.txt")])
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        self.assertEqual(j["phi"], plain["phi"])  # rcp_pack of the rods == rcp_phi
        with open(path("rods.txt")) as fh:
            lines = fh.read().splitlines()
        self.assertTrue(lines[0].startswith("#"))
        rods = [float(x) for x in lines[1:]]
        self.assertEqual(len(rods), n)
        self.assertTrue(all(a >= b for a, b in zip(rods, rods[1:])))
        with open(path("pos.txt")) as fh:
            lines = fh.read().splitlines()
        header = [x for x in lines if x.startswith("#")]
        line_length = float(next(x for x in header if x.startswith("# line_length")).split()[2])
        self.assertEqual(line_length, j["line_length"])
        rows = [tuple(map(float, x.split())) for x in lines if not x.startswith("#")]
        self.assertEqual(len(rows), n)
        self.assertEqual([r[1] for r in rows], rods)
        self.assertAlmostEqual(math.fsum(rods) / line_length, j["phi"], delta=1e-12)
        # The packed line: no overlap, every gap >= f * the shorter neighbour.
        order = sorted(rows)
        self.assertEqual(order[0][0], 0.0)
        tol = 1e-12 * line_length
        for k, (left, length) in enumerate(order):
            nxt = order[k + 1][0] if k + 1 < n else line_length + order[0][0]
            nlen = order[(k + 1) % n][1]
            self.assertGreaterEqual(nxt - (left + length), F * min(length, nlen) - tol, k)

    def test_help_and_version(self):
        for args in (["--help"], ["-h"], ["phi", "--help"]):
            p = run(args)
            self.assertEqual(p.returncode, 0)
            self.assertIn(b"usage: rcpack phi", p.stdout)
        p = run(["--version"])
        self.assertEqual(p.returncode, 0)
        self.assertRegex(p.stdout.decode(), r"^rcpack \d+\.\d+\.\d+\n$")


# (arguments, a text the one-line message must contain)
BAD = [
    ([], "missing command"),
    (["foo"], "foo"),
    (["--foo"], "--foo"),
    (["phi"], "no component"),
    (["phi", "--lognormal"], "--lognormal"),
    (["phi", "--mono"], "--mono"),
    (["phi", "--mono", "1,1", "-n"], "-n"),
    (["phi", "--mono", "1,1", "--rods"], "--rods"),
    (["phi", "--mono", "1,1", "--positions"], "--positions"),
    (["phi", "--lognormal", "1,0.5"], "--lognormal '1,0.5'"),
    (["phi", "--lognormal", "1,0.5,1,2"], "--lognormal '1,0.5,1,2'"),
    (["phi", "--lognormal", ""], "--lognormal ''"),
    (["phi", "--lognormal", "1,,1"], "SIGMA"),
    (["phi", "--lognormal", "a,0.5,1"], "D43 'a'"),
    (["phi", "--lognormal", "1,0.5x,1"], "SIGMA '0.5x'"),
    (["phi", "--lognormal", "nan,0.5,1"], "D43 'nan'"),
    (["phi", "--lognormal", "1,NaN,1"], "SIGMA 'NaN'"),
    (["phi", "--lognormal", "1,0.5,inf"], "VOLUME 'inf'"),
    (["phi", "--lognormal", "1e999,0.5,1"], "D43"),
    (["phi", "--lognormal", " 1,0.5,1"], "D43"),
    (["phi", "--lognormal", "-1,0.5,1"], "D43 must be > 0"),
    (["phi", "--lognormal", "0,0.5,1"], "D43 must be > 0"),
    (["phi", "--lognormal", "1,-0.5,1"], "SIGMA must be >= 0"),
    (["phi", "--lognormal", "1,0.5,-1"], "VOLUME must be >= 0"),
    (["phi", "--lognormal", "1,7,1"], "--lognormal '1,7,1'"),          # RCP_ERANGE from the library
    (["phi", "--mono", "1,1", "--mono", "1e13,1"], "--mono '1e13,1'"),  # d43 ratio > 1e12
    (["phi", "--mono", "1"], "--mono '1'"),
    (["phi", "--mono", "1,1,1"], "--mono '1,1,1'"),
    (["phi", "--mono", "1,0"], "--lognormal/--mono"),                    # every volume 0
    (["phi", "--mono", "1,1", "-n", "0"], "-n '0'"),
    (["phi", "--mono", "1,1", "-n", "-5"], "-n '-5'"),
    (["phi", "--mono", "1,1", "-n", "1.5"], "-n '1.5'"),
    (["phi", "--mono", "1,1", "-n", "abc"], "-n 'abc'"),
    (["phi", "--mono", "1,1", "-n", ""], "-n ''"),
    (["phi", "--mono", "1,1", "-n", "nan"], "-n 'nan'"),
    (["phi", "--mono", "1,1", "-n", "1e20"], "-n '1e20'"),
    (["phi", "--mono", "1,1", "-n", "99999999999999999999"], "-n '99999999999999999999'"),
    (["phi", "--mono", "1,1", "-n", "1099511627777"], "-n '1099511627777'"),
    (["phi", "--mono", "1,1", "-n", "5", "-n", "6"], "-n given twice"),
    (["phi", "--mono", "1,1", "--json=yes"], "--json"),
    (["phi", "--mono", "1,1", "--bogus"], "--bogus"),
    (["phi", "--mono", "1,1", "-x"], "-x"),
    (["phi", "--mono", "1,1", "stray"], "stray"),
    (["phi", "--mono", "1,1", "--rods", ""], "--rods"),
    (["phi", "--mono", "1,1", "--rods", "a", "--rods", "b"], "--rods given twice"),
    (["phi", "--mono", "1,1", "--rods", "same", "--positions", "same"], "same"),
    (["phi", "--mono", "1,1", "--rods", "/nonexistent-dir/rods.txt"], "--rods '/nonexistent-dir/rods.txt'"),
    (["phi", "--mono", "1,1", "--positions", "/"], "--positions '/'"),
    (["phi", "--mono", "1,1", "--rods", "/proc/version"], "--rods '/proc/version'"),
    (["phi", "--mono", "1\n,1"], "--mono"),
    (["phi", "--mono", "1," + "9" * 5000], "--mono"),
    (["phi", "--" + "x" * 5000], "unknown option"),
]
# A write error at once (ENOSPC): only where /dev/full is the real device
# (some containers lack it, and writing would create a plain file).
if os.path.exists("/dev/full") and stat.S_ISCHR(os.stat("/dev/full").st_mode):
    BAD.append((["phi", "--mono", "1,1", "--positions", "/dev/full"], "--positions '/dev/full'"))


class BadArguments(unittest.TestCase):
    def test_every_bad_invocation(self):
        for args, needle in BAD:
            with self.subTest(args=[a[:40] for a in args]):
                p = run(args, cwd=WORK)
                self.assertEqual(p.returncode, 2, (p.returncode, p.stderr))
                self.assertEqual(p.stdout, b"")
                err = p.stderr.decode(errors="replace")
                self.assertTrue(err.startswith("rcpack: "), err)
                self.assertTrue(err.endswith("\n") and err.count("\n") == 1, repr(err))
                self.assertLess(len(err), 300)
                self.assertIn(needle, err)

    def test_no_file_left_behind(self):
        for args in (["--mono", "1,1", "-n", "0"], ["--mono", "1,0"], ["--mono", "1,1", "--lognormal", "1,7,1"]):
            target = path("left_behind.txt")
            if os.path.exists(target):
                os.remove(target)
            p = run(["phi"] + args + ["--rods", target])
            self.assertEqual(p.returncode, 2, args)
            self.assertFalse(os.path.exists(target), args)

    def test_non_utf8_and_huge_values(self):
        p = subprocess.run([EXE.encode(), b"phi", b"--mono", b"\xff\xfe,1"], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE)
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stderr.count(b"\n"), 1)


class Progress(unittest.TestCase):
    # About 3 s on the project's 2-core machine (ALGORITHM.md: sigma = 3
    # converges slowly, so big N is what a user would run).
    LONG = ["phi", "--lognormal", "1,3,1", "-n", "40000000"]

    def test_progress_on_a_terminal_only(self):
        script = shutil.which("script")
        self.assertIsNotNone(script, "script(1) (package bsdutils) is needed to give stderr a terminal")
        t0 = time.monotonic()
        p = subprocess.run([script, "-qec", " ".join([EXE] + self.LONG), "/dev/null"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
        elapsed = time.monotonic() - t0
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertGreater(elapsed, 1.3, "the run is too short to show progress: raise -n in this test")
        tty = p.stdout.decode(errors="replace")  # script merges the terminal's stdout and stderr
        self.assertRegex(tty, r"\rrcpack: computing phi \.\.\. \d+\.\d s")
        self.assertIn("rcpack: done in ", tty)
        self.assertIn("phi = 0.97", tty)
        # Not a terminal: stderr stays empty, stdout has the result only.
        p = run(self.LONG)
        self.assertEqual(p.returncode, 0)
        self.assertEqual(p.stderr, b"")
        self.assertTrue(p.stdout.startswith(b"phi = 0.97"), p.stdout)
        # A short run on a terminal: no progress line.
        p = subprocess.run([script, "-qec", EXE + " phi --mono 1,1 -n 1000", "/dev/null"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
        self.assertNotIn(b"rcpack:", p.stdout)


if __name__ == "__main__":
    EXE = os.path.abspath(sys.argv.pop(1))
    WORK = os.path.abspath(sys.argv.pop(1))
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    unittest.main(verbosity=2)
