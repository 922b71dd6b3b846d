#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest cli_pack3d_*: rcpack pack3d, its files, and batch pack3d jobs.

  cli_pack3d_values    --json (fields, types, every number "%.17g"), phi_3d
                       the mean of the packings' phi and phi_3d_sd their
                       sample sd, phi_rp that of rcpack phi, the text output
                       line by line, the same bytes with -j 1 and -j 2
  cli_pack3d_files     --config in extended XYZ (each packing's file, N
                       lines, the lattice, positions in [0, L), phi from the
                       file equal to the reported one, no pair overlapping)
                       and --picture (a PNG whose chunks, CRCs, zlib stream
                       and Adler-32 check, 800x800, spheres drawn)
  cli_pack3d_bad_args  every bad invocation: exit status 2, one line on
                       stderr naming what is wrong, nothing on stdout, no
                       file left; the {seed} rule of --config
  cli_pack3d_progress  the progress line on a terminal (script(1)): the
                       packing last heard from, its collisions, phi, pressure
  cli_pack3d_batch     a batch "task": "pack3d" job's row: rcpack pack3d's
                       numbers, in CSV and JSON Lines; its bad fields

Few spheres (300) and two packings, so that the whole file takes seconds.
Usage: test_cli_pack3d.py RCPACK_EXECUTABLE WORKDIR [TestCase ...]   (python3 stdlib)
"""
import json
import math
import os
import re
import shutil
import statistics
import struct
import subprocess
import sys
import time
import unittest
import zlib

EXE = None
WORK = None
# A bidisperse mixture of a narrow lognormal and spheres twice as large.
COMPONENTS = ["--lognormal", "1,0.2,0.5", "--mono", "2,0.5"]
QUICK = COMPONENTS + ["--spheres", "300", "--packings", "2", "--seed", "7"]


def run(args, **kw):
    return subprocess.run([EXE] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600, **kw)


def path(name):
    return os.path.join(WORK, name)


_cache = {}


def quick_run(threads):
    """The quick packings with their files, run once per thread count."""
    if threads not in _cache:
        d = path("runs/j%d" % threads)
        os.makedirs(d, exist_ok=True)
        p = run(["pack3d"] + QUICK + ["-j", str(threads), "--json", "--config", os.path.join(d, "c{seed}.xyz"),
                                      "--picture", os.path.join(d, "first.png")])
        assert p.returncode == 0, p.stderr
        _cache[threads] = (p, d)
    return _cache[threads]


def raw_numbers(obj, out):
    """Every number of a JSON value parsed with numbers kept as text."""
    if isinstance(obj, dict):
        for v in obj.values():
            raw_numbers(v, out)
    elif isinstance(obj, list):
        for v in obj:
            raw_numbers(v, out)
    elif isinstance(obj, str) and obj.startswith("#num:"):
        out.append(obj[5:])
    return out


class Values(unittest.TestCase):
    def test_json_fields_and_types(self):
        p, _ = quick_run(2)
        j = json.loads(p.stdout)
        for key, kind in (("phi_3d", float), ("phi_3d_sd", float), ("spheres", int), ("packings", list),
                          ("phi_rp", float), ("phi_rp_err", float), ("protocol", dict), ("components", list),
                          ("warnings", list), ("note", str)):
            self.assertIsInstance(j[key], kind, key)
        self.assertEqual(j["spheres"], 300)
        self.assertEqual(len(j["packings"]), 2)
        for k, pk in enumerate(j["packings"]):
            self.assertEqual(pk["seed"], 7 + k)
            for key, kind in (("phi", float), ("collisions", int), ("reduced_pressure", float), ("seconds", float),
                              ("contacts", float), ("rattlers", int), ("q6", float), ("jammed", bool),
                              ("stop", str)):
                self.assertIsInstance(pk[key], kind, key)
            self.assertEqual(pk["jammed"], pk["stop"] == "jammed")
            self.assertTrue(0.5 < pk["phi"] < 0.74, pk["phi"])
        proto = j["protocol"]
        for key in ("spheres", "phi_init", "growth_rate", "pressure_max", "renorm_interval", "skin",
                    "max_collisions", "seed", "packings"):
            self.assertIn(key, proto)
        self.assertEqual((proto["spheres"], proto["seed"], proto["packings"]), (300, 7, 2))
        self.assertEqual(proto["max_collisions"], 100000 * 300)  # the library's cap, 100000 N
        # Spheres per component, summing to N; the two components as given.
        self.assertEqual([c["kind"] for c in j["components"]], ["lognormal", "mono"])
        self.assertEqual(sum(c["spheres"] for c in j["components"]), 300)
        self.assertTrue(all(c["spheres"] > 10 for c in j["components"]))
        self.assertEqual(j["error_kind"]["phi_rp_err"], "numerical (RP limit)")

    def test_numbers_have_17_significant_digits(self):
        p, _ = quick_run(2)
        j = json.loads(p.stdout, parse_float=lambda s: "#num:" + s)
        j.pop("components")  # the components as given, written as rcpack phi --json writes them
        numbers = raw_numbers(j, [])
        self.assertGreater(len(numbers), 20)
        for s in numbers:
            self.assertEqual("%.17g" % float(s), s)

    def test_phi_3d_is_the_mean_and_sd_the_sample_sd(self):
        p, _ = quick_run(2)
        j = json.loads(p.stdout)
        phis = [pk["phi"] for pk in j["packings"]]
        self.assertAlmostEqual(j["phi_3d"], sum(phis) / len(phis), delta=1e-15)
        self.assertAlmostEqual(j["phi_3d_sd"], statistics.stdev(phis), delta=1e-12 * j["phi_3d_sd"])
        self.assertNotEqual(phis[0], phis[1])  # two seeds, two packings
        self.assertAlmostEqual(j["rp_minus_3d"], j["phi_rp"] - j["phi_3d"], delta=1e-15)

    def test_phi_rp_is_that_of_rcpack_phi(self):
        p, _ = quick_run(2)
        j = json.loads(p.stdout)
        q = run(["phi", "--json"] + COMPONENTS)
        ref = json.loads(q.stdout)
        self.assertEqual((j["phi_rp"], j["phi_rp_err"], j["phi_rp_n"]), (ref["phi"], ref["err"], ref["n"]))

    def test_one_packing_has_no_sd(self):
        p = run(["pack3d", "--lognormal", "1,0.2,1", "--spheres", "200", "--packings", "1", "--json"])
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        self.assertIsNone(j["phi_3d_sd"])
        self.assertEqual(j["phi_3d"], j["packings"][0]["phi"])
        self.assertEqual(j["protocol"]["seed"], 1)  # the default seed
        self.assertEqual(j["components"][0]["spheres"], 200)

    def test_text_output(self):
        p = run(["pack3d"] + QUICK + ["-j", "2"])
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(quick_run(2)[0].stdout)
        lines = p.stdout.decode().splitlines()
        self.assertEqual(len(lines), 3 + 1 + 2 + 1, lines)
        self.assertRegex(lines[0], r"^phi_3D  = 0\.\d+ \+- 0\.\d+  \(mean of 2 packings of 300 spheres, "
                                   r"\+- their sample sd\)$")
        self.assertRegex(lines[1], r"^phi_RP  = 0\.\d+ \+- 0\.\d+  \(N -> infinity limit, from N up to \d+ rods; "
                                   r"f = 0\.7654\)$")
        self.assertRegex(lines[2], r"^RP - 3D = -?0\.\d+ \+- 0\.\d+  \(")
        self.assertEqual(lines[3].split(), ["packing", "seed", "phi", "collisions", "reduced_pressure", "seconds",
                                            "contacts_Z", "rattlers", "q6", "jammed"])
        for k, line in enumerate(lines[4:6]):
            f = line.split()
            pk = j["packings"][k]
            self.assertEqual((int(f[0]), int(f[1]), int(f[3]), int(f[7])),
                             (k + 1, pk["seed"], pk["collisions"], pk["rattlers"]))
            self.assertAlmostEqual(float(f[2]), pk["phi"], delta=1e-15)
            self.assertEqual(f[9], "yes" if pk["jammed"] else "no")
        self.assertTrue(lines[6].startswith("note: phi_RP's +- is the numerical error of the RP limit, not the "
                                            "model's distance from 3-D packings; RP - 3D is that distance"), lines[6])
        # The text rounds phi_3D to the digits its spread supports, and gives phi_RP as rcpack phi does.
        phi_line = run(["phi"] + COMPONENTS).stdout.decode().splitlines()[0]
        self.assertEqual(lines[1].split("  (")[0].split("= ")[1], phi_line.split("  (")[0].split("= ")[1])
        mean, sd = re.match(r"^phi_3D  = (\S+) \+- (\S+) ", lines[0]).groups()
        self.assertAlmostEqual(float(mean), j["phi_3d"], delta=float(sd) / 10)

    def test_the_same_seed_gives_the_same_bytes_on_any_threads(self):
        a, da = quick_run(1)
        b, db = quick_run(2)
        ja, jb = json.loads(a.stdout), json.loads(b.stdout)
        for j in (ja, jb):  # the wall times and the threads are the run's, not the packing's
            j["protocol"].pop("threads")
            for pk in j["packings"]:
                pk.pop("seconds")
            j.pop("config_files")
            j.pop("picture_file")
        self.assertEqual(ja, jb)
        for name in ("c7.xyz", "c8.xyz", "first.png"):
            with open(os.path.join(da, name), "rb") as x, open(os.path.join(db, name), "rb") as y:
                self.assertEqual(x.read(), y.read(), name)

    def test_defaults_in_the_usage_are_the_librarys(self):
        p = run(["pack3d", "--lognormal", "1,0.2,1", "--spheres", "100", "--packings", "1", "--json"])
        proto = json.loads(p.stdout)["protocol"]
        usage = run(["--help"]).stdout.decode()
        self.assertIn("--phi-init X       the random start's phi, in (0, 0.5] (default %g)" % proto["phi_init"], usage)
        self.assertIn("--growth-rate G    growth rate of the diameters, > 0 (default %g)" % proto["growth_rate"],
                      usage)


def read_xyz(name):
    with open(name) as f:
        lines = f.read().splitlines()
    n = int(lines[0])
    comment = lines[1]
    m = re.match(r'^Lattice="(\S+) 0\.0 0\.0 0\.0 (\S+) 0\.0 0\.0 0\.0 (\S+)" '
                 r'Properties=species:S:1:pos:R:3:radius:R:1 pbc="T T T"( .*)$', comment)
    assert m, comment
    a, b, c, rest = m.groups()
    assert a == b == c, comment
    keys = dict(kv.split("=", 1) for kv in rest.split())
    spheres = []
    for line in lines[2:]:
        f = line.split()
        spheres.append((f[0], float(f[1]), float(f[2]), float(f[3]), float(f[4])))
    return n, float(a), keys, spheres, lines


class Files(unittest.TestCase):
    def test_extended_xyz(self):
        p, d = quick_run(2)
        j = json.loads(p.stdout)
        self.assertEqual(j["config_files"], [os.path.join(d, "c7.xyz"), os.path.join(d, "c8.xyz")])
        counts = [c["spheres"] for c in j["components"]]
        for pk, name in zip(j["packings"], j["config_files"]):
            n, L, keys, spheres, lines = read_xyz(name)
            self.assertEqual(n, 300)
            self.assertEqual(len(lines), n + 2)
            self.assertEqual(L, pk["box"])
            self.assertEqual(float(keys["phi"]), pk["phi"])
            self.assertEqual(int(keys["seed"]), pk["seed"])
            self.assertEqual(float(keys["reduced_pressure"]), pk["reduced_pressure"])
            self.assertEqual(float(keys["growth_rate"]), j["protocol"]["growth_rate"])
            self.assertEqual(float(keys["phi_init"]), j["protocol"]["phi_init"])
            self.assertEqual(keys["jammed"], "T" if pk["jammed"] else "F")
            for s, x, y, z, r in spheres:
                for v in (x, y, z):
                    self.assertTrue(0.0 <= v < L, (x, y, z, L))
                self.assertGreater(r, 0)
            # Component by component, each largest first; the species are the components.
            radii = [s[4] for s in spheres]
            self.assertEqual(keys["species"], "component")
            self.assertEqual(j["species"], "component")
            self.assertEqual([s[0] for s in spheres], ["C1"] * counts[0] + ["C2"] * counts[1])
            first = radii[:counts[0]]
            self.assertEqual(first, sorted(first, reverse=True))
            # The mono spheres (D = 2 against a lognormal of d43 1, sigma 0.2): one radius, the largest.
            self.assertEqual(len(set(radii[counts[0]:])), 1)
            self.assertGreater(radii[counts[0]], max(first))
            # phi from the file.
            phi = math.fsum(4.0 / 3.0 * math.pi * r ** 3 for r in radii) / L ** 3
            self.assertAlmostEqual(phi, pk["phi"], delta=1e-12 * pk["phi"])
            # No pair overlaps by more than 1e-12 of its contact distance (minimum image).
            worst = -1.0
            for i in range(n):
                _, xi, yi, zi, ri = spheres[i]
                for k in range(i + 1, n):
                    _, xk, yk, zk, rk = spheres[k]
                    dx, dy, dz = xi - xk, yi - yk, zi - zk
                    dx -= L * round(dx / L)
                    dy -= L * round(dy / L)
                    dz -= L * round(dz / L)
                    sigma = ri + rk
                    overlap = (sigma - math.sqrt(dx * dx + dy * dy + dz * dz)) / sigma
                    worst = max(worst, overlap)
            self.assertLess(worst, 1e-12, name)
            self.assertGreater(worst, -1e-6, name)  # jammed: some pair is in contact

    def test_png(self):
        p, d = quick_run(2)
        with open(os.path.join(d, "first.png"), "rb") as f:
            data = f.read()
        self.assertEqual(data[:8], b"\x89PNG\r\n\x1a\n")
        pos, chunks = 8, []
        while pos < len(data):
            (length,) = struct.unpack(">I", data[pos:pos + 4])
            kind = data[pos + 4:pos + 8]
            body = data[pos + 8:pos + 8 + length]
            (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
            self.assertEqual(crc, zlib.crc32(kind + body) & 0xFFFFFFFF, kind)
            chunks.append((kind, body))
            pos += 12 + length
        self.assertEqual(pos, len(data))
        self.assertEqual([k for k, _ in chunks][0], b"IHDR")
        self.assertEqual([k for k, _ in chunks][-1], b"IEND")
        w, h, depth, colour, comp, filt, interlace = struct.unpack(">IIBBBBB", chunks[0][1])
        self.assertEqual((w, h, depth, colour, comp, filt, interlace), (800, 800, 8, 2, 0, 0, 0))
        raw = zlib.decompress(b"".join(b for k, b in chunks if k == b"IDAT"))  # checks the Adler-32 too
        row = 1 + 3 * w
        self.assertEqual(len(raw), row * h)
        pixels = set()
        coloured = 0
        for y in range(0, h, 4):
            self.assertEqual(raw[y * row], 0)  # filter type none
            for x in range(0, w, 4):
                px = raw[y * row + 1 + 3 * x:y * row + 4 + 3 * x]
                pixels.add(px)
                coloured += len(set(px)) > 1  # not white, not the grey of the box
        self.assertGreater(coloured, 0.5 * (h // 4) * (w // 4))  # spheres fill the box
        self.assertGreater(len(pixels), 100)  # shaded, in several colours


# (arguments after "pack3d", a text the one-line message must contain)
BAD = [
    ([], "pack3d: no component"),
    (["--mono", "1,1", "--spheres", "1"], "--spheres '1'"),
    (["--mono", "1,1", "--spheres", "0"], "--spheres '0'"),
    (["--mono", "1,1", "--spheres", "2.5"], "--spheres '2.5'"),
    (["--mono", "1,1", "--spheres", "nan"], "--spheres 'nan'"),
    (["--mono", "1,1", "--spheres", "3e9"], "--spheres '3e9'"),
    (["--mono", "1,1", "--packings", "0"], "--packings '0'"),
    (["--mono", "1,1", "--packings", "-1"], "--packings '-1'"),
    (["--mono", "1,1", "--seed", "-1"], "--seed '-1'"),
    (["--mono", "1,1", "--seed", "18446744073709551616"], "--seed '18446744073709551616'"),
    (["--mono", "1,1", "--seed", "18446744073709551615", "--packings", "2"], "would pass 2^64 - 1"),
    (["--mono", "1,1", "--phi-init", "0"], "--phi-init '0': must be in (0, 0.5]"),
    (["--mono", "1,1", "--phi-init", "0.51"], "--phi-init '0.51': must be in (0, 0.5]"),
    (["--mono", "1,1", "--phi-init", "nan"], "--phi-init 'nan'"),
    (["--mono", "1,1", "--growth-rate", "0"], "--growth-rate '0': must be > 0"),
    (["--mono", "1,1", "--growth-rate", "-1"], "--growth-rate '-1': must be > 0"),
    (["--mono", "1,1", "--growth-rate", "nan"], "--growth-rate 'nan'"),
    (["--mono", "1,1", "-j", "0"], "-j '0'"),
    (["--mono", "1,1", "-j", "x"], "-j 'x'"),
    (["--mono", "1,1", "--config", "c.xyz"], "--config 'c.xyz': with --packings 3 the name must hold {seed}"),
    (["--mono", "1,1", "--packings", "2", "--config", "c.xyz"], "must hold {seed}"),
    (["--mono", "1,1", "--config", ""], "--config: empty file name"),
    (["--mono", "1,1", "--packings", "1", "--config", "/nonexistent-dir/c.xyz"], "--config '/nonexistent-dir/c.xyz'"),
    (["--mono", "1,1", "--picture", "/nonexistent-dir/p.png"], "--picture '/nonexistent-dir/p.png'"),
    (["--mono", "1,1", "--packings", "1", "--config", "same", "--picture", "same"], "name the same file"),
    (["--mono", "1,1", "-n", "100"], "-n is not an option of 'pack3d'"),
    (["--mono", "1,1", "--tol", "1e-3"], "--tol is not an option of 'pack3d'"),
    # what rcpack phi refuses
    (["--lognormal", "1,0.5"], "--lognormal '1,0.5'"),
    (["--lognormal", "1,7,1"], "--lognormal '1,7,1'"),
    (["--mono", "1,0"], "every VOLUME is 0"),
    (["--psd", "/nonexistent-dir/x.csv"], "--psd '/nonexistent-dir/x.csv'"),
    (["--psd", "x.csv", "--psd-unit", "mm"], "--psd-unit applies to the --psd files after it"),
    # rcp_spheres' refusals: the N that would hold the distribution
    (["--mono", "1,1", "--spheres", "5"], "--spheres 5: too few spheres for this distribution"),
    (["--mono", "1,0.99", "--mono", "10,0.01", "--spheres", "100"], "give every component a sphere and a box"),
]


class BadArguments(unittest.TestCase):
    def setUp(self):
        self.dir = path("bad")
        shutil.rmtree(self.dir, ignore_errors=True)
        os.makedirs(self.dir)

    def test_each_bad_invocation(self):
        for args, part in BAD:
            p = run(["pack3d"] + args, cwd=self.dir)
            err = p.stderr.decode()
            self.assertEqual(p.returncode, 2, (args, err))
            self.assertEqual(p.stdout, b"", args)
            self.assertEqual(err.count("\n"), 1, (args, err))
            self.assertTrue(err.startswith("rcpack: "), (args, err))
            self.assertIn(part, err, args)
        self.assertEqual(sorted(os.listdir(self.dir)), [])  # no file left, no temporary

    def test_n_min_is_enough(self):
        """The N the refusal names holds the distribution."""
        comps = ["--mono", "1,0.99", "--mono", "10,0.01"]
        err = run(["pack3d"] + comps + ["--spheres", "100"]).stderr.decode()
        n_min = int(re.search(r": (\d+) give every component a sphere", err).group(1))
        self.assertGreater(n_min, 100)
        p = run(["pack3d"] + comps + ["--spheres", str(n_min - 1), "--packings", "1"])
        self.assertEqual(p.returncode, 2, p.stderr)

    def test_seed_placeholder(self):
        """{seed} is needed for several packings, and replaced by each seed."""
        p = run(["pack3d", "--lognormal", "1,0.2,1", "--spheres", "100", "--packings", "2", "--seed", "41", "--config",
                 os.path.join(self.dir, "s{seed}/x.xyz")])
        self.assertEqual(p.returncode, 2)  # the directory s41 does not exist
        self.assertIn("s41/x.xyz", p.stderr.decode())
        p = run(["pack3d", "--lognormal", "1,0.2,1", "--spheres", "100", "--packings", "2", "--seed", "41", "--config",
                 os.path.join(self.dir, "seed{seed}-{seed}.xyz")])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(sorted(os.listdir(self.dir)), ["seed41-41.xyz", "seed42-42.xyz"])
        for name in os.listdir(self.dir):
            os.unlink(os.path.join(self.dir, name))
        # One packing: any name.
        p = run(["pack3d", "--lognormal", "1,0.2,1", "--spheres", "100", "--packings", "1", "--config", os.path.join(self.dir, "one.xyz")])
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(read_xyz(os.path.join(self.dir, "one.xyz"))[0], 100)
        os.unlink(os.path.join(self.dir, "one.xyz"))


class Progress(unittest.TestCase):
    def test_progress_line_on_a_terminal(self):
        script = shutil.which("script")
        self.assertIsNotNone(script, "script(1) (package bsdutils) is needed to give stderr a terminal")
        # About 3 s on the project's 2-core machine: one packing of 600 spheres.
        long_run = COMPONENTS + ["--spheres", "600", "--packings", "1", "--seed", "7", "-j", "1"]
        t0 = time.monotonic()
        p = subprocess.run([script, "-qec", " ".join([EXE, "pack3d"] + long_run), "/dev/null"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
        elapsed = time.monotonic() - t0
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertGreater(elapsed, 1.3, "the run is too short to show progress: raise --spheres in this test")
        tty = p.stdout.decode(errors="replace")  # script merges the terminal's stdout and stderr
        self.assertRegex(tty, r"\rrcpack: packing 1 of 1 \(seed 7\) (growing to phi_init|compressing): "
                              r"\d+ collisions, phi 0\.\d{5}, reduced pressure \S+ \.\.\. \d+\.\d s")
        self.assertIn("rcpack: done in ", tty)
        self.assertIn("phi_3D  = ", tty)
        # Not a terminal: no progress line.
        q = run(["pack3d"] + long_run)
        self.assertEqual(q.returncode, 0, q.stderr)
        self.assertNotIn(b"packing 1 of 1", q.stderr)


class Batch(unittest.TestCase):
    JOB = {"id": "p3", "task": "pack3d", "components": [
        {"kind": "lognormal", "d43": 1, "sigma": 0.2, "volume": 0.5}, {"kind": "mono", "d": 2, "volume": 0.5}],
        "spheres": 300, "packings": 2, "seed": 7}

    def test_row_is_rcpack_pack3d(self):
        jobs = path("jobs.jsonl")
        with open(jobs, "w") as f:
            f.write(json.dumps(self.JOB) + "\n")
            f.write(json.dumps({"id": "phi", "components": self.JOB["components"]}) + "\n")
        p = run(["batch", jobs, "--output-format", "jsonl", "-j", "2"])
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = [json.loads(l) for l in p.stdout.decode().splitlines()[1:]]
        ref = json.loads(quick_run(1)[0].stdout)
        row = rows[0]
        self.assertEqual((row["id"], row["status"], row["mode"]), ("p3", "ok", "pack3d"))
        self.assertEqual((row["phi"], row["err"], row["n_used"]), (ref["phi_rp"], ref["phi_rp_err"], ref["phi_rp_n"]))
        self.assertEqual((row["phi_3d"], row["phi_3d_sd"], row["spheres"]), (ref["phi_3d"], ref["phi_3d_sd"], 300))
        self.assertEqual([(k["seed"], k["phi"], k["jammed"]) for k in row["packings"]],
                         [(k["seed"], k["phi"], k["jammed"]) for k in ref["packings"]])
        # The same warnings, in a job's words ("spheres" for --spheres).
        self.assertEqual(row["warnings"], [w.replace("--spheres", '"spheres"') for w in ref["warnings"]])
        self.assertEqual(len(row["warnings"]), 1)  # finite size: D = 2 in a box of 6.7 at phi 0.74
        self.assertNotIn("phi_3d", rows[1])  # a phi job's row as before
        # CSV: the same numbers in the three last columns.
        q = run(["batch", jobs, "-j", "1"])
        self.assertEqual(q.returncode, 0, q.stderr)
        import csv
        import io
        lines = q.stdout.decode().splitlines(True)
        table = list(csv.DictReader(io.StringIO("".join(lines[1:]))))
        self.assertEqual(float(table[0]["phi_3d"]), ref["phi_3d"])
        self.assertEqual(float(table[0]["phi_3d_sd"]), ref["phi_3d_sd"])
        self.assertEqual([float(x) for x in table[0]["phi_3d_packings"].split(";")],
                         [k["phi"] for k in ref["packings"]])
        self.assertEqual(float(table[0]["phi"]), ref["phi_rp"])
        self.assertEqual(table[1]["phi_3d"], "")

    def test_bad_fields(self):
        comps = [{"kind": "mono", "d": 1, "volume": 1}]
        cases = [
            ({"task": "pack3d", "spheres": 1}, '"spheres" must be a whole number from 2'),
            ({"task": "pack3d", "packings": 0}, '"packings" must be a whole number from 1'),
            ({"task": "pack3d", "seed": -1}, '"seed" must be a whole number from 0'),
            ({"task": "pack3d", "phi_init": 0.6}, '"phi_init" must be in (0, 0.5]'),
            ({"task": "pack3d", "growth_rate": 0}, '"growth_rate" must be > 0'),
            ({"task": "pack3d", "n": 1000}, 'a pack3d job takes no "n"'),
            ({"task": "pack3d", "tol": 1e-3}, 'a pack3d job takes no "tol"'),
            ({"spheres": 100}, '"spheres": only a pack3d job'),
            ({"task": "pack3d", "spheres": 5}, '"spheres" 5: too few spheres for this distribution'),
            ({"task": "pack3d3"}, '"task" must be "phi" (the default), "optimize" or "pack3d"'),
        ]
        jobs = path("bad.jsonl")
        with open(jobs, "w") as f:
            for i, (fields, _) in enumerate(cases):
                f.write(json.dumps(dict({"id": "b%d" % i, "components": comps}, **fields)) + "\n")
        p = run(["batch", jobs, "--output-format", "jsonl"])
        self.assertEqual(p.returncode, 1, p.stderr)
        rows = [json.loads(l) for l in p.stdout.decode().splitlines()[1:]]
        self.assertEqual(len(rows), len(cases))
        for row, (fields, part) in zip(rows, cases):
            self.assertEqual(row["status"], "bad_job", row)
            self.assertIn(part, row["message"], row)


if __name__ == "__main__":
    EXE = os.path.abspath(sys.argv.pop(1))
    WORK = os.path.abspath(sys.argv.pop(1))
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    os.chdir(WORK)
    unittest.main(verbosity=2)
