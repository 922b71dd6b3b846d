#!/usr/bin/env python3
"""CTest cli_psd: `rcpack phi --psd FILE[,VOLUME]` on the export corpus of
tests/data/psd through the library's reader: every styled export gives the
phi of its plain twin, every bad variant exits 2 with one line naming the
file and a line number, --psd-format and --psd-unit decide what a file does
not, volumes mix, --json says what was read.

Usage: test_cli_psd.py RCPACK_CLI DATA_DIR WORK_DIR   (python3 stdlib)
"""
import json
import os
import re
import subprocess
import sys
import unittest

CLI, DATA, WORK = sys.argv[1:4]
del sys.argv[1:4]
PSD = os.path.join(DATA, "psd")


def run(*args):
    return subprocess.run([CLI, "phi"] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def phi(*args):
    p = run(*(list(args) + ["--json"]))
    if p.returncode != 0:
        raise AssertionError("%s: exit %d: %s" % (args, p.returncode, p.stderr))
    return json.loads(p.stdout)


def write(name, text):
    os.makedirs(WORK, exist_ok=True)
    path = os.path.join(WORK, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


STYLED = {
    "mastersizer_classes.txt": "plain_laser.csv", "horiba_la_undersize.csv": "plain_laser.csv",
    "sympatec_helos_q3.txt": "plain_laser.csv", "microtrac_pass.csv": "plain_laser.csv",
    "oversize_fraction_nm.tsv": "plain_laser.csv", "fractions_quoted.csv": "plain_laser.csv",
    "sieve_en933_passing.csv": "plain_sieve.csv", "astm_c136_retained.csv": "plain_sieve.csv",
}


class CliPsd(unittest.TestCase):
    def test_every_style_gives_its_twins_phi(self):
        for styled, twin in STYLED.items():
            with self.subTest(styled):
                a = phi("--psd", os.path.join(PSD, styled), "-n", "16000")
                b = phi("--psd", os.path.join(PSD, twin), "-n", "16000")
                self.assertAlmostEqual(a["phi"], b["phi"], delta=1e-12)
                self.assertEqual(a["warnings"], [])
        # And the default, the limit, agrees as well.
        a = phi("--psd", os.path.join(PSD, "sieve_en933_passing.csv"))
        b = phi("--psd", os.path.join(PSD, "plain_sieve.csv"))
        self.assertTrue(a["limit"] and a["converged"])
        self.assertAlmostEqual(a["phi"], b["phi"], delta=1e-12)

    def test_json_says_what_was_read(self):
        path = os.path.join(PSD, "sieve_en933_passing.csv")
        j = phi("--psd", path + ",2", "--mono", "100,1", "-n", "20000")
        self.assertEqual(j["components"][0], {
            "kind": "psd", "file": path, "volume": 2,
            "read": {"format": "undersize", "rows": 11, "unit": "mm", "size_min": 63, "size_max": 63000,
                     "value_sum": 100, "full_scale": 100}})

    def test_every_bad_variant_is_one_line_with_a_line_number(self):
        bad = sorted(f for f in os.listdir(PSD) if f.startswith("bad_"))
        self.assertGreaterEqual(len(bad), 10)
        for name in bad:
            with self.subTest(name):
                path = os.path.join(PSD, name)
                p = run("--psd", path)
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertEqual(p.stdout, "")
                self.assertEqual(p.stderr.count("\n"), 1, p.stderr)
                self.assertRegex(p.stderr, r"^rcpack: --psd '%s': lines? \d+" % re.escape(path))

    def test_ambiguous_file_names_the_option_and_the_option_decides(self):
        path = write("size_volume.csv", "Size (um),Volume (%)\n1,20\n2,30\n4,50\n8,0\n")
        p = run("--psd", path)
        self.assertEqual(p.returncode, 2)
        self.assertIn("--psd-format lower-edges", p.stderr)
        a = phi("--psd-format", "lower-edges", "--psd", path, "-n", "4000")
        b = phi("--psd", write("twin.csv", "1,2,20\n2,4,30\n4,8,50\n"), "-n", "4000")
        self.assertEqual(a["phi"], b["phi"])
        self.assertEqual(a["components"][0]["read"]["format"], "lower-edges")
        # A one-column file is a sample only when told.
        col = write("column.txt", "3\n1.5\n2\n")
        self.assertEqual(run("--psd", col).returncode, 2)
        self.assertEqual(phi("--psd-format", "sample", "--psd", col, "-n", "100")["components"][0]["read"]["format"],
                         "sample")

    def test_units_and_volumes_mix(self):
        mm = write("mm.csv", "Lower (mm),Upper (mm),%\n0.001,0.002,20\n0.002,0.004,30\n0.004,0.008,50\n")
        bare = write("bare.csv", "10,20,40\n20,40,60\n")
        um = write("um.csv", "1,2,20\n2,4,30\n4,8,50\n")
        ref = phi("--psd", um + ",1", "--psd", bare + ",3", "-n", "8000")["phi"]
        # A file in stated units with one in none: refused, naming --psd-unit.
        p = run("--psd", mm, "--psd", bare + ",3", "-n", "8000")
        self.assertEqual(p.returncode, 2)
        self.assertIn("names no unit", p.stderr)
        self.assertIn("--psd-unit", p.stderr)
        got = phi("--psd", mm, "--psd-unit", "um", "--psd", bare + ",3", "-n", "8000")["phi"]
        self.assertAlmostEqual(got, ref, delta=1e-12)
        # --mono sizes mixed with files in units are micrometres.
        a = phi("--psd", mm, "--mono", "30,1", "-n", "8000")["phi"]
        b = phi("--psd", um, "--mono", "30,1", "-n", "8000")["phi"]
        self.assertAlmostEqual(a, b, delta=1e-12)
        self.assertNotEqual(phi("--psd", um, "-n", "8000")["phi"], b)

    def test_a_file_whose_name_ends_like_a_volume(self):
        odd = write("odd,2", "1,2,20\n2,4,30\n4,8,50\n")
        write("odd", "1,2,50\n2,4,50\n")
        p = run("--psd", odd, "-n", "1000")
        self.assertEqual(p.returncode, 2)
        self.assertIn("write '%s,1'" % odd, p.stderr)
        self.assertEqual(phi("--psd", odd + ",1", "-n", "1000")["components"][0]["file"], odd)

    def test_malformed_row_names_file_line_and_column(self):
        path = write("bad.csv", "# comment\nlower,upper,percent\n1,2,50\n2,x,50\n")
        p = run("--psd", path)
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stderr, "rcpack: --psd '%s': line 4, column 2: 'x' is not a number (every line after "
                                   "the header must be a data row)\n" % path)
        self.assertEqual(p.stdout, "")
        p = run("--psd", write("sum.csv", "1,2,40\n2,4,50\n"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("the class values sum to 90", p.stderr)

    def test_missing_file(self):
        p = run("--psd", os.path.join(WORK, "does-not-exist.csv"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("cannot open: No such file or directory", p.stderr)

    def test_example_files(self):
        for name, lo, hi in (("laser_diffraction.csv", 0.80, 0.86), ("sample_diameters.txt", 0.63, 0.68)):
            j = phi("--psd", os.path.join(PSD, name))
            self.assertTrue(lo < j["phi"] < hi, (name, j["phi"]))
            self.assertTrue(j["converged"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
