#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest python_package: the Python package python/rcpack over the C ABI.

Runs under pytest (Debian's python3-pytest) or unittest. The environment
gives RCPACK_CLI (the command line, for C results to compare with),
RCPACK_LIBRARY (the library under test), RCPACK_BUILD (the build tree, for
cmake --install) and RCPACK_DATA (tests/data).
"""
import ctypes
import json
import math
import os
import subprocess
import sys
import tempfile
import threading
import unittest

import numpy as np

import rcpack
import rcpack_header  # tests/bindings: the header's constants and structs

CLI = os.environ.get("RCPACK_CLI")
DATA = os.environ.get("RCPACK_DATA", "")
BUILD = os.environ.get("RCPACK_BUILD")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def c_phi(args):
    """phi from the command line, which prints every double exactly."""
    out = subprocess.run([CLI, "phi", "--json"] + args, check=True, capture_output=True, text=True).stdout
    return json.loads(out)["phi"]


class Values(unittest.TestCase):
    def test_table1_and_table2_bit_for_bit_as_c(self):
        for sigma in (0.0, 0.5, 1.0):
            for n in (16000, 64000):
                got = rcpack.Distribution().add_lognormal(1.0, sigma, 1.0).phi(n)
                self.assertEqual(got, c_phi(["--lognormal", "1,%r,1" % sigma, "-n", str(n)]), (sigma, n))
        # docs/algorithm.md section 3, Table 1 (12 digits).
        self.assertEqual(round(rcpack.Distribution().add_lognormal(1, 1, 1).phi(64000), 12), 0.80137985498)
        for sa, sb in ((0, 0), (0.3, 0), (0, 0.3), (0.3, 0.3)):
            d = rcpack.Distribution().add_lognormal(1, sa, 0.5).add_lognormal(2, sb, 0.5)
            c = c_phi(["--lognormal", "1,%r,0.5" % sa, "--lognormal", "2,%r,0.5" % sb, "-n", "16000"])
            self.assertEqual(d.phi(16000), c)
        self.assertAlmostEqual(rcpack.Distribution().add_lognormal(1, 0.3, 0.5).add_mono(2, 0.5).phi(16000),
                               0.70236, delta=5e-6)

    def test_rods_pack_and_positions(self):
        d = rcpack.Distribution().add_lognormal(1.0, 0.5, 1.0).add_mono(3.0, 0.2)
        r = d.rods(5000)
        self.assertIsInstance(r, np.ndarray)
        self.assertEqual((r.dtype, r.shape), (np.float64, (5000,)))
        self.assertTrue(np.all(r[:-1] >= r[1:]) and r[-1] > 0)
        self.assertEqual(rcpack.pack(r), d.phi(5000))
        self.assertEqual(rcpack.pack(list(r[:10])), rcpack.pack(r[:10]))  # any array-like
        left, line, phi = rcpack.pack_positions(r[:100])
        self.assertEqual(left.shape, (100,))
        self.assertEqual(left[0], 0.0)
        self.assertAlmostEqual(math.fsum(r[:100]) / line, phi, delta=1e-13)
        counts = d.component_rods(5000)
        self.assertEqual((counts.dtype, len(counts)), (np.int64, 2))
        self.assertEqual(len(d), 2)

    def test_every_kind_and_the_limit(self):
        d = (rcpack.Distribution().add_table([1, 2, 4], [0.4, 0.6]).add_sample([3, 5, 7], [1, 2, 1])
             .add_power_law(1, 10, 0.5).add_rosin_rammler(5, 2).add_gaussian(4, 1))
        self.assertEqual(len(d), 5)
        phi, err, n = d.phi_converged(1e-4)
        self.assertTrue(0.6 < phi < 1 and 0 < err <= 1e-4 and n >= 1000)
        with self.assertRaises(rcpack.NotConverged) as e:
            rcpack.Distribution().add_lognormal(1, 3, 1).phi_converged(1e-9, n_max=20000)
        self.assertEqual(e.exception.status, -12)
        self.assertTrue(0.9 < e.exception.phi < 1)
        self.assertLessEqual(e.exception.n_used, 20000)
        self.assertAlmostEqual(rcpack.phi_lognormal_fit(1.0), 0.8013, delta=3e-4)
        self.assertEqual(rcpack.version()[0], 0)

    def test_design_and_viscosity(self):
        shares, phi, ev, size = rcpack.optimize_shares([1, 3, 9], n=2000)
        self.assertAlmostEqual(shares.sum(), 1.0, delta=1e-12)
        d = rcpack.Distribution()
        for x, s in zip((1, 3, 9), shares):
            d.add_mono(x, s)
        self.assertEqual(d.phi(2000), phi)
        self.assertGreater(ev, 10)
        self.assertAlmostEqual(rcpack.kd_viscosity(0.5, 0.64), (1 - 0.5 / 0.64) ** (-2.5 * 0.64), delta=1e-12)


class Files(unittest.TestCase):
    def test_read_psd_through_the_librarys_reader(self):
        m = rcpack.read_psd(os.path.join(DATA, "psd", "sieve_en933_passing.csv"))
        info = m.psd_info[0]
        self.assertEqual((info.format, info.rows, info.unit_name), ("undersize", 11, "mm"))
        self.assertEqual((info.size_min, info.size_max), (63.0, 63000.0))
        twin = rcpack.read_psd(os.path.join(DATA, "psd", "plain_sieve.csv"))
        self.assertAlmostEqual(m.phi(16000), twin.phi(16000), delta=1e-12)
        self.assertEqual(m.phi(16000), c_phi(["--psd", os.path.join(DATA, "psd", "sieve_en933_passing.csv"),
                                              "-n", "16000"]))
        t = rcpack.Distribution().add_psd_text("Size (um),Volume (%)\n1,20\n2,30\n4,50\n8,0\n", format="lower-edges")
        self.assertEqual(t.psd_info[0].format, "lower-edges")

    def test_refused_files_name_the_line(self):
        with self.assertRaises(rcpack.Error) as e:
            rcpack.read_psd(os.path.join(DATA, "psd", "bad_size_volume_ambiguous.csv"))
        self.assertEqual(e.exception.status, -19)
        self.assertIn('format="lower-edges" or format="upper-edges"', str(e.exception))
        with self.assertRaises(rcpack.Error) as e:
            rcpack.read_psd(os.path.join(DATA, "psd", "does-not-exist.csv"))
        self.assertEqual(e.exception.status, -20)
        with self.assertRaises(ValueError):
            rcpack.read_psd("x.csv", format="bins")




class ValueColumns(unittest.TestCase):
    """Files with several samples: psd_columns, read_psd(column=...), decimal=."""

    def setUp(self):
        self.two = os.path.join(DATA, "psd", "two_samples.csv")
        self.twin_a = os.path.join(DATA, "psd", "plain_powder.csv")    # column 3's values alone
        self.twin_b = os.path.join(DATA, "psd", "plain_powder_q.csv")  # column 4's

    def test_ctypes_mirrors_are_the_header_structs(self):
        consts, structs = rcpack_header.constants_and_structs()
        self.assertEqual(ctypes.sizeof(rcpack.PsdInfo), consts["RCPACK_PSD_INFO_SIZE_V3"])
        self.assertEqual(ctypes.sizeof(rcpack.PsdInfo), 472)
        self.assertEqual(rcpack.PsdInfo.lines_after.offset, consts["RCPACK_PSD_INFO_SIZE_V1"])
        self.assertEqual(rcpack.PsdInfo.decide_by.offset, consts["RCPACK_PSD_INFO_SIZE_V2"])
        self.assertEqual(rcpack.PsdInfo.decide_values.size, 8 * ctypes.sizeof(ctypes.c_int))
        self.assertEqual([rcpack.PSD_DECIDE_NONE, rcpack.PSD_DECIDE_FORMAT, rcpack.PSD_DECIDE_UNIT,
                          rcpack.PSD_DECIDE_COLUMN, rcpack.PSD_DECIDE_DECIMAL],
                         [consts["RCP_PSD_DECIDE_" + k] for k in ("NONE", "FORMAT", "UNIT", "COLUMN", "DECIMAL")])
        self.assertEqual(rcpack.PsdInfo.value_name.size, consts["RCPACK_PSD_NAME_SIZE"])
        self.assertEqual(ctypes.sizeof(rcpack.PsdOptions), consts["RCPACK_PSD_OPTIONS_SIZE_V1"])
        self.assertEqual([f[0] for f in rcpack.PsdInfo._fields_], structs["rcp_psd_info"])
        self.assertEqual([f[0] for f in rcpack.PsdOptions._fields_], structs["rcp_psd_options"])
        self.assertEqual(rcpack.UNITS["phi"], consts["RCP_UNIT_PHI"])

    def test_refused_without_a_column_naming_the_candidates(self):
        with self.assertRaises(rcpack.Error) as e:
            rcpack.read_psd(self.two)
        self.assertEqual(e.exception.status, -19)  # RCP_EAMBIGUOUS
        self.assertIn("Sample A (%)", str(e.exception))
        self.assertIn("Sample B (%)", str(e.exception))
        self.assertEqual(e.exception.info.value_columns, 2)

    def test_psd_columns(self):
        self.assertEqual(rcpack.psd_columns(self.two), [3, 4])
        with open(self.two, "rb") as fh:
            self.assertEqual(rcpack.psd_text_columns(fh.read()), [3, 4])
        self.assertEqual(len(rcpack.psd_columns(self.twin_a)), 1)
        with self.assertRaises(rcpack.Error) as e:
            rcpack.psd_columns(os.path.join(DATA, "psd", "does-not-exist.csv"))
        self.assertEqual(e.exception.status, -20)

    def test_a_column_by_number_or_header_reads_that_sample(self):
        a = rcpack.read_psd(self.twin_a).phi(16000)
        b = rcpack.read_psd(self.twin_b).phi(16000)
        self.assertNotAlmostEqual(a, b, delta=1e-6)  # two different samples
        for column, want in ((3, a), ("Sample A (%)", a), (b"Sample A (%)", a), (4, b), ("Sample B (%)", b)):
            with self.subTest(column=column):
                d = rcpack.read_psd(self.two, column=column)
                self.assertAlmostEqual(d.phi(16000), want, delta=1e-12)
                info = d.psd_info[0]
                n = column if isinstance(column, int) else 3 if "A" in str(column) else 4
                self.assertEqual((info.value_column, info.value_columns), (n, 2))
                self.assertEqual(info.column_name, "Sample %s (%%)" % "AB"[n - 3])
                self.assertIn("column=%d" % n, repr(info))
        with open(self.two, encoding="utf-8") as fh:
            t = rcpack.Distribution().add_psd_text(fh.read(), column=4)
        self.assertAlmostEqual(t.phi(16000), b, delta=1e-12)

    def test_bad_columns_and_decimal_marks(self):
        for column in (5, 1):  # not in the table; the size column
            with self.subTest(column=column):
                with self.assertRaises(rcpack.Error) as e:
                    rcpack.read_psd(self.two, column=column)
                self.assertEqual(e.exception.status, -18)  # RCP_EFORMAT
        with self.assertRaises(rcpack.Error):
            rcpack.read_psd(self.two, column="Sample C (%)")
        for bad, exc in ((0, ValueError), (-1, ValueError), ("", ValueError), (True, TypeError), (3.0, TypeError)):
            with self.subTest(column=bad):
                with self.assertRaises(exc):
                    rcpack.read_psd(self.two, column=bad)
        for bad in (";", "'", 44):
            with self.assertRaises(ValueError):
                rcpack.read_psd(self.twin_a, decimal=bad)

    def test_decimal_mark(self):
        text = "Size (um);Passing (%)\n1,500;0\n2,000;40\n4,000;100\n"  # 1500 or 1.5: the text cannot say
        with self.assertRaises(rcpack.Error) as e:
            rcpack.Distribution().add_psd_text(text)
        self.assertEqual(e.exception.status, -19)
        comma = rcpack.Distribution().add_psd_text(text, decimal=",").psd_info[0]
        self.assertEqual((comma.decimal, comma.thousands, comma.size_min, comma.size_max), (",", None, 1.5, 4.0))
        point = rcpack.Distribution().add_psd_text(text, decimal=".").psd_info[0]
        self.assertEqual((point.decimal, point.thousands, point.size_min, point.size_max), (None, ",", 1500.0, 4000.0))
        self.assertEqual((point.encoding_name, point.value_column, point.value_columns, point.column_name),
                         ("utf-8", 2, 1, "Passing (%)"))
        self.assertNotIn("column=", repr(point))  # one candidate: nothing was chosen


class RefusalMessages(unittest.TestCase):
    """A refused file's message: the library's words up to message_base, then
    " with " and the keyword of read_psd that would decide, as Python
    spells it (never the C API's RCP_* names nor the command line's
    --psd-* options)."""

    def refusal(self, text=None, path=None, **kw):
        with self.assertRaises(rcpack.Error) as e:
            if path is not None:
                rcpack.read_psd(path, **kw)
            else:
                rcpack.Distribution().add_psd_text(text, **kw)
        return e.exception

    def assert_python_words(self, e, decide_by, spelled):
        info = e.info
        self.assertEqual(e.status, -19)  # RCP_EAMBIGUOUS
        self.assertEqual(info.decide_by, decide_by)
        base = info.message[:info.message_base].decode()
        self.assertEqual(e.message, base + " with " + spelled)
        self.assertIn(spelled, str(e))
        self.assertNotIn("RCP_", e.message)
        self.assertNotIn("--psd-", e.message)
        self.assertNotEqual(e.message, info.message.decode())  # info.message: the C API's words

    def test_format_with_two_values(self):
        e = self.refusal(path=os.path.join(DATA, "psd", "bad_size_volume_ambiguous.csv"))
        self.assert_python_words(e, rcpack.PSD_DECIDE_FORMAT, 'format="lower-edges" or format="upper-edges"')
        self.assertTrue(e.message.startswith("line 1, column 1"), e.message)
        self.assertIn("Say so with format=", e.message)

    def test_format_with_one_value(self):
        e = self.refusal("1.5\n2.5\n3.5\n")
        self.assert_python_words(e, rcpack.PSD_DECIDE_FORMAT, 'format="sample"')
        self.assertEqual(rcpack.Distribution().add_psd_text("1.5\n2.5\n3.5\n", format="sample").psd_info[0].rows, 3)

    def test_format_with_every_value(self):
        e = self.refusal("1;2;3;4\n5;6;7;8\n")
        self.assert_python_words(e, rcpack.PSD_DECIDE_FORMAT, 'one of format="classes", "lower-edges", '
                                 '"upper-edges", "undersize", "oversize" or "sample"')

    def test_decimal(self):
        e = self.refusal("Size (um);Passing (%)\n1,500;0\n2,000;40\n4,000;100\n")
        self.assert_python_words(e, rcpack.PSD_DECIDE_DECIMAL, 'decimal="." or decimal=","')
        self.assertIn("say which with decimal=", e.message)

    def test_column(self):
        e = self.refusal(path=os.path.join(DATA, "psd", "two_samples.csv"))
        self.assert_python_words(e, rcpack.PSD_DECIDE_COLUMN, "column=NAME or column=INDEX")
        self.assertIn("'Sample A (%)'", e.message)
        self.assertIn("choose one with column=", e.message)

    def test_unit_and_values_it_does_not_know(self):
        # No refusal of today's reader names a unit: the spelling from a PsdInfo.
        info = rcpack.PsdInfo(struct_size=ctypes.sizeof(rcpack.PsdInfo), message=b"sizes in what? Say so with unit X",
                              message_base=21, decide_by=rcpack.PSD_DECIDE_UNIT, n_decide_values=1)
        info.decide_values[0] = rcpack.UNITS["um"]
        self.assertEqual(rcpack._psd_message(info), 'sizes in what? Say so with unit="um"')
        info.decide_values[0] = 99  # a value the library does not name: its message whole
        self.assertEqual(rcpack._psd_message(info), "sizes in what? Say so with unit X")
        info.decide_values[0], info.decide_by = 2, 77  # an option this package does not know
        self.assertEqual(rcpack._psd_message(info), "sizes in what? Say so with unit X")

    def test_a_refusal_no_option_decides_keeps_the_librarys_message(self):
        for e in (self.refusal("a\n"), self.refusal("1,2,40\n2,4,50\n"),
                  self.refusal(path=os.path.join(DATA, "psd", "does-not-exist.csv"))):
            with self.subTest(e.message):
                self.assertEqual(e.info.decide_by, rcpack.PSD_DECIDE_NONE)
                self.assertTrue(e.message)
                self.assertEqual(e.message, e.info.message.decode())
                self.assertEqual(e.info.message_base, len(e.info.message))


class Errors(unittest.TestCase):
    def test_every_refusal_is_an_error_and_changes_nothing(self):
        d = rcpack.Distribution().add_lognormal(1, 0.5, 1)
        before = d.phi(1000)
        cases = [
            (lambda: d.add_lognormal(float("nan"), 0.5, 1), -2), (lambda: d.add_lognormal(1, -1, 1), -2),
            (lambda: d.add_lognormal(1, 7, 1), -9), (lambda: d.add_mono(1e13, 1), -9),
            (lambda: d.add_mono(1, -1), -2), (lambda: d.add_table([1, 2, 4], [0.5, 0.4]), -14),
            (lambda: d.add_table([2, 1, 4], [0.5, 0.5]), -13), (lambda: d.add_sample([1, -2]), -15),
            (lambda: d.add_sample([]), -16), (lambda: d.add_power_law(0, 1, 0.5), -2),
            (lambda: d.add_rosin_rammler(1, 0.5), -2), (lambda: d.add_gaussian(1, 0), -2),
            (lambda: d.add_psd_text("1,2,40\n2,4,50\n"), -14), (lambda: d.add_psd_text("a\n"), -18),
            (lambda: d.phi(0), -3), (lambda: d.phi(rcpack.MAX_RODS + 1), -3), (lambda: d.rods(-1), -3),
            (lambda: d.phi_converged(-1), -2), (lambda: d.component_rods(0), -3),
            (lambda: rcpack.pack([1, 2]), -6), (lambda: rcpack.pack([1, float("nan")]), -7),
            (lambda: rcpack.pack([0, 0]), -8), (lambda: rcpack.pack([1], f=-1), -2), (lambda: rcpack.pack([]), -3),
            (lambda: rcpack.pack_positions([1, 2]), -6), (lambda: rcpack.kd_viscosity(0.7, 0.64), -9),
            (lambda: rcpack.optimize_shares([1, 2], lower=[0.6, 0.6]), -2),
            (lambda: rcpack.Distribution().phi(100), -5),
        ]
        for call, status in cases:
            with self.assertRaises(rcpack.Error) as e:
                call()
            self.assertIsInstance(e.exception, ValueError)
            self.assertEqual(e.exception.status, status, e.exception)
            self.assertTrue(e.exception.message)
        self.assertEqual(d.phi(1000), before)
        self.assertEqual(len(d), 1)
        for bad in (lambda: d.phi(1.5), lambda: d.phi("10"), lambda: rcpack.pack([[1, 2]]),
                    lambda: d.add_table([1, 2], [0.5, 0.5])):
            with self.assertRaises((TypeError, ValueError)):
                bad()

    def test_help_is_useful(self):
        for obj in (rcpack, rcpack.Distribution, rcpack.Distribution.phi_converged, rcpack.read_psd, rcpack.pack,
                    rcpack.Error, rcpack.optimize_shares, rcpack.kd_viscosity, rcpack.Distribution.add_table):
            self.assertTrue(obj.__doc__ and len(obj.__doc__) > 30, obj)


class Threads(unittest.TestCase):
    def test_two_threads_get_what_one_gets(self):
        dists = [rcpack.Distribution().add_lognormal(1, s, 1).add_mono(2, 0.3) for s in (0.2, 0.9)]
        alone = [d.phi(400000) for d in dists]
        got = [None, None]

        def work(i):
            got[i] = dists[i].phi(400000)

        ts = [threading.Thread(target=work, args=(i,)) for i in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
        self.assertEqual(got, alone)


class Installed(unittest.TestCase):
    def test_installed_package_imports_from_outside_the_tree(self):
        if not BUILD:
            self.skipTest("RCPACK_BUILD not set")
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.run(["cmake", "--install", BUILD, "--prefix", prefix], check=True, capture_output=True)
            found = [os.path.join(r, f) for r, _, fs in os.walk(prefix) for f in fs
                     if f == "__init__.py" and r.endswith(os.path.join("", "rcpack"))]
            self.assertEqual(len(found), 1, found)
            site = os.path.dirname(os.path.dirname(found[0]))
            env = {k: v for k, v in os.environ.items() if k not in ("RCPACK_LIBRARY", "PYTHONPATH", "LD_LIBRARY_PATH")}
            env["PYTHONPATH"] = site
            code = ("import rcpack, sys; assert rcpack.__file__.startswith(%r), rcpack.__file__; "
                    "print(rcpack.Distribution().add_lognormal(1, 1, 1).phi(64000))" % site)
            out = subprocess.run([sys.executable, "-c", code], cwd=tempfile.gettempdir(), env=env, check=True,
                                 capture_output=True, text=True).stdout
            self.assertEqual(round(float(out), 12), 0.80137985498)

    def test_pip_installs_the_package(self):
        if subprocess.run([sys.executable, "-m", "pip", "--version"], capture_output=True).returncode != 0:
            self.skipTest("no pip for %s" % sys.executable)
        src = os.path.join(os.path.dirname(os.path.abspath(rcpack.__file__)), "..")
        with tempfile.TemporaryDirectory() as target:
            p = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index",
                                "--no-build-isolation", "--target", target, src], capture_output=True, text=True)
            if p.returncode != 0 and "setuptools" in p.stdout + p.stderr:
                self.skipTest("pip cannot build here without network: " + p.stderr.strip().splitlines()[-1])
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            env = dict(os.environ, PYTHONPATH=target)
            code = "import rcpack; print(rcpack.__file__); print(rcpack.Distribution().add_mono(1, 1).phi(16000))"
            out = subprocess.run([sys.executable, "-c", code], cwd=tempfile.gettempdir(), env=env, check=True,
                                 capture_output=True, text=True).stdout.split()
            self.assertTrue(out[0].startswith(target), out)
            self.assertEqual(round(float(out[1]), 12), 0.643485469177)


if __name__ == "__main__":
    unittest.main(verbosity=2)
