#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Tests of capi/fortran/gen_fortran.py beyond today's rcpack.h.

  - a synthetic header with every declaration kind the generator supports:
    the generated module is compiled with gfortran against a C
    implementation and a Fortran program checks every value crossing;
  - declarations it cannot translate stop it with an error; fixed-size
    array fields of a struct become arrays of the bind(C) type;
  - on rcpack.h, the array/scalar decisions for each pointer parameter,
    and every struct's size and field offsets in the generated module equal
    to the C compiler's (sizeof, offsetof against c_sizeof, c_loc).

Usage: test_gen_fortran.py WORKDIR   (python3 stdlib; needs gcc and gfortran)
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "capi", "fortran"))
import gen_fortran as gen  # noqa: E402

WORKDIR = None


def run(cmd, cwd):
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        raise AssertionError("%s failed (%d):\n%s" % (" ".join(cmd), p.returncode, p.stdout))
    return p.stdout


class Synthetic(unittest.TestCase):
    def test_every_declaration_kind_compiles_and_passes_values(self):
        for tool in ("gcc", "gfortran"):
            self.assertIsNotNone(shutil.which(tool), tool + " is required (apt-get install gfortran)")
        d = tempfile.mkdtemp(dir=WORKDIR)
        header = os.path.join(HERE, "fortran", "synthetic.h")
        run([sys.executable, os.path.join(ROOT, "capi", "fortran", "gen_fortran.py"), "--header", header,
             "--output", os.path.join(d, "synthetic.f90"), "--module", "synthetic"], d)
        run(["gcc", "-std=c99", "-Wall", "-Werror", "-c", os.path.join(HERE, "fortran", "synthetic.c"),
             "-I", os.path.join(HERE, "fortran"), "-o", "synthetic_c.o"], d)
        run(["gfortran", "-std=f2008", "-Wall", "-Wextra", "-pedantic", "-Werror", "-c", "synthetic.f90"], d)
        run(["gfortran", "-std=f2008", "-Wall", "-Wextra", "-Werror", "-Wno-compare-reals",
             os.path.join(HERE, "fortran", "test_synthetic.f90"), "synthetic.o", "synthetic_c.o",
             "-o", "test_synthetic"], d)
        out = run([os.path.join(d, "test_synthetic")], d)
        self.assertIn("synthetic: all checks passed", out)


def parse(text):
    return gen.parse_header("#include <stdint.h>\n" + text)


class Rejects(unittest.TestCase):
    BAD = {
        "float parameter": "int f(float x);",
        "struct by value": "typedef struct s s;\nint f(s x);",
        "unknown type": "int f(size_t n);",
        "function pointer": "int f(int (*cb)(int));",
        "unnamed parameter": "int f(double);",
        "non-const char *": "int f(char *buf);",
        "pointer to pointer to double": "int f(double **p);",
        "function-like macro": "#define SQ(x) ((x) * (x))",
        "unknown macro in a value": "#define A (B + 1)",
        "names equal in Fortran": "int rcp_a(void);\nint RCP_A(void);",
        "parameters equal in Fortran": "int f(int n, int N);",
        "unsupported return type": "float f(void);",
        "#elif": "#if defined(X)\n#elif defined(Y)\n#endif",
        "struct definition": "struct s { int a; };",
        "float pointer field": "typedef struct s { float *p; } s;",
        "pointer to pointer field": "typedef struct s { const char **p; } s;",
        "struct pointer field": "typedef struct t t;\ntypedef struct s { t *p; } s;",
        "float array field": "typedef struct s { float a[3]; } s;",
        "char field without a size": "typedef struct s { char c; } s;",
        "array of an unknown size": "typedef struct s { int a[N]; } s;",
        "array of no elements": "typedef struct s { int a[0]; } s;",
        "array of a macro's no elements": "#define N 0\ntypedef struct s { double a[N]; } s;",
        "array of a floating size": "#define N 2.5\ntypedef struct s { int a[N]; } s;",
        "two-dimensional array field": "typedef struct s { int a[2][3]; } s;",
        "callback field with a float": "typedef struct s { int (*cb)(float x); } s;",
        "callback field without a name": "typedef struct s { int (*cb)(void *); } s;",
        "callback field returning a pointer": "typedef struct s { double *(*cb)(void *u); } s;",
        "uint64_t array field": "typedef struct s { uint64_t a[2]; } s;",
        "uint64_t parameter": "int f(uint64_t seed);",
        "comment left open in a #define": "#define A 1 /* open",
    }

    def test_untranslatable_declarations_are_errors(self):
        for what, text in self.BAD.items():
            with self.subTest(what):
                with self.assertRaises(gen.HeaderError):
                    gen.generate(parse(text), "t.h")

    def test_array_fields(self):
        h = parse("#define N 4\ntypedef struct s { int a[8]; int64_t b[2]; double c[N]; char d[N]; int e; } s;")
        self.assertEqual(h.structs[0][1], [("integer(c_int)", "a", "8"), ("integer(c_int64_t)", "b", "2"),
                                           ("real(c_double)", "c", "N"), ("character(kind=c_char)", "d", "N"),
                                           ("integer(c_int)", "e", None)])
        text = gen.generate(h, "t.h")
        for line in ("integer(c_int) :: a(8)", "integer(c_int64_t) :: b(2)", "real(c_double) :: c(N)",
                     "character(kind=c_char) :: d(N)", "integer(c_int) :: e\n"):
            self.assertIn("    " + line, text)

    def test_uint64_and_callback_fields(self):
        h = parse("typedef struct p { int64_t a; } p;\n"
                  "typedef struct s { uint64_t seed; int (*cb)(void *user, const p *q); void *user; } s;")
        self.assertEqual(h.structs[1][1], [("integer(c_int64_t)", "seed", None), ("type(c_funptr)", "cb", None),
                                           ("type(c_ptr)", "user", None)])
        self.assertEqual(h.field_c_types["s"], {"seed": "uint64_t", "cb": "int (*)(void *user, const p *q)",
                                                "user": "void *"})
        text = gen.generate(h, "t.h")
        self.assertIn("    integer(c_int64_t) :: seed               ! uint64_t in C: values >= 2**63 read as "
                      "negative\n", text)
        self.assertIn("    type(c_funptr) :: cb ", text)
        # The callback's abstract interface, named <struct>_<field>.
        self.assertIn("  abstract interface\n    function s_cb(user, q) bind(C) result(res)\n"
                      "      import :: c_int, c_ptr, p\n      implicit none\n      type(c_ptr), value :: user\n"
                      "      type(p), intent(in) :: q\n      integer(c_int) :: res\n    end function s_cb\n"
                      "  end interface\n", text)

    def test_define_with_a_comment_over_two_lines(self):
        h = parse("#define A 2  /* a comment\n                 over two lines */\n#define B (A + 1)\nint f(void);")
        self.assertEqual([(c.name, c.value) for c in h.constants], [("A", 2), ("B", 3)])
        self.assertEqual([f.name for f in h.functions], ["f"])

    def test_cplusplus_block_is_skipped(self):
        h = parse('#ifdef __cplusplus\nextern "C" {\n#endif\nint f(int k);\n#ifdef __cplusplus\n}\n#endif\n')
        self.assertEqual([f.name for f in h.functions], ["f"])


