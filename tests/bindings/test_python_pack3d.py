#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest python_pack3d: 3-D packing (include/rcpack.h section 7) through the
Python package: Distribution.spheres and Distribution.pack3d.

Small packings (a few hundred spheres) so that the whole file runs in
seconds. The environment gives RCPACK_LIBRARY (the library under test);
runs under pytest or unittest.
"""
import ctypes
import math
import os
import sys
import unittest

import numpy as np

import rcpack
import rcpack_header  # tests/bindings: the header's constants and structs

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
N = 300




def mono():
    return rcpack.Distribution().add_mono(1.0, 1.0)


class Mirrors(unittest.TestCase):
    def test_ctypes_structs_are_the_header_structs(self):
        consts, structs = rcpack_header.constants_and_structs()
        for cls, name in ((rcpack.Pack3dOptions, "rcp_pack3d_options"), (rcpack.Pack3dResult, "rcp_pack3d_result"),
                          (rcpack.Pack3dProgress, "rcp_pack3d_progress")):
            self.assertEqual([f[0] for f in cls._fields_], structs[name], name)
        self.assertEqual(ctypes.sizeof(rcpack.Pack3dOptions), consts["RCPACK_PACK3D_OPTIONS_SIZE_V1"])
        self.assertEqual(ctypes.sizeof(rcpack.Pack3dResult), consts["RCPACK_PACK3D_RESULT_SIZE_V1"])
        self.assertEqual(rcpack.PACK3D_SPHERES_DEFAULT, consts["RCPACK_PACK3D_SPHERES_DEFAULT"])
        self.assertEqual(rcpack.ECANCELLED, consts["RCP_ECANCELLED"])
        self.assertEqual({v: k for k, v in rcpack.PACK3D_STOPS.items()},
                         {"jammed": consts["RCP_PACK3D_JAMMED"], "collision-cap": consts["RCP_PACK3D_COLLISION_CAP"],
                          "wall-cap": consts["RCP_PACK3D_WALL_CAP"], "time-cap": consts["RCP_PACK3D_TIME_CAP"]})
        self.assertEqual({v: k for k, v in rcpack.PACK3D_WARNINGS.items()},
                         {k: consts["RCPACK_PACK3D_WARN_" + k.upper().replace("-", "_")]
                          for k in ("few-spheres", "finite-size", "ordered", "not-jammed")})


class Spheres(unittest.TestCase):
    def test_counts_sum_to_n_by_number_shares(self):
        # Equal volumes of D = 1 and D = 2: numbers in the ratio 8 : 1.
        s = rcpack.Distribution().add_mono(1.0, 0.5).add_mono(2.0, 0.5).spheres(90)
        self.assertEqual((s.diameters.dtype, s.diameters.shape, s.counts.dtype), (np.float64, (90,), np.int64))
        self.assertEqual(list(s.counts), [80, 10])
        self.assertEqual(int(s.counts.sum()), 90)
        # Component by component (80 of D = 1, then 10 of D = 2), each largest first.
        self.assertEqual(list(s.diameters), [1.0] * 80 + [2.0] * 10)
        self.assertGreaterEqual(s.n_min, 2)
        self.assertLessEqual(s.n_min, 90)
        ln = rcpack.Distribution().add_lognormal(1.0, 0.5).add_mono(3.0, 0.2).spheres(1777)
        self.assertEqual(int(ln.counts.sum()), 1777)
        self.assertEqual(len(ln.counts), 2)

    def test_few_spheres_and_too_few(self):
        d = rcpack.Distribution().add_mono(1.0, 0.5).add_mono(2.0, 0.5)
        s = d.spheres(d.spheres(90).n_min)  # the fewest the box allows: 1/9 of them of D = 2
        self.assertLess(s.counts[1], 10)  # below RCPACK_PACK3D_FEW_SPHERES
        self.assertIn("few-spheres", s.warnings)
        self.assertTrue(s.warning_bits & 1)
        self.assertEqual(mono().spheres(N).warnings, [])
        with self.assertRaises(rcpack.Error) as e:
            d.spheres(s.n_min - 1)
        self.assertEqual(e.exception.status, -3)  # RCP_EN_RANGE
        self.assertEqual(e.exception.n_min, s.n_min)
        with self.assertRaises(rcpack.Error) as e:
            mono().spheres(1)
        self.assertEqual(e.exception.status, -3)
        with self.assertRaises(rcpack.Error) as e:
            rcpack.Distribution().spheres(10)
        self.assertEqual(e.exception.status, -5)  # RCP_EEMPTY


class Packing(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.d = mono()
        cls.p = cls.d.pack3d(N, seed=5)

    def test_one_packing(self):
        p = self.p
        self.assertIsInstance(p, rcpack.Packing3D)
        self.assertEqual((p.positions.dtype, p.positions.shape), (np.float64, (N, 3)))
        self.assertEqual((p.radii.dtype, p.radii.shape), (np.float64, (N,)))
        self.assertTrue(0.55 < p.phi < 0.70, p)
        self.assertEqual(p.seed, 5)
        self.assertTrue(p.jammed)
        self.assertEqual((p.stop, p.stop_code), ("jammed", 0))
        self.assertTrue(np.all(p.positions >= 0) and np.all(p.positions < p.box))
        self.assertTrue(np.all(p.radii == p.radii[0]) and p.radii[0] > 0)  # monodisperse
        # The radii and the box give phi.
        volume = math.fsum(4.0 / 3.0 * math.pi * r ** 3 for r in p.radii)
        self.assertAlmostEqual(volume / p.box ** 3 / p.phi, 1.0, delta=1e-12)
        self.assertGreater(p.reduced_pressure, 1e6)
        self.assertGreater(p.collisions, N)
        self.assertGreaterEqual(p.collisions_init, 0)
        self.assertTrue(p.time > 0 and p.seconds >= 0 and p.bytes > 0)
        self.assertTrue(0 <= p.rattlers < N // 2)
        self.assertTrue(5.0 < p.contacts < 7.0, p)  # isostatic jammed spheres: 6
        self.assertTrue(0 <= p.q6 < 1)
        self.assertIsInstance(p.warnings, list)
        self.assertTrue(all(isinstance(w, str) for w in p.warnings))
        self.assertNotIn("not-jammed", p.warnings)
        self.assertIn("phi=", repr(p))

    def test_same_seed_same_arrays_next_seed_differs(self):
        # (The same seed's positions again: test_many_packings_...)
        other = self.d.pack3d(N, seed=6)
        self.assertFalse(np.array_equal(other.positions, self.p.positions))
        self.assertNotEqual(other.phi, self.p.phi)
        bare = self.d.pack3d(N, seed=5, positions=False)
        self.assertIsNone(bare.positions)
        self.assertTrue(np.array_equal(bare.radii, self.p.radii))
        self.assertEqual(bare.phi, self.p.phi)

    def test_many_packings_are_the_single_packings_of_their_seeds(self):
        many = self.d.pack3d(N, packings=2, seed=4, threads=2)
        self.assertEqual(len(many), 2)
        self.assertEqual((many.positions.shape, many.radii.shape, many.phi.shape), ((2, N, 3), (2, N), (2,)))
        self.assertEqual(list(many.seed), [4, 5])
        self.assertEqual(len(many.stop), 2)
        one = many[1]
        self.assertEqual(one.phi, self.p.phi)
        self.assertTrue(np.array_equal(one.positions, self.p.positions))
        self.assertTrue(np.array_equal(many.positions[1], self.p.positions))
        self.assertTrue(np.array_equal(many.radii[1], self.p.radii))
        self.assertNotEqual(many.phi[0], many.phi[1])
        self.assertEqual(many[-2].phi, many.phi[0])
        with self.assertRaises(IndexError):
            many[2]

    def test_a_cap_is_reported_not_raised(self):
        p = self.d.pack3d(N, seed=5, max_collisions=N, positions=False)
        self.assertFalse(p.jammed)
        self.assertEqual(p.stop, "collision-cap")
        self.assertIn("not-jammed", p.warnings)
        self.assertLess(p.phi, self.p.phi)

    def test_bad_input_raises_the_status(self):
        cases = [(dict(spheres=1), -3), (dict(phi_init=0.7), -2), (dict(phi_init=0.0), -2),
                 (dict(growth_rate=0.0), -2), (dict(growth_rate=float("nan")), -2),
                 (dict(pressure_max=0.5), -2), (dict(packings=0), -2), (dict(packings=2, threads=0), -2)]
        for kw, status in cases:
            with self.subTest(**{k: repr(v) for k, v in kw.items()}):
                with self.assertRaises(rcpack.Error) as e:
                    self.d.pack3d(**dict(dict(spheres=N), **kw))
                self.assertIsInstance(e.exception, ValueError)
                self.assertEqual(e.exception.status, status, e.exception)
        with self.assertRaises(rcpack.Error) as e:
            rcpack.Distribution().pack3d(N)
        self.assertEqual(e.exception.status, -5)  # RCP_EEMPTY
        for bad in (dict(seed=-1), dict(seed=2**64), dict(spheres=1.5), dict(progress=3)):
            with self.subTest(**{k: repr(v) for k, v in bad.items()}):
                with self.assertRaises((TypeError, ValueError)):
                    self.d.pack3d(**dict(dict(spheres=N), **bad))

    def test_progress_sees_the_packing_and_may_cancel(self):
        seen = []

        def watch(p):
            seen.append((p.struct_size, p.packing, p.phase, p.seed, p.collisions, p.phi))
            return False

        p = self.d.pack3d(N, packings=1, seed=5, progress=watch)
        self.assertEqual((p.positions.shape, p.radii.shape, p.phi.shape), ((1, N, 3), (1, N), (1,)))
        self.assertTrue(np.array_equal(p.positions[0], self.p.positions))  # watching changes nothing
        self.assertTrue(seen)
        self.assertTrue(all(s[0] == ctypes.sizeof(rcpack.Pack3dProgress) and s[1] == 0 and s[2] in (0, 1)
                            and s[3] == 5 and s[4] >= 0 and 0 < s[5] < 0.75 for s in seen), seen[:3])
        self.assertIn(1, [s[2] for s in seen])
        calls = []
        with self.assertRaises(rcpack.Error) as e:
            self.d.pack3d(N, seed=5, progress=lambda p: calls.append(p.phi) or True)
        self.assertEqual(e.exception.status, rcpack.ECANCELLED)
        self.assertEqual(e.exception.status, -21)
        self.assertEqual(len(calls), 1)
        with self.assertRaises(rcpack.Error) as e:
            self.d.pack3d(N, packings=2, threads=2, progress=lambda p: p.packing == 1)
        self.assertEqual(e.exception.status, -21)

    def test_an_exception_in_progress_is_raised(self):
        def fail(p):
            raise KeyError("from the callback")

        with self.assertRaises(KeyError):
            self.d.pack3d(N, progress=fail)


if __name__ == "__main__":
    unittest.main(verbosity=2)
