#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest cli_psd: `rcpack phi --psd FILE[,VOLUME]` on the export corpus of
tests/data/psd through the library's reader: every styled export gives the
phi of its plain twin, every bad variant exits 2 with one line naming the
file and a line number, --psd-format and --psd-unit decide what a file does
not, --psd-column chooses one sample of a file with several (and a file
with several is refused without it), --psd-decimal decides the decimal
mark, volumes mix, --json says what was read.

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


def run(*args, command="phi"):
    return subprocess.run([CLI, command] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def phi(*args, command="phi"):
    p = run(*(list(args) + ["--json"]), command=command)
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
                     "value_sum": 100, "full_scale": 100, "lines_after": 0, "value_column": 4,
                     "value_columns": 1, "value_name": "Cumulative passing (%)", "horizontal": False,
                     "encoding": "utf-8", "decimal_mark": ",", "thousands_mark": None}})
        read = phi("--psd", os.path.join(PSD, "plain_powder.csv"), "-n", "1000")["components"][0]["read"]
        self.assertEqual((read["value_column"], read["value_name"], read["decimal_mark"], read["horizontal"]),
                         (3, "volume_percent", ".", False))

    def test_several_samples_need_psd_column(self):
        """A file with two samples side by side (columns) or one above the
        other (the rows of a horizontal table): refused without
        --psd-column, listing the candidates; with it, each sample is its
        single-sample twin."""
        p_phi = phi("--psd", os.path.join(PSD, "plain_powder.csv"), "-n", "16000")["phi"]
        q_phi = phi("--psd", os.path.join(PSD, "plain_powder_q.csv"), "-n", "16000")["phi"]
        self.assertGreater(abs(p_phi - q_phi), 1e-6)  # two samples, two answers
        records = os.path.join(PSD, "mastersizer3000_records.csv")
        with open(records, encoding="utf-8-sig") as f:
            labels = [line.split(",")[0] for line in f if line.startswith("Volume In")]
        self.assertEqual(len(labels), 2)
        for name, columns, names in (("two_samples.csv", (3, 4), ("Sample A (%)", "Sample B (%)")),
                                     ("mastersizer3000_records.csv", (2, 3), labels)):
            path = os.path.join(PSD, name)
            with self.subTest(name):
                p = run("--psd", path, "-n", "16000")
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertEqual(p.stdout, "")
                self.assertEqual(p.stderr.count("\n"), 1, p.stderr)
                self.assertTrue(p.stderr.startswith("rcpack: --psd '%s': " % path), p.stderr)
                self.assertIn("--psd-column", p.stderr)
                for column_name in names:
                    self.assertIn(column_name, p.stderr)
                for column, column_name, ref in zip(columns, names, (p_phi, q_phi)):
                    for choice in (str(column), column_name):
                        j = phi("--psd-column", choice, "--psd", path, "-n", "16000")
                        self.assertAlmostEqual(j["phi"], ref, delta=1e-12, msg=(name, choice))
                        read = j["components"][0]["read"]
                        self.assertEqual((read["value_column"], read["value_columns"], read["value_name"]),
                                         (column, 2, column_name))
                        self.assertEqual(read["horizontal"], name.startswith("mastersizer"))
                    self.assertAlmostEqual(phi("--psd-column=%d" % column, "--psd", path, "-n", "16000")["phi"],
                                           ref, delta=1e-12)
                # a column that is not there, or holds the sizes
                for choice in ("9", "Sample C (%)", "1"):
                    p = run("--psd-column", choice, "--psd", path, "-n", "16000")
                    self.assertEqual(p.returncode, 2, (choice, p.stderr))
                    self.assertEqual(p.stderr.count("\n"), 1, p.stderr)
                    self.assertTrue(p.stderr.startswith("rcpack: --psd '%s': " % path), p.stderr)
        # It applies to the --psd files after it, each read with it; viscosity takes it too.
        two = os.path.join(PSD, "two_samples.csv")
        both = phi("--psd", os.path.join(PSD, "plain_powder.csv"), "--psd-column", "4", "--psd", two, "-n", "16000")
        self.assertEqual([c["read"]["value_column"] for c in both["components"]], [3, 4])
        mix = phi("--psd", os.path.join(PSD, "plain_powder.csv"), "--psd", os.path.join(PSD, "plain_powder_q.csv"),
                  "-n", "16000")
        self.assertAlmostEqual(both["phi"], mix["phi"], delta=1e-12)
        self.assertEqual(run("--phi", "0.5", "--psd", two, command="viscosity").returncode, 2)
        v = phi("--phi", "0.5", "--psd-column", "Sample A (%)", "--psd", two, "-n", "16000", command="viscosity")
        self.assertAlmostEqual(v["phi_max"], p_phi, delta=1e-12)
        self.assertEqual(v["components"][0]["read"]["value_column"], 3)

    def test_psd_column_and_decimal_need_a_psd_after_them_and_a_valid_value(self):
        plain = os.path.join(PSD, "plain_powder.csv")
        for args, words in ((["--psd", plain, "--psd-column", "3"], "--psd-column applies to the --psd files after "
                                                                     "it, and none follows"),
                            (["--psd", plain, "--psd-decimal", "comma"], "--psd-decimal applies to the --psd files "
                                                                         "after it, and none follows"),
                            (["--psd-column", "0", "--psd", plain], "--psd-column '0': columns are counted from 1"),
                            (["--psd-column", "", "--psd", plain], "--psd-column '': empty"),
                            (["--psd-column", "99999999999", "--psd", plain], "too large"),
                            (["--psd-decimal", "dot", "--psd", plain], "--psd-decimal 'dot': expected point or comma")):
            with self.subTest(args):
                p = run(*args)
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertEqual(p.stderr, "rcpack: %s\n" % p.stderr[len("rcpack: "):].rstrip("\n"))
                self.assertIn(words, p.stderr)
                self.assertEqual(p.stdout, "")
        p = run("--psd-column", "3", "--mono", "1,1", command="optimize")
        self.assertEqual(p.returncode, 2)
        self.assertIn("--psd-column is not an option of 'optimize'", p.stderr)

    def test_psd_decimal_decides_what_the_numbers_do_not(self):
        """'1,500' is 1.5 with a decimal comma, 1500 with a thousands
        separator: --psd-decimal says which."""
        path = write("marks.csv", "Lower (um);Upper (um);Volume (%)\n1,500;2,250;20\n2,250;4,125;30\n"
                                  "4,125;8,750;50\n")
        comma = phi("--psd-decimal", "comma", "--psd", path, "-n", "4000")["components"][0]["read"]
        point = phi("--psd-decimal=point", "--psd", path, "-n", "4000")["components"][0]["read"]
        self.assertEqual((comma["size_min"], comma["size_max"], comma["decimal_mark"], comma["thousands_mark"]),
                         (1.5, 8.75, ",", None))
        self.assertEqual((point["size_min"], point["size_max"], point["thousands_mark"]), (1500, 8750, ","))
        # mixed with a --mono, the sizes matter
        a = phi("--psd-decimal", "comma", "--psd", path, "--mono", "3,1", "-n", "4000")["phi"]
        b = phi("--psd-decimal", "point", "--psd", path, "--mono", "3,1", "-n", "4000")["phi"]
        self.assertNotEqual(a, b)
        ref = phi("--psd", write("marks_twin.csv", "1.5,2.25,20\n2.25,4.125,30\n4.125,8.75,50\n"), "--mono", "3,1",
                  "-n", "4000")["phi"]
        self.assertAlmostEqual(a, ref, delta=1e-12)
        # the corpus file that nothing decides: refused naming the option, read with it
        undecided = os.path.join(PSD, "bad_thousands_undecided.csv")
        p = run("--psd", undecided)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("--psd-decimal", p.stderr)
        comma = phi("--psd-decimal", "comma", "--psd", undecided, "-n", "1000")["components"][0]["read"]
        point = phi("--psd-decimal", "point", "--psd", undecided, "-n", "1000")["components"][0]["read"]
        self.assertEqual((comma["size_min"], comma["size_max"], comma["decimal_mark"]), (1, 8, ","))
        self.assertEqual((point["size_min"], point["size_max"], point["thousands_mark"]), (1000, 8000, ","))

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

    def test_refusals_name_the_command_lines_options(self):
        """A file the reader refuses for want of an option: the message says
        which option decides it, as the command line takes it (never the C
        API's RCP_PSD_*, nor a batch job's "format" field)."""
        cases = [
            ("bad_size_volume_ambiguous.csv", "Say so with --psd-format lower-edges or --psd-format upper-edges"),
            ("bad_no_header_two_columns.csv",
             "say which with --psd-format KIND (classes, lower-edges, upper-edges, undersize, oversize or sample)"),
            ("bad_thousands_undecided.csv", "say which with --psd-decimal point or --psd-decimal comma"),
            ("two_samples.csv", "choose one with --psd-column NAME or INDEX"),
            ("mastersizer3000_records.csv", "choose one with --psd-column NAME or INDEX"),
            (write("one_column.txt", "3\n1.5\n2\n"), "or say so with --psd-format sample"),
        ]
        for name, words in cases:
            for command, extra in (("phi", []), ("viscosity", ["--phi", "0.5"])):
                with self.subTest(name, command=command):
                    p = run(*(extra + ["--psd", os.path.join(PSD, name)]), command=command)
                    self.assertEqual(p.returncode, 2, p.stderr)
                    self.assertEqual(p.stderr.count("\n"), 1, p.stderr)
                    self.assertTrue(p.stderr.endswith(words + "\n"), (p.stderr, words))
                    self.assertNotIn("RCP_", p.stderr)
                    self.assertNotIn('"format"', p.stderr)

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