class RcpackHeader(unittest.TestCase):
    def setUp(self):
        with open(os.path.join(ROOT, "include", "rcpack.h"), encoding="utf-8") as fh:
            self.h = gen.parse_header(fh.read())
        self.fns = {f.name: f for f in self.h.functions}
        gen.STRUCTS.clear()  # as generate() sets it: the header's struct names
        gen.STRUCTS.update(name for name, _, _ in self.h.structs)

    def decl(self, fn, param):
        f = self.fns[fn]
        p = next(p for p in f.params if p.name == param)
        return gen.fortran_param(f, p, self.h.handles)[0]

    def test_pointer_parameters(self):
        self.assertEqual(self.decl("rcp_dist_create", "out"), "type(c_ptr), intent(out) :: out")
        self.assertEqual(self.decl("rcp_phi", "d"), "type(c_ptr), value :: d")
        self.assertEqual(self.decl("rcp_pack", "rods"), "real(c_double), intent(in) :: rods(*)")
        self.assertEqual(self.decl("rcp_pack", "phi"), "real(c_double), intent(inout) :: phi")
        self.assertEqual(self.decl("rcp_pack", "n"), "integer(c_int64_t), value :: n")
        self.assertEqual(self.decl("rcp_rods", "rods"), "real(c_double), intent(inout) :: rods(*)")
        self.assertEqual(self.decl("rcp_version", "major"), "integer(c_int), intent(inout) :: major")
        # rcp_psd_columns: columns an array (ARRAY_PARAMS), count one value, opt a const struct.
        for fn in ("rcp_psd_columns", "rcp_psd_file_columns"):
            self.assertEqual(self.decl(fn, "columns"), "integer(c_int), intent(inout) :: columns(*)")
            self.assertEqual(self.decl(fn, "count"), "integer(c_int), intent(inout) :: count")
            self.assertEqual(self.decl(fn, "opt"), "type(rcp_psd_options), intent(in) :: opt")

    def test_pack3d_parameters(self):
        # Section 7: arrays (ARRAY_PARAMS), a struct array, optional pointers.
        self.assertEqual(self.decl("rcp_spheres", "diameters"), "real(c_double), intent(inout) :: diameters(*)")
        self.assertEqual(self.decl("rcp_spheres", "counts"), "integer(c_int64_t), intent(inout) :: counts(*)")
        self.assertEqual(self.decl("rcp_spheres", "n_min"), "integer(c_int64_t), intent(inout) :: n_min")
        self.assertEqual(self.decl("rcp_pack3d_many", "results"),
                         "type(rcp_pack3d_result), intent(inout) :: results(*)")
        self.assertEqual(self.decl("rcp_pack3d", "r"), "type(rcp_pack3d_result), intent(inout) :: r")
        self.assertEqual(self.decl("rcp_pack3d_defaults", "o"), "type(rcp_pack3d_options), intent(inout) :: o")
        optional = {f: [p.name for p in gen.optional_params(self.fns[f], self.h.handles)]
                    for f in ("rcp_spheres", "rcp_pack3d", "rcp_pack3d_many", "rcp_pack3d_defaults")}
        self.assertEqual(optional, {"rcp_spheres": ["diameters", "counts", "warnings", "n_min"],
                                    "rcp_pack3d": ["o", "positions", "radii"],
                                    "rcp_pack3d_many": ["positions", "radii"], "rcp_pack3d_defaults": []})
        fields = {name: f for name, f, _ in self.h.structs}
        self.assertIn(("type(c_funptr)", "progress", None), fields["rcp_pack3d_options"])
        self.assertIn(("integer(c_int64_t)", "seed", None), fields["rcp_pack3d_result"])
        self.assertEqual([cb.name for cb in self.h.callbacks], ["rcp_pack3d_options_progress"])

    def test_struct_layouts_equal_the_c_compilers(self):
        for tool in ("gcc", "gfortran"):
            self.assertIsNotNone(shutil.which(tool), tool + " is required (apt-get install gfortran)")
        d = tempfile.mkdtemp(dir=WORKDIR)
        run([sys.executable, os.path.join(ROOT, "capi", "fortran", "gen_fortran.py"), "--output",
             os.path.join(d, "rcpack.f90")], d)
        c = ["#include <stddef.h>", "#include <stdio.h>", "#include \"rcpack.h\"", "int main(void) {"]
        f = ["program layout", "  use, intrinsic :: iso_c_binding", "  use rcpack", "  implicit none"]
        body = []
        for k, (name, fields, _) in enumerate(self.h.structs):
            f.append("  type(%s), target :: v%d" % (name, k))
            c.append('    printf("%s %%zu\\n", sizeof(%s));' % (name, name))
            body.append("  print '(a, 1x, i0)', '%s', c_sizeof(v%d)" % (name, k))
            for _, field, dim in fields:
                c.append('    printf("%s.%s %%zu\\n", offsetof(%s, %s));' % (name, field, name, field))
                body.append("  print '(a, 1x, i0)', '%s.%s', at(c_loc(v%d%%%s%s)) - at(c_loc(v%d))"
                            % (name, field, k, field, "(1)" if dim else "", k))
        c += ["    return 0;", "}"]
        f += body + ["contains", "  integer(c_intptr_t) function at(p)", "    type(c_ptr), intent(in) :: p",
                     "    at = transfer(p, 0_c_intptr_t)", "  end function at", "end program layout"]
        with open(os.path.join(d, "layout.c"), "w") as fh:
            fh.write("\n".join(c) + "\n")
        with open(os.path.join(d, "layout.f90"), "w") as fh:
            fh.write("\n".join(f) + "\n")
        run(["gcc", "-std=c99", "-Wall", "-Werror", "-I", os.path.join(ROOT, "include"), "layout.c", "-o",
             "layout_c"], d)
        # The program calls nothing of the library: the module's procedures
        # (which do) are dropped by the linker.
        run(["gfortran", "-std=f2008", "-Wall", "-Werror", "-ffunction-sections", "rcpack.f90", "layout.f90",
             "-Wl,--gc-sections", "-o", "layout_f"], d)
        want = run([os.path.join(d, "layout_c")], d).split("\n")
        got = run([os.path.join(d, "layout_f")], d).split("\n")
        self.assertEqual([" ".join(line.split()) for line in got], want)
        self.assertIn("rcp_pack3d_options 104", want)
        self.assertIn("rcp_pack3d_options.progress 88", want)

    def test_struct_pointer_field(self):
        fields = {name: f for name, f, _ in self.h.structs}
        self.assertIn(("type(c_ptr)", "column_name", None), fields["rcp_psd_options"])
        self.assertIn(("character(kind=c_char)", "value_name", "RCPACK_PSD_NAME_SIZE"), fields["rcp_psd_info"])

    def test_struct_array_field(self):
        fields = {name: f for name, f, _ in self.h.structs}
        self.assertEqual(fields["rcp_psd_info"][-5:], [
            ("integer(c_int)", "decide_by", None), ("integer(c_int)", "message_base", None),
            ("integer(c_int)", "decide_values", "8"), ("integer(c_int)", "n_decide_values", None),
            ("integer(c_int)", "reserved2", None)])

    def test_constants(self):
        c = {k.name: k for k in self.h.constants}
        self.assertEqual((c["RCPACK_MAX_RODS"].value, c["RCPACK_MAX_RODS"].kind), (2**40, "c_int64_t"))
        self.assertEqual((c["RCPACK_GAP_FRACTION"].value, c["RCPACK_GAP_FRACTION"].kind), (0.7654, "c_double"))
        self.assertEqual(c["RCP_SUCCESS"].value, 0)
        self.assertTrue(all(c[k].value < 0 for k in c if k.startswith("RCP_E")))


if __name__ == "__main__":
    WORKDIR = sys.argv.pop(1) if len(sys.argv) > 1 else tempfile.mkdtemp()
    os.makedirs(WORKDIR, exist_ok=True)
    unittest.main(verbosity=2)
