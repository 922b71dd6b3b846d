#!/usr/bin/env python3
"""CTest cli_psd (issue 8): `rcpack phi --psd FILE` reads the example files of
tests/data (a class table and a sample), mixes with other components, and
reports a malformed row with its file and line number (exit status 2).

Usage: test_cli_psd.py RCPACK_CLI DATA_DIR WORK_DIR   (python3 stdlib)
"""
import json
import os
import subprocess
import sys
import unittest

CLI, DATA, WORK = sys.argv[1:4]
del sys.argv[1:4]


def run(*args):
    return subprocess.run([CLI, "phi"] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


class CliPsd(unittest.TestCase):
    def test_table_and_sample_files(self):
        for name, lo, hi in (("laser_diffraction.csv", 0.80, 0.86), ("sample_diameters.txt", 0.63, 0.68)):
            p = run("--psd", os.path.join(DATA, name), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            j = json.loads(p.stdout)
            self.assertEqual(j["components"], [{"kind": "psd", "file": os.path.join(DATA, name), "volume": 1}])
            self.assertTrue(lo < j["phi"] < hi, (name, j["phi"]))

    def test_mixes_with_other_components(self):
        alone = json.loads(run("--psd", os.path.join(DATA, "sample_diameters.txt"), "--json").stdout)["phi"]
        p = run("--psd", os.path.join(DATA, "sample_diameters.txt"), "--mono", "5,1", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertNotEqual(json.loads(p.stdout)["phi"], alone)

    def test_malformed_row_names_its_line(self):
        os.makedirs(WORK, exist_ok=True)
        path = os.path.join(WORK, "bad.csv")
        with open(path, "w") as f:
            f.write("# comment\nlower,upper,percent\n1,2,50\n2,x,50\n")
        p = run("--psd", path)
        self.assertEqual(p.returncode, 2)
        self.assertIn(path + ":4: field 2 'x' is not a finite number", p.stderr)
        self.assertEqual(p.stdout, "")

    def test_bad_table_gets_the_library_status(self):
        os.makedirs(WORK, exist_ok=True)
        path = os.path.join(WORK, "sum.csv")
        with open(path, "w") as f:
            f.write("1,2,40\n2,4,50\n")
        p = run("--psd", path)
        self.assertEqual(p.returncode, 2)
        self.assertIn("do not sum to 1", p.stderr)

    def test_missing_file(self):
        p = run("--psd", os.path.join(WORK, "does-not-exist.csv"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("cannot open", p.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
