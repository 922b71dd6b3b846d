#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest cli_*: the rcpack command line.

  cli_values      real values (docs/algorithm.md), --json, --rods, --positions
  cli_bad_args    every bad invocation: exit status 2, one line on stderr
                  naming the argument, nothing on stdout, no crash, no file left
  cli_tol         phi --tol: the converged estimate, its error and N
  cli_design      rcpack optimize and rcpack viscosity
  cli_wide_limit_long  the default limit of a size-ratio-1e5 mixture (the
                  automatic cap on N; about 30 s)
  cli_progress    the progress line: shown on a terminal (via script(1)) for a
                  run over a second, never when stderr is not a terminal
  cli_outputs     --rods and --positions through the one output writer: a
                  symlink is written through (its file replaced, the link
                  kept), "-" is stdout, a file another run is writing is refused

Usage: test_cli.py RCPACK_EXECUTABLE WORKDIR [TestCase ...]   (python3 stdlib)
"""
import fcntl
import json
import re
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
        self.assertTrue(out.startswith("phi = 0.707259088814 "), out)  # docs/algorithm.md section 3
        out = self.phi_text(["phi", "--lognormal", "1,1,1", "-n", "64000"])
        self.assertTrue(out.startswith("phi = 0.801379854980 "), out)

    def test_mixture_and_json(self):
        p = run(["phi", "--lognormal", "1.0,0.3,0.5", "--mono", "2.0,0.5", "-n", "16000", "--json"])
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        self.assertAlmostEqual(j["phi"], 0.70236, delta=5e-6)  # Table 2, row 4 (N = 16000)
        self.assertEqual(j["n"], 16000)
        self.assertIs(j["limit"], False)
        self.assertEqual(j["warnings"], [])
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
        out = p.stdout.decode()
        self.assertRegex(out, r"^rcpack \d+\.\d+\.\d+\noptimizer: (yes|no) \(.+\)\n$")
        # Whether this build has the optimizer, and so its terms (CMake says).
        want = os.environ.get("RCPACK_EXPECT_OPTIMIZER")
        if want is not None:
            has = want.upper() in ("ON", "TRUE", "1", "YES")
            self.assertIn("optimizer: yes (linked with GSL" if has else "optimizer: no (built without GSL: MIT)", out)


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
    (["phi", "--mono", "1,1", "-n", "9", "--rods", "same", "--positions", "same"], "same"),
    (["phi", "--mono", "1,1", "-n", "9", "--rods", "./same2", "--positions", "same2"], "name the same file"),
    (["phi", "--mono", "1,1", "-n", "9", "--rods", "/nonexistent-dir/a\nb"], "--rods '/nonexistent-dir/a?b'"),
    (["phi", "--mono", "1,1", "-n", "9", "--rods", "/nonexistent-dir/rods.txt"], "--rods '/nonexistent-dir/rods.txt'"),
    (["phi", "--mono", "1,1", "-n", "9", "--positions", "/"], "--positions '/'"),
    (["phi", "--mono", "1,1", "-n", "9", "--rods", "/proc/version"], "--rods '/proc/version'"),
    (["phi", "--mono", "1\n,1"], "--mono"),
    (["phi", "--mono", "1," + "9" * 5000], "--mono"),
    (["phi", "--" + "x" * 5000], "unknown option"),
]
BAD += [
    # phi --tol
    (["phi", "--mono", "1,1", "--tol", "0"], "--tol '0'"),
    (["phi", "--mono", "1,1", "--tol", "-1e-6"], "--tol '-1e-6'"),
    (["phi", "--mono", "1,1", "--tol", "nan"], "--tol 'nan'"),
    (["phi", "--mono", "1,1", "--tol", "1e-6", "--tol", "1e-7"], "--tol given twice"),
    (["phi", "--mono", "1,1", "--tol", "1e-6", "--rods", "r.txt"], "--rods needs one fixed -n N (not --tol)"),
    (["phi", "--mono", "1,1", "--rods", "r.txt"], "--rods needs one fixed -n N"),
    (["phi", "--psd", "x.csv", "--psd-format", "classes"], "--psd-format applies to the --psd files after it"),
    (["phi", "--psd-format", "bins", "--psd", "x.csv"], "--psd-format 'bins'"),
    (["phi", "--psd-unit", "inch", "--psd", "x.csv"], "--psd-unit 'inch'"),
    (["phi", "--psd", "x.csv,-2"], "VOLUME must be >= 0"),
    (["phi", "--psd", "/nonexistent-dir/x.csv"], "--psd '/nonexistent-dir/x.csv': cannot open: No such file"),
    (["phi", "--mono", "1,1", "--tol"], "--tol: missing value"),
    # optimize
    (["optimise", "--mono", "1"], "unknown command 'optimise'"),
    (["optimize"], "optimize: no component"),
    (["optimize", "--mono", "1,0.5"], "optimize takes no VOLUME"),
    (["optimize", "--lognormal", "1,0.5,1"], "--lognormal '1,0.5,1'"),
    (["optimize", "--mono", "1", "--psd", "x.csv"], "--psd is not an option of 'optimize'"),
    (["optimize", "--mono", "1", "--rods", "x"], "--rods is not an option of 'optimize'"),
    (["optimize", "--mono", "1", "--tol", "1e-6"], "--tol is not an option of 'optimize'"),
    (["optimize", "--mono", "1", "--mono", "2", "--lower", "0.1"], "--lower: 1 values for 2 components"),
    (["optimize", "--mono", "1", "--mono", "2", "--upper", "1,1,1"], "--upper: 3 values for 2 components"),
    (["optimize", "--mono", "1", "--mono", "2", "--lower", "0.1,1.5"], "--lower '0.1,1.5': value 2 is outside [0, 1]"),
    (["optimize", "--mono", "1", "--mono", "2", "--lower", "0.1,x"], "--lower '0.1,x': 'x'"),
    (["optimize", "--mono", "1", "--mono", "2", "--lower", "0.6,0.6"], "--lower: the lower bounds sum to 1.2 > 1"),
    (["optimize", "--mono", "1", "--mono", "2", "--upper", "0.4,0.5"], "--upper: the upper bounds sum to 0.9 < 1"),
    (["optimize", "--mono", "1", "--mono", "2", "--lower", "0.5,0", "--upper", "0.4,1"],
     "--lower/--upper: component 1 has lower 0.5 > upper 0.4"),
    (["optimize", "--range", "1,10,0"], "--range '1,10,0'"),
    (["optimize", "--range", "1,10,65"], "--range '1,10,65'"),
    (["optimize", "--range", "10,1,3"], "--range '10,1,3'"),
    (["optimize", "--range", "1,10"], "--range '1,10'"),
    (["optimize", "--range", "1,10,2.5"], "--range '1,10,2.5'"),
    (["optimize", "--range", "1,10,40", "--range", "1,10,30"], "optimize: 70 components, at most 64"),
    (["optimize", "--mono", "1", "--mono", "1e13"], "--mono '1e13'"),                # d43 ratio > 1e12
    (["optimize", "--lognormal", "1,7"], "--lognormal '1,7'"),                       # sigma > 6
    (["optimize", "--range", "1,1e13,2"], "--range '1,1e13,2'"),
    (["optimize", "--range", "1,100,1"], "--range '1,100,1'"),
    (["viscosity", "--phi", "0.5", "--mono", "1,0"], "--lognormal/--mono"),         # every volume 0
    # viscosity
    (["viscosity", "--phi-max", "0.64"], "--phi PHI[,PHI...] is required"),
    (["viscosity", "--phi", "0.5"], "give --phi-max PHI_MAX, or components"),
    (["viscosity", "--phi", "0.5", "--phi-max", "0.64", "--mono", "1,1"], "not both"),
    (["viscosity", "--phi", "0.5", "--phi-max", "0.64", "-n", "1000"], "-n: only with components"),
    (["viscosity", "--phi", "0.5", "--phi-max", "0.64", "--tol", "1e-6"], "--tol: only with components"),
    (["viscosity", "--phi", "1.2", "--phi-max", "0.64"], "--phi '1.2': value 1 is outside [0, 1)"),
    (["viscosity", "--phi", "0.1,-0.2", "--phi-max", "0.64"], "--phi '0.1,-0.2': value 2"),
    (["viscosity", "--phi", "0.1,", "--phi-max", "0.64"], "value 2 is missing"),
    (["viscosity", "--phi", "0.5", "--phi-max", "0"], "--phi-max '0'"),
    (["viscosity", "--phi", "0.5", "--phi-max", "1.5"], "--phi-max '1.5'"),
    (["viscosity", "--phi", "0.5", "--phi-max", "0.64", "--intrinsic", "-1"], "--intrinsic '-1'"),
    (["viscosity", "--phi", "0.5", "--phi", "0.6", "--phi-max", "0.64"], "--phi given twice"),
    (["viscosity", "--phi", "0.7", "--phi-max", "0.64"], "--phi 0.7: at or above phi_max = 0.64"),
    (["viscosity", "--phi", "0.3,0.71", "--mono", "1,1"], "--phi 0.71: at or above phi_max = 0.64"),
    (["viscosity", "--phi", "0.6", "--phi-max", "0.64", "--intrinsic", "1e300"], "--phi 0.6"),  # eta_r overflows
    (["viscosity", "--phi", ",".join(["0.1"] * 1001), "--phi-max", "0.64"], "--phi: more than 1000 values"),
    (["viscosity", "--phi", "0.5", "--phi-max", "0.64", "--rods", "r"], "--rods is not an option of 'viscosity'"),
]
# A write error at once (ENOSPC): only where /dev/full is the real device
# (some containers lack it, and writing would create a plain file).
if os.path.exists("/dev/full") and stat.S_ISCHR(os.stat("/dev/full").st_mode):
    BAD.append((["phi", "--mono", "1,1", "-n", "9", "--positions", "/dev/full"], "--positions '/dev/full'"))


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

    def test_existing_files_survive_a_failed_run(self):
        target = path("precious.txt")
        for args in (["--psd", path("missing.csv")], ["--lognormal", "1,7,1"], ["--mono", "1e13,1"], ["-n", "0"]):
            with open(target, "w") as f:
                f.write("precious\n")
            os.chmod(target, 0o640)
            p = run(["phi", "--mono", "1,1"] + args + ["--rods", target])
            self.assertEqual(p.returncode, 2, (args, p.stderr))
            with open(target) as f:
                self.assertEqual(f.read(), "precious\n", args)
        self.assertEqual([n for n in os.listdir(WORK) if "rcpack-" in n], [])  # no temporary left
        # A run that succeeds replaces it and keeps its permissions.
        self.assertEqual(run(["phi", "--mono", "1,1", "-n", "3", "--rods", target]).returncode, 0)
        with open(target) as f:
            self.assertEqual(len(f.read().splitlines()), 4)
        self.assertEqual(stat.S_IMODE(os.stat(target).st_mode), 0o640)
        self.assertEqual([n for n in os.listdir(WORK) if "rcpack-" in n], [])

    def test_help_wins_and_write_errors_count(self):
        p = run(["phi", "--mono", "1,1", "--help", "--bogus"])
        self.assertEqual(p.returncode, 0)
        self.assertTrue(p.stdout.startswith(b"usage: rcpack phi"))
        for args in (["--help"], ["--version"]):  # stdout closed: exit 1 with a message
            p = subprocess.run(["sh", "-c", '"$0" "$@" >&-', EXE] + args, stderr=subprocess.PIPE)
            self.assertEqual(p.returncode, 1, args)
            self.assertIn(b"writing to stdout failed", p.stderr)

    def test_non_utf8_and_huge_values(self):
        p = subprocess.run([EXE.encode(), b"phi", b"--mono", b"\xff\xfe,1"], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE)
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stderr.count(b"\n"), 1)


def limit(name):
    """N -> infinity limit of phi_RP from tests/reference/convergence_limits.csv."""
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "reference", "convergence_limits.csv")) as f:
        for line in f:
            if line.startswith(name + ","):
                return float(line.split(",")[1])
    raise KeyError(name)


class Tolerance(unittest.TestCase):
    """phi --tol: the converged estimate (rcp_phi_converged), its error and N."""

    def json(self, args, code=0):
        p = run(args + ["--json"])
        self.assertEqual(p.returncode, code, p.stderr)
        return json.loads(p.stdout), p.stderr.decode()

    def test_estimate_within_its_error_of_the_limit(self):
        for sigma, name, tol in ((0.5, "lognormal_s0.50", 1e-6), (1.0, "lognormal_s1.00", 1e-7)):
            out, err = self.json(["phi", "--lognormal", "1,%g,1" % sigma, "--tol", "%g" % tol])
            self.assertEqual(err, "")
            self.assertTrue(out["converged"])
            self.assertLessEqual(out["err"], tol)
            self.assertEqual(out["tol"], tol)
            self.assertEqual(out["n_max"], 2 ** 26)  # the automatic cap of a single lognormal
            self.assertLessEqual(out["n"], out["n_max"])
            self.assertLessEqual(abs(out["phi"] - limit(name)), 3 * out["err"], (sigma, out))
            # Closer to the limit than phi at the largest N used (the point of extrapolating).
            fixed, _ = self.json(["phi", "--lognormal", "1,%g,1" % sigma, "-n", str(out["n"])])
            self.assertLess(abs(out["phi"] - limit(name)), abs(fixed["phi"] - limit(name)))

    def test_text_output(self):
        p = run(["phi", "--lognormal", "1,0.5,1", "--tol", "1e-6"])
        self.assertEqual(p.returncode, 0, p.stderr)
        text = p.stdout.decode()
        self.assertRegex(text, r"^phi = 0\.7072\d+ \+- 0\.0+\d\d  \(N -> infinity limit, from N up to \d+ rods; "
                               r"f = 0\.7654\)\n"
                               r"note: \+- is the numerical error of the RP limit, not the model's distance from "
                               r"3-D packings \(see rcpack pack3d\)\n$")
        # Only the digits the error bar supports: the last printed digit is
        # the second significant digit of the error.
        value, err = re.match(r"^phi = (\S+) \+- (\S+) ", text).groups()
        self.assertEqual(len(value.split(".")[1]), len(err.split(".")[1]))
        self.assertRegex(err, r"^0\.0*[1-9]\d$")

    def test_the_limit_is_the_default(self):
        out, err = self.json(["phi", "--lognormal", "1,1,1"])
        self.assertEqual(err, "")
        self.assertIs(out["limit"], True)
        self.assertTrue(out["converged"])
        self.assertEqual(out["tol"], 1e-4)
        self.assertLessEqual(out["err"], 1e-4)
        self.assertLessEqual(abs(out["phi"] - limit("lognormal_s1.00")), out["err"])
        # err is the limit's numerical error, and says so; the model's distance is rcpack pack3d's.
        self.assertEqual(out["error_kind"], "numerical (RP limit)")
        self.assertIn("not the model's distance from 3-D packings", out["note"])
        self.assertIn("rcpack pack3d", out["note"])
        text = run(["phi", "--lognormal", "1,1,1"]).stdout.decode()
        self.assertIn("N -> infinity limit", text)
        # -n alone: phi at that N, as the paper reports it.
        fixed, _ = self.json(["phi", "--lognormal", "1,1,1", "-n", "64000"])
        self.assertIs(fixed["limit"], False)
        self.assertIsNone(fixed["error_kind"])  # no error bar at fixed N
        self.assertIn("rcpack pack3d", fixed["note"])
        self.assertEqual(round(fixed["phi"], 12), 0.80137985498)  # Table 1, sigma = 1, N = 64,000

    def test_under_resolved_component_warns(self):
        # 50/50 by volume, size ratio 1e5: the large spheres get 0 of 16000 rods.
        args = ["phi", "--mono", "1,0.5", "--mono", "100000,0.5", "-n", "16000"]
        p = run(args)
        self.assertEqual(p.returncode, 0, p.stderr)
        err = p.stderr.decode()
        self.assertEqual(err.count("\n"), 1, err)
        self.assertIn("rcpack: warning: component 2 (--mono '100000,0.5', 0.5 of the volume) gets 0 of the 16000 "
                      "rods, fewer than 100: phi is under-resolved; N >= 10000101 would resolve it", err)
        out, _ = self.json(args)
        self.assertEqual(len(out["warnings"]), 1)
        self.assertIn("gets 0 of the 16000 rods", out["warnings"][0])
        # Holding < 1e-3 of the volume, or resolved: no warning.
        for quiet in (["--mono", "1,0.9995", "--mono", "100000,0.0005", "-n", "16000"],
                      ["--mono", "1,0.5", "--mono", "10,0.5", "-n", "16000"]):
            self.assertEqual(run(["phi"] + quiet).stderr, b"", quiet)
        # At the N the warning names, the large component has its 100 rods.
        out, err = self.json(["phi", "--mono", "1,0.5", "--mono", "100000,0.5", "-n", "10000001"])
        self.assertEqual(out["warnings"], [])
        self.assertEqual(err, "")

    def test_unreached_tolerance_says_what_it_would_take(self):
        out, err = self.json(["phi", "--lognormal", "1,3,1", "--tol", "1e-5", "-n", "200000"], code=1)
        self.assertFalse(out["converged"])
        self.assertRegex(err, r"--tol 1e-05: not reached with N up to 200000 \(the -n given; error estimate \S+\); "
                              r"reaching it would take at most about N = \S+ rods \(\S+ GB of memory, about \d+ s "
                              r"at this run's speed\): raise the cap with -n; the best estimate is printed\n$")

    def test_not_reached_prints_the_best_estimate_and_fails(self):
        out, err = self.json(["phi", "--lognormal", "1,1,1", "--tol", "1e-12", "-n", "50000"], code=1)
        self.assertFalse(out["converged"])
        self.assertEqual(out["n_max"], 50000)
        self.assertLessEqual(out["n"], 50000)
        self.assertGreater(out["err"], 1e-12)
        self.assertLess(abs(out["phi"] - limit("lognormal_s1.00")), 1e-4)
        self.assertIn("--tol 1e-12: not reached", err)
        self.assertEqual(err.count("\n"), 1)
        # -n below the ladder's 8 rungs: no error bar (JSON null), still phi.
        out, err = self.json(["phi", "--lognormal", "1,1,1", "--tol", "1e-6", "-n", "2000"], code=1)
        self.assertIsNone(out["err"])
        self.assertGreater(out["phi"], 0.7)


class WideLimit(unittest.TestCase):
    """The default limit of a mixture whose large spheres hold half the volume
    but 1e-5 of the surface (size ratio 1e5): N_0 = 1e7, so its first error
    bar needs N = 1.1e8, above the fixed cap 2^26 the command line had. The
    automatic cap lets it converge; phi at N = 16000 (0.6435, the large
    spheres unrepresented) is far from that limit."""

    def test_ratio_1e5_mixture_reaches_the_default_tolerance(self):
        args = ["--mono", "1,0.5", "--mono", "100000,0.5"]
        p = run(["phi"] + args + ["--json"])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stderr, b"")
        out = json.loads(p.stdout)
        self.assertTrue(out["converged"])
        self.assertLessEqual(out["err"], 1e-4)
        self.assertGreater(out["n_max"], 2 ** 26)
        self.assertGreater(out["n"], 2 ** 26)
        self.assertAlmostEqual(out["phi"], 0.78307, delta=1e-4)
        # The same cap given by hand is not enough: no error bar, exit 1.
        p = run(["phi"] + args + ["--tol", "1e-4", "-n", str(2 ** 26), "--json"])
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertIsNone(json.loads(p.stdout)["err"])
        self.assertIn("reaching it would take N = 1.1e+08 rods", p.stderr.decode())
        # The viscosity at phi = 0.6 from that limit: about 17, not the 76
        # that phi_max at N = 16000 gives.
        p = run(["viscosity", "--phi", "0.6"] + args + ["--json"])
        self.assertEqual(p.returncode, 0, p.stderr)
        v = json.loads(p.stdout)
        self.assertAlmostEqual(v["phi_max"], out["phi"], delta=2e-4)
        self.assertTrue(16.5 < v["points"][0]["eta_r"] < 17.5, v)
        self.assertGreater(v["points"][0]["eta_r_err"], 0)


class Design(unittest.TestCase):
    """rcpack optimize (rcp_optimize_shares) and rcpack viscosity (rcp_kd_viscosity)."""

    def json(self, args):
        p = run(args + ["--json"])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stderr, b"")
        return json.loads(p.stdout)

    def phi(self, args):
        p = run(["phi"] + args + ["--json"])
        self.assertEqual(p.returncode, 0, p.stderr)
        # Mixtures with little surface in the large spheres draw the
        # under-resolution warning at small N; nothing else may be said.
        for line in p.stderr.decode().splitlines():
            self.assertTrue(line.startswith("rcpack: warning: component "), line)
        return json.loads(p.stdout)["phi"]

    def test_optimize_tridisperse(self):
        out = self.json(["optimize", "--mono", "1", "--mono", "3", "--mono", "9", "-n", "4000"])
        shares = [c["share"] for c in out["components"]]
        self.assertEqual([c["d43"] for c in out["components"]], [1, 3, 9])
        self.assertAlmostEqual(sum(shares), 1.0, delta=1e-12)
        self.assertTrue(all(0.0 <= x <= 1.0 for x in shares))
        self.assertGreater(out["evaluations"], 10)
        self.assertGreater(out["simplex_size"], 0)
        # The phi reported is phi_RP of the mixture at the shares printed.
        again = self.phi(sum((["--mono", "%s,%r" % (d, x)] for d, x in zip((1, 3, 9), shares)), []) + ["-n", "4000"])
        self.assertEqual(again, out["phi"])
        # At least as good as every point of a coarse grid of the simplex (step 0.1).
        best = 0.0
        for i in range(11):
            for j in range(11 - i):
                x = (i / 10, j / 10, (10 - i - j) / 10)
                comps = sum((["--mono", "%s,%r" % (d, v)] for d, v in zip((1, 3, 9), x) if v > 0), [])
                best = max(best, self.phi(comps + ["-n", "4000"]))
        self.assertGreaterEqual(out["phi"], best - 1e-12)
        self.assertGreater(out["phi"], self.phi(["--mono", "9,1", "-n", "4000"]) + 0.05)

    def test_optimize_bounds_range_and_text(self):
        out = self.json(["optimize", "--range", "1,8,4", "--lower", "0.2,0.2,0.2,0", "--upper", "1,1,1,0.3",
                         "-n", "2000"])
        d = [c["d43"] for c in out["components"]]
        self.assertEqual(len(d), 4)
        for a, b in zip(d, [1, 2, 4, 8]):
            self.assertAlmostEqual(a, b, delta=1e-12 * b)
        shares = [c["share"] for c in out["components"]]
        for x, lo, hi in zip(shares, (0.2, 0.2, 0.2, 0), (1, 1, 1, 0.3)):
            self.assertGreaterEqual(x, lo)
            self.assertLessEqual(x, hi)
        self.assertEqual([c["lower"] for c in out["components"]], [0.2, 0.2, 0.2, 0])
        p = run(["optimize", "--lognormal", "1,0.3", "--mono", "5", "-n", "2000"])
        self.assertEqual(p.returncode, 0, p.stderr)
        lines = p.stdout.decode().splitlines()
        self.assertRegex(lines[0], r"^phi = 0\.\d{12}  \(best shares; N = 2000 rods, f = 0\.7654; \d+ evaluations")
        self.assertEqual(lines[1].split(), ["kind", "d43", "sigma", "share"])
        self.assertEqual(lines[2].split()[:3], ["lognormal", "1", "0.3"])
        self.assertEqual(lines[3].split()[:3], ["mono", "5", "0"])
        self.assertAlmostEqual(float(lines[2].split()[3]) + float(lines[3].split()[3]), 1.0, delta=2e-9)

    def test_kinds_and_spellings(self):
        out = self.json(["optimize", "--lognormal", "1,0", "--mono", "2", "-n=300"])
        self.assertEqual([c["kind"] for c in out["components"]], ["lognormal", "mono"])
        self.assertEqual(out["n"], 300)

    def test_viscosity_not_converged_prints_and_fails(self):
        p = run(["viscosity", "--phi", "0.3", "--lognormal", "1,1,1", "-n", "50000", "--tol", "1e-12", "--json"])
        self.assertEqual(p.returncode, 1)
        out = json.loads(p.stdout)
        self.assertFalse(out["converged"])
        self.assertAlmostEqual(out["phi_max"], limit("lognormal_s1.00"), delta=1e-4)
        self.assertEqual(len(out["points"]), 1)
        err = p.stderr.decode()
        self.assertIn("--tol 1e-12: not reached", err)
        self.assertEqual(err.count("\n"), 1)

    def test_viscosity(self):
        out = self.json(["viscosity", "--phi", "0,0.3,0.5,0.6", "--phi-max", "0.64"])
        self.assertEqual(out["phi_max"], 0.64)
        self.assertEqual(out["phi_max_source"], "given")
        self.assertEqual(out["intrinsic_viscosity"], 2.5)
        for pt in out["points"]:
            want = (1 - pt["phi"] / 0.64) ** (-2.5 * 0.64)
            self.assertAlmostEqual(pt["eta_r"], want, delta=1e-13 * want)
        self.assertEqual(out["points"][0]["eta_r"], 1.0)
        # phi_max from components is their phi_RP; --intrinsic changes the exponent.
        out = self.json(["viscosity", "--phi", "0.55", "--lognormal", "1,0.5,1", "-n", "16000", "--intrinsic", "3"])
        self.assertEqual(out["phi_max"], self.phi(["--lognormal", "1,0.5,1", "-n", "16000"]))
        self.assertEqual(out["phi_max_source"], "rcp_phi")
        want = (1 - 0.55 / out["phi_max"]) ** (-3 * out["phi_max"])
        self.assertAlmostEqual(out["points"][0]["eta_r"], want, delta=1e-13 * want)
        out = self.json(["viscosity", "--phi", "0.55", "--lognormal", "1,0.5,1", "--tol", "1e-6"])
        self.assertEqual(out["phi_max_source"], "rcp_phi_converged")
        self.assertLessEqual(out["phi_max_err"], 1e-6)
        self.assertAlmostEqual(out["phi_max"], limit("lognormal_s0.50"), delta=3e-6)
        p = run(["viscosity", "--phi", "0.5", "--phi-max", "0.64"])
        self.assertEqual(p.stdout.decode().splitlines()[0], "phi_max = 0.64 (given), [eta] = 2.5")
        self.assertEqual(p.stdout.decode().splitlines()[2].split()[0], "0.5")


class Outputs(unittest.TestCase):
    """The files phi writes (--rods, --positions) go through the one writer
    every command uses: a symlink is written through - the file it names is
    replaced (by a temporary beside that file, renamed onto it), the link is
    kept - as rcpack batch -o does (test_batch.py Outputs)."""

    RUN = ["phi", "--mono", "1,1", "-n", "3"]

    def setUp(self):
        self.links = path("links")
        self.real = path("real")  # another directory: the temporary is made beside the file, not the link
        for d in (self.links, self.real):
            shutil.rmtree(d, ignore_errors=True)
            os.makedirs(d)

    def temporaries(self):
        return [n for d in (self.links, self.real) for n in os.listdir(d) if "rcpack-" in n]

    def written(self, name):
        with open(os.path.join(self.real, name)) as f:
            return f.read()

    def test_each_file_is_written_through_its_symlink(self):
        for option, first in (("--rods", "# rcpack rods"), ("--positions", "# rcpack positions")):
            with self.subTest(option):
                target = os.path.join(self.real, option[2:] + ".txt")
                with open(target, "w") as f:
                    f.write("old\n")
                os.chmod(target, 0o640)
                link = os.path.join(self.links, option[2:])
                os.symlink(os.path.join("..", "real", option[2:] + ".txt"), link)  # relative to the link
                chain = os.path.join(self.links, option[2:] + "-chain")
                os.symlink(link, chain)  # a link to the link
                for name in (link, chain):
                    with open(target, "w") as f:
                        f.write("old\n")
                    p = run(self.RUN + [option, name])
                    self.assertEqual(p.returncode, 0, p.stderr)
                    self.assertTrue(os.path.islink(link) and os.path.islink(chain), "a link was replaced")
                    self.assertTrue(self.written(option[2:] + ".txt").startswith(first))
                    self.assertEqual(stat.S_IMODE(os.stat(target).st_mode), 0o640)
                    self.assertEqual(self.temporaries(), [])
                # a link to a file not there yet: the file is made, the link kept
                dangling = os.path.join(self.links, option[2:] + "-new")
                os.symlink(os.path.join(self.real, option[2:] + "-new.txt"), dangling)
                p = run(self.RUN + [option, dangling])
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertTrue(os.path.islink(dangling))
                self.assertTrue(self.written(option[2:] + "-new.txt").startswith(first))
                # a run that fails leaves the file as it was, through the link too
                with open(target, "w") as f:
                    f.write("precious\n")
                p = run(["phi", "--lognormal", "1,7,1", "-n", "3", option, link])
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertEqual(self.written(option[2:] + ".txt"), "precious\n")
                self.assertTrue(os.path.islink(link))
                self.assertEqual(self.temporaries(), [])

    def test_a_link_and_its_file_are_one_file(self):
        target = os.path.join(self.real, "one.txt")
        os.symlink(target, os.path.join(self.links, "one"))
        p = run(self.RUN + ["--rods", target, "--positions", os.path.join(self.links, "one")])
        self.assertEqual(p.returncode, 2)
        self.assertIn("--rods and --positions name the same file", p.stderr.decode())
        self.assertFalse(os.path.exists(target))

    def test_dash_is_stdout(self):
        p = run(self.RUN + ["--rods", "-"], cwd=self.real)
        self.assertEqual(p.returncode, 0, p.stderr)
        lines = p.stdout.decode().splitlines()
        self.assertTrue(lines[0].startswith("# rcpack rods (Eq. 24): N = 3"), lines)
        self.assertEqual(len(lines), 1 + 3 + 1)  # the rods, then the result (fixed N: no error bar, no note)
        self.assertTrue(lines[-1].startswith("phi = "))
        self.assertEqual(os.listdir(self.real), [])  # no file named '-'

    def test_a_file_being_written_is_refused(self):
        target = os.path.join(self.real, "locked.txt")
        with open(target, "w") as f:
            f.write("being written\n")
            f.flush()
            fcntl.flock(f, fcntl.LOCK_EX)  # as a running rcpack holds it
            p = run(self.RUN + ["--rods", target])
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("another rcpack phi run is writing it", p.stderr.decode())
        self.assertEqual(self.written("locked.txt"), "being written\n")
        self.assertEqual(self.temporaries(), [])


class Progress(unittest.TestCase):
    # About 3 to 4 s on the project's 2-core machine (docs/algorithm.md section 4: sigma = 3
    # converges slowly, so big N is what a user would run).
    LONG = ["phi", "--lognormal", "1,3,1", "-n", "100000000"]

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
