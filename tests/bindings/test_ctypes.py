#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest julia_abi_via_ctypes: the Julia bindings' path - dlopen the library
by path, no header - exercised with Python's ctypes (Julia is not installable
on the project's machines).

The ccall signatures and constants are read from capi/julia/RCPack.jl and
  1. checked against include/rcpack.h (every function wrapped, each argument
     and result type the Julia equivalent of the C type, every constant equal);
  2. turned into ctypes prototypes, with which the library is called and real
     values are checked; the Julia structs (rcp_psd_info, rcp_psd_options)
     become ctypes structures laid out from their Julia fields, so that their
     sizes are checked against RCPACK_PSD_*_SIZE_* and the calls pass what
     RCPack.jl passes (tests/data/psd/two_samples.csv for the value column);
     the 3-D packing structs likewise, with one small packing through them.

Usage: test_ctypes.py LIBRARY   (python3 stdlib only)
"""
import ctypes
import math
import os
import re
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
JULIA = os.path.join(ROOT, "capi", "julia", "RCPack.jl")
HEADER = os.path.join(ROOT, "include", "rcpack.h")
sys.path.insert(0, os.path.join(ROOT, "capi", "fortran"))
import gen_fortran  # noqa: E402  (its header parser)

LIBRARY = None
INFO_SIZE_DEFAULT = OPTIONS_SIZE_DEFAULT = None  # set by read_julia()
PSD_DATA = os.path.join(ROOT, "tests", "data", "psd")

# Julia type -> ctypes type.
CTYPES = {
    "Cint": ctypes.c_int, "Int64": ctypes.c_int64, "Cdouble": ctypes.c_double, "Cvoid": None,
    "Ptr{Cvoid}": ctypes.c_void_p, "Ref{Ptr{Cvoid}}": ctypes.POINTER(ctypes.c_void_p),
    "Ptr{Ptr{Cvoid}}": ctypes.POINTER(ctypes.c_void_p),
    "Ptr{Cdouble}": ctypes.POINTER(ctypes.c_double), "Ref{Cdouble}": ctypes.POINTER(ctypes.c_double),
    "Ptr{Cint}": ctypes.POINTER(ctypes.c_int), "Ref{Cint}": ctypes.POINTER(ctypes.c_int),
    "Ptr{Int64}": ctypes.POINTER(ctypes.c_int64), "Ref{Int64}": ctypes.POINTER(ctypes.c_int64),
    "Cstring": ctypes.c_char_p, "Ptr{UInt8}": ctypes.c_char_p,
}


# Julia field type -> ctypes type, for the structs of RCPack.jl.
FIELD_CTYPES = {"Int64": ctypes.c_int64, "UInt64": ctypes.c_uint64, "Cint": ctypes.c_int, "Cdouble": ctypes.c_double,
                "Ptr{UInt8}": ctypes.c_char_p, "Cstring": ctypes.c_char_p, "Ptr{Cvoid}": ctypes.c_void_p}


def ctypes_struct(name, fields):
    """A ctypes.Structure laid out from a Julia struct's fields (as Julia lays
    out an isbits struct: the C rules), so that the calls below pass what
    RCPack.jl would pass."""
    out = []
    for field, jtype in fields:
        m = re.match(r"^NTuple\{(\d+),(\w+)\}$", jtype)
        if m:  # char[N] (UInt8: bytes) or a fixed-size array of another field type
            element = ctypes.c_char if m.group(2) == "UInt8" else FIELD_CTYPES[m.group(2)]
            out.append((field, element * int(m.group(1))))
        else:
            out.append((field, FIELD_CTYPES[jtype]))
    return type(name, (ctypes.Structure,), {"_fields_": out})
# Julia spelling of each header field type of a struct.
FIELD_TYPES = {"int": "Cint", "int64_t": "Int64", "double": "Cdouble"}
SCALARS = {"int": "Cint", "int64_t": "Int64", "double": "Cdouble"}
KIND = {"Cint": "c_int", "Int64": "c_int64_t", "Cdouble": "c_double"}


def julia_types_for(ctype, handles, is_result):
    """The Julia spellings acceptable for a C type of rcpack.h."""
    if ctype.pointers == 0:
        if ctype.base == "void":
            return {"Cvoid"}
        return {SCALARS[ctype.base]}
    if ctype.pointers == 1 and ctype.base == "char" and ctype.const:
        return {"Cstring"} if is_result else {"Cstring", "Ptr{UInt8}"}
    if ctype.pointers == 1 and ctype.base in STRUCT_NAMES:
        return {"Ref{%s}" % ctype.base, "Ptr{%s}" % ctype.base}
    if ctype.pointers == 1 and (ctype.base in handles or ctype.base == "void"):
        return {"Ptr{Cvoid}"}
    if ctype.pointers == 2 and ctype.base in handles:
        return {"Ref{Ptr{Cvoid}}", "Ptr{Ptr{Cvoid}}"}
    if ctype.pointers == 1 and ctype.base in SCALARS:
        j = SCALARS[ctype.base]
        return {"Ptr{%s}" % j, "Ref{%s}" % j}
    raise AssertionError("no Julia mapping for C type '%s'" % ctype)


STRUCT_NAMES = set()


def read_julia_structs(text):
    """{name: [(field, Julia type)]} of the `mutable struct` blocks."""
    out = {}
    for m in re.finditer(r"^(?:mutable )?struct (\w+)\n(.*?)^end", text, re.M | re.S):
        fields = re.findall(r"^\s+(\w+)::([\w{},]+)\s*$", m.group(2), re.M)
        out[m.group(1)] = fields
    return out


def read_julia():
    with open(JULIA, encoding="utf-8") as fh:
        text = fh.read()
    for name, fields in read_julia_structs(text).items():
        if name.startswith("rcp_"):
            CTYPES["Ref{%s}" % name] = CTYPES["Ptr{%s}" % name] = ctypes.POINTER(ctypes_struct(name, fields))
    calls = {}
    for m in re.finditer(r"ccall\(\(:(\w+),\s*librcpack\),\s*([\w{}]+),\s*\(([^()]*)\)", text):
        name, ret = m.group(1), m.group(2)
        args = tuple(a.strip() for a in m.group(3).split(",") if a.strip())
        sig = (ret, args)
        if name in calls and calls[name] != sig:
            raise AssertionError("%s: two different ccall signatures in RCPack.jl" % name)
        calls[name] = sig
    # The struct sizes RCPack.jl passes (constant names, checked in test_struct_layouts).
    global INFO_SIZE_DEFAULT, OPTIONS_SIZE_DEFAULT
    m = re.search(r"^rcp_psd_info\(\) = rcp_psd_info\(Int64\((\w+)\)", text, re.M)
    INFO_SIZE_DEFAULT = m.group(1) if m else None
    m = re.search(r"rcp_psd_options\(Int64\((\w+)\)", text)
    OPTIONS_SIZE_DEFAULT = m.group(1) if m else None
    consts = {}
    for m in re.finditer(r"^const (\w+) = (Cint|Int64|Cdouble)\(([^)]*)\)", text, re.M):
        consts[m.group(1)] = (m.group(2), float(m.group(3)) if m.group(2) == "Cdouble" else int(m.group(3)))
    return calls, consts


class JuliaMatchesHeader(unittest.TestCase):
    def setUp(self):
        with open(HEADER, encoding="utf-8") as fh:
            self.h = gen_fortran.parse_header(fh.read())
        STRUCT_NAMES.update(name for name, _, _ in self.h.structs)
        self.calls, self.consts = read_julia()

    def test_every_function_wrapped_with_the_header_types(self):
        for f in self.h.functions:
            with self.subTest(f.name):
                self.assertIn(f.name, self.calls, "RCPack.jl has no ccall of " + f.name)
                ret, args = self.calls[f.name]
                self.assertIn(ret, julia_types_for(f.ret, self.h.handles, True), f.name + " result")
                self.assertEqual(len(args), len(f.params), f.name + " argument count")
                for a, p in zip(args, f.params):
                    self.assertIn(a, julia_types_for(p.ctype, self.h.handles, False),
                                  "%s: argument %s (%s)" % (f.name, p.name, p.ctype))
        extra = set(self.calls) - {f.name for f in self.h.functions}
        self.assertFalse(extra, "RCPack.jl calls functions not in rcpack.h")

    def test_structs_field_for_field(self):
        with open(JULIA, encoding="utf-8") as fh:
            structs = read_julia_structs(fh.read())
        for name, fields, _ in self.h.structs:
            with self.subTest(name):
                self.assertIn(name, structs, "RCPack.jl lacks struct " + name)
                want = []
                c_types = self.h.field_c_types[name]
                for ftype, field, dim in fields:
                    if c_types[field] == "uint64_t" or ftype == "type(c_funptr)":
                        want.append((field, {"UInt64"} if ftype != "type(c_funptr)" else {"Ptr{Cvoid}"}))
                        continue
                    if dim:
                        size = int(dim) if dim.isdigit() else int(next(c.value for c in self.h.constants if c.name == dim))
                        element = {"character(kind=c_char)": "UInt8", "integer(c_int)": "Cint",
                                   "integer(c_int64_t)": "Int64", "real(c_double)": "Cdouble"}[ftype]
                        want.append((field, {"NTuple{%d,%s}" % (size, element)}))
                    else:
                        want.append((field, {"integer(c_int)": {"Cint"}, "integer(c_int64_t)": {"Int64"},
                                             "real(c_double)": {"Cdouble"},
                                             "type(c_ptr)": {"Ptr{UInt8}", "Cstring", "Ptr{Cvoid}"}}[ftype]))
                self.assertEqual([f for f, _ in structs[name]], [f for f, _ in want], name + " field names")
                for (field, jtype), (_, ok) in zip(structs[name], want):
                    self.assertIn(jtype, ok, "%s.%s" % (name, field))

    def test_constants(self):
        for c in self.h.constants:
            with self.subTest(c.name):
                self.assertIn(c.name, self.consts, "RCPack.jl lacks constant " + c.name)
                jtype, value = self.consts[c.name]
                self.assertEqual(KIND[jtype], c.kind)
                self.assertEqual(value, c.value)


class LibraryThroughJuliaSignatures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lib = ctypes.CDLL(LIBRARY)  # dlopen by path
        calls, cls.consts = read_julia()
        for name, (ret, args) in calls.items():
            fn = getattr(cls.lib, name)
            fn.restype = CTYPES[ret]
            fn.argtypes = [CTYPES[a] for a in args]

    def const(self, name):
        return self.consts[name][1]

    def dist(self, *components):
        d = ctypes.c_void_p()
        self.assertEqual(self.lib.rcp_dist_create(ctypes.byref(d)), 0)
        self.addCleanup(self.lib.rcp_dist_destroy, d)
        for c in components:
            self.assertEqual(self.lib.rcp_dist_add_lognormal(d, *c), self.const("RCP_SUCCESS"))
        return d

    def phi(self, d, n):
        p = ctypes.c_double(-1.0)
        self.assertEqual(self.lib.rcp_phi(d, n, ctypes.byref(p)), 0)
        return p.value

    def test_reference_values(self):
        # docs/algorithm.md section 3
        self.assertAlmostEqual(self.phi(self.dist((1.0, 0.5, 1.0)), 16000), 0.707259088814, delta=1e-9)
        self.assertAlmostEqual(self.phi(self.dist((1.0, 1.0, 1.0)), 64000), 0.801379854980, delta=1e-9)
        mix = self.dist((1.0, 0.3, 0.5))
        self.assertEqual(self.lib.rcp_dist_add_mono(mix, 2.0, 0.5), 0)
        self.assertAlmostEqual(self.phi(mix, 16000), 0.70236, delta=5e-6)
        self.assertAlmostEqual(self.phi(self.dist((1.0, 0.5, 1.0)), 1), 1 / (1 + self.const("RCPACK_GAP_FRACTION")),
                               delta=1e-15)

    def test_rods_pack_and_positions(self):
        n = 5000
        d = self.dist((1.0, 0.5, 1.0))
        rods = (ctypes.c_double * n)()
        self.assertEqual(self.lib.rcp_rods(d, n, rods), 0)
        self.assertTrue(all(rods[i] >= rods[i + 1] for i in range(n - 1)))
        p = ctypes.c_double()
        self.assertEqual(self.lib.rcp_pack(n, rods, self.const("RCPACK_GAP_FRACTION"), ctypes.byref(p)), 0)
        self.assertAlmostEqual(p.value, self.phi(d, n), delta=1e-13)
        left = (ctypes.c_double * n)()
        line, q = ctypes.c_double(), ctypes.c_double()
        self.assertEqual(self.lib.rcp_pack_positions(n, rods, self.const("RCPACK_GAP_FRACTION"), left,
                                                     ctypes.byref(line), ctypes.byref(q)), 0)
        self.assertAlmostEqual(q.value, p.value, delta=1e-13)
        self.assertAlmostEqual(math.fsum(rods) / line.value, q.value, delta=1e-13)
        # hand-worked (tests/api/test_positions.cpp)
        hand = (ctypes.c_double * 5)(2, 2, 0.5, 0.5, 0.5)
        self.assertEqual(self.lib.rcp_pack_positions(5, hand, 0.5, left, ctypes.byref(line), ctypes.byref(q)), 0)
        self.assertEqual(list(left[:5]), [0.0, 3.75, 3.0, 6.0, 2.25])
        self.assertEqual(line.value, 6.75)

    def test_workspace_calls(self):
        n = 5000
        d = self.dist((1.0, 0.5, 1.0))
        lwork = ctypes.c_int64(0)
        self.assertEqual(self.lib.rcp_workspace_size(n, ctypes.byref(lwork)), 0)
        self.assertEqual(lwork.value, n // 2 + n // 8 + 18)
        work = (ctypes.c_double * lwork.value)()
        p = ctypes.c_double(-1.0)
        self.assertEqual(self.lib.rcp_phi_ws(d, n, ctypes.byref(p), work, lwork.value), 0)
        self.assertEqual(p.value, self.phi(d, n))
        rods = (ctypes.c_double * n)()
        self.assertEqual(self.lib.rcp_rods(d, n, rods), 0)
        q = ctypes.c_double(-1.0)
        self.assertEqual(self.lib.rcp_pack_ws(n, rods, self.const("RCPACK_GAP_FRACTION"), ctypes.byref(q), work,
                                              lwork.value), 0)
        self.assertAlmostEqual(q.value, p.value, delta=1e-13)
        self.assertEqual(self.lib.rcp_phi_ws(d, n, ctypes.byref(p), work, lwork.value - 1),
                         self.const("RCP_EWORKSPACE"))

    def test_statuses_and_strings(self):
        d = self.dist((1.0, 0.5, 1.0))
        p = ctypes.c_double(42.0)
        # 2^40 + 1 must arrive as a 64-bit value, not be truncated to 1.
        self.assertEqual(self.lib.rcp_phi(d, self.const("RCPACK_MAX_RODS") + 1, ctypes.byref(p)),
                         self.const("RCP_EN_RANGE"))
        self.assertEqual(self.lib.rcp_phi(None, 10, ctypes.byref(p)), self.const("RCP_ENULL"))
        self.assertEqual(self.lib.rcp_phi(d, 10, None), self.const("RCP_ENULL"))
        self.assertEqual(self.lib.rcp_dist_add_mono(d, float("nan"), 1.0), self.const("RCP_EINVAL"))
        self.assertEqual(self.lib.rcp_dist_add_lognormal(d, 1.0, 7.0, 1.0), self.const("RCP_ERANGE"))
        bad = (ctypes.c_double * 3)(1.0, 0.5, 0.6)
        self.assertEqual(self.lib.rcp_pack(3, bad, 0.7654, ctypes.byref(p)), self.const("RCP_EUNSORTED"))
        self.assertEqual(p.value, 42.0)
        codes = [v for k, (_, v) in self.consts.items() if k.startswith("RCP_E") or k == "RCP_SUCCESS"]
        messages = {self.lib.rcp_strerror(c).decode() for c in codes}
        self.assertEqual(len(messages), len(codes))
        self.assertEqual(self.lib.rcp_strerror(0), b"success")

    def struct(self, name):
        return CTYPES["Ref{%s}" % name]._type_

    def info(self):
        info = self.struct("rcp_psd_info")()
        info.struct_size = self.const(INFO_SIZE_DEFAULT)
        return info

    def test_struct_layouts(self):
        # The Julia structs, laid out by the C rules, have the header's sizes,
        # and the Julia constructors fill in those sizes.
        info, opt = self.struct("rcp_psd_info"), self.struct("rcp_psd_options")
        self.assertEqual(ctypes.sizeof(info), self.const("RCPACK_PSD_INFO_SIZE_V3"))
        self.assertEqual(ctypes.sizeof(info), 472)
        self.assertEqual(info.lines_after.offset, self.const("RCPACK_PSD_INFO_SIZE_V1"))
        self.assertEqual(info.value_name.size, self.const("RCPACK_PSD_NAME_SIZE"))
        # version 3 after value_name: decide_by at the end of version 2, then
        # message_base, decide_values[8], n_decide_values and reserved2.
        self.assertEqual(info.decide_by.offset, self.const("RCPACK_PSD_INFO_SIZE_V2"))
        self.assertEqual([getattr(info, f).offset for f in ("message_base", "decide_values", "n_decide_values",
                                                            "reserved2")], [428, 432, 464, 468])
        self.assertEqual(info.decide_values.size, 32)
        self.assertEqual(ctypes.sizeof(opt), self.const("RCPACK_PSD_OPTIONS_SIZE_V1"))
        self.assertEqual(ctypes.sizeof(opt), 32)
        self.assertEqual(INFO_SIZE_DEFAULT, "RCPACK_PSD_INFO_SIZE_V3")
        self.assertEqual(OPTIONS_SIZE_DEFAULT, "RCPACK_PSD_OPTIONS_SIZE_V1")

    def options(self, column=0, column_name=None, decimal_mark=0):
        opt = self.struct("rcp_psd_options")()
        opt.struct_size = self.const(OPTIONS_SIZE_DEFAULT)
        opt.column, opt.column_name, opt.decimal_mark = column, column_name, decimal_mark
        return opt

    def file_phi(self, path, opt=None):
        d = self.dist()
        info = self.info()
        if opt is None:
            s = self.lib.rcp_dist_add_psd_file(d, path, 0, 0, 1.0, ctypes.byref(info))
        else:
            s = self.lib.rcp_dist_add_psd_file_opt(d, path, ctypes.byref(opt), 1.0, ctypes.byref(info))
        self.assertEqual(s, 0, info.message)
        return self.phi(d, 16000), info

    def test_value_column_options(self):
        two = os.path.join(PSD_DATA, "two_samples.csv").encode()
        columns, count = (ctypes.c_int * 8)(), ctypes.c_int(-1)
        info = self.info()
        self.assertEqual(self.lib.rcp_psd_file_columns(two, ctypes.byref(self.options()), columns, 8,
                                                       ctypes.byref(count), ctypes.byref(info)), 0, info.message)
        self.assertEqual(list(columns[:count.value]), [3, 4])
        count.value = -1  # a size query: capacity 0, columns NULL
        self.assertEqual(self.lib.rcp_psd_file_columns(two, ctypes.byref(self.options()), None, 0,
                                                       ctypes.byref(count), ctypes.byref(info)), 0)
        self.assertEqual(count.value, 2)
        with open(two, "rb") as fh:
            text = fh.read()
        count.value = -1
        self.assertEqual(self.lib.rcp_psd_columns(text, len(text), ctypes.byref(self.options()), columns, 8,
                                                  ctypes.byref(count), ctypes.byref(info)), 0)
        self.assertEqual(list(columns[:count.value]), [3, 4])
        # No column chosen: refused, the candidates counted and named.
        d = self.dist()
        info = self.info()
        self.assertEqual(self.lib.rcp_dist_add_psd_file_opt(d, two, None, 1.0, ctypes.byref(info)),
                         self.const("RCP_EAMBIGUOUS"))
        self.assertEqual(info.value_columns, 2)
        self.assertIn(b"Sample A (%)", info.message)
        # By number, by header, and from memory: the one-sample twins' phi.
        a, _ = self.file_phi(os.path.join(PSD_DATA, "plain_powder.csv").encode())
        b, _ = self.file_phi(os.path.join(PSD_DATA, "plain_powder_q.csv").encode())
        got, info = self.file_phi(two, self.options(column=4))
        self.assertAlmostEqual(got, b, delta=1e-12)
        self.assertEqual((info.value_column, info.value_columns, info.value_name), (4, 2, b"Sample B (%)"))
        got, info = self.file_phi(two, self.options(column_name=b"Sample A (%)"))
        self.assertAlmostEqual(got, a, delta=1e-12)
        self.assertEqual(info.value_column, 3)
        d = self.dist()
        self.assertEqual(self.lib.rcp_dist_add_psd_opt(d, text, len(text), ctypes.byref(self.options(column=3)), 1.0,
                                                       ctypes.byref(info)), 0)
        self.assertAlmostEqual(self.phi(d, 16000), a, delta=1e-12)
        # Both column and column_name: EINVAL.
        self.assertEqual(self.lib.rcp_dist_add_psd_opt(d, text, len(text),
                                                       ctypes.byref(self.options(3, b"Sample A (%)")), 1.0,
                                                       ctypes.byref(info)), self.const("RCP_EINVAL"))

    def test_decimal_mark_option_and_version_1_info(self):
        text = "Size (um);Passing (%)\n1,500;0\n2,000;40\n4,000;100\n".encode()  # 1500 or 1.5?
        d = self.dist()
        info = self.info()
        self.assertEqual(self.lib.rcp_dist_add_psd_opt(d, text, len(text), None, 1.0, ctypes.byref(info)),
                         self.const("RCP_EAMBIGUOUS"))
        self.assertEqual(self.lib.rcp_dist_add_psd_opt(d, text, len(text), ctypes.byref(self.options(decimal_mark=44)),
                                                       1.0, ctypes.byref(info)), 0, info.message)
        self.assertEqual((info.decimal_mark, info.value_column, info.encoding), (ord(","), 2, self.const("RCP_TEXT_UTF8")))
        self.assertEqual((info.size_min, info.size_max), (1.5, 4.0))
        self.assertEqual(self.lib.rcp_dist_add_psd_opt(d, text, len(text), ctypes.byref(self.options(decimal_mark=46)),
                                                       1.0, ctypes.byref(info)), 0, info.message)
        self.assertEqual((info.thousands_mark, info.size_min, info.size_max), (ord(","), 1500.0, 4000.0))
        self.assertEqual(self.lib.rcp_dist_add_psd_opt(d, text, len(text), ctypes.byref(self.options(decimal_mark=7)),
                                                       1.0, ctypes.byref(info)), self.const("RCP_EINVAL"))
        # A version-1 caller: the library writes nothing past RCPACK_PSD_INFO_SIZE_V1.
        info = self.info()
        info.struct_size = self.const("RCPACK_PSD_INFO_SIZE_V1")
        info.value_column = info.decimal_mark = -7
        plain = "Size (mm);Passing (%)\n0,001;0\n0,002;40\n0,004;100\n".encode()
        self.assertEqual(self.lib.rcp_dist_add_psd(d, plain, len(plain), 0, 0, 1.0, ctypes.byref(info)), 0)
        self.assertEqual((info.rows, info.value_column, info.decimal_mark), (3, -7, -7))

    def test_size_distribution_text(self):
        d = self.dist((1.0, 0.5, 0.0))
        info = self.info()
        self.assertEqual(info.struct_size, 472)
        text = "Size (mm);Passing (%)\n0,001;0\n0,002;40\n0,004;100\n".encode()
        self.assertEqual(self.lib.rcp_dist_add_psd(d, text, len(text), self.const("RCP_PSD_AUTO"),
                                                   self.const("RCP_UNIT_NONE"), 1.0, ctypes.byref(info)), 0)
        self.assertEqual((info.kind, info.unit, info.rows), (self.const("RCP_PSD_UNDERSIZE"), self.const("RCP_UNIT_MM"), 3))
        self.assertAlmostEqual(info.size_min, 1.0, places=12)
        self.assertEqual(self.lib.rcp_psd_kind_name(info.kind), b"undersize")
        bad = b"Size,Volume (%)\n1,50\n2,50\n"
        self.assertEqual(self.lib.rcp_dist_add_psd(d, bad, len(bad), 0, 0, 1.0, ctypes.byref(info)),
                         self.const("RCP_EAMBIGUOUS"))
        self.assertEqual(info.line, 1)
        # Version 3: the option that would decide, and where the C spelling
        # starts (RCPack.jl keeps message[:message_base] and adds its own).
        self.assertEqual(info.decide_by, self.const("RCP_PSD_DECIDE_FORMAT"))
        self.assertEqual(list(info.decide_values[:info.n_decide_values]),
                         [self.const("RCP_PSD_LOWER_EDGES"), self.const("RCP_PSD_UPPER_EDGES")])
        self.assertEqual(info.message[info.message_base:], b" with format RCP_PSD_LOWER_EDGES or RCP_PSD_UPPER_EDGES")
        self.assertTrue(info.message[:info.message_base].endswith(b"Say so"), info.message)
        self.assertNotIn(b"--psd-", info.message)
        # A refusal no option decides: decide_by 0, message_base the whole message.
        self.assertEqual(self.lib.rcp_dist_add_psd(d, b"a\n", 2, 0, 0, 1.0, ctypes.byref(info)), self.const("RCP_EFORMAT"))
        self.assertEqual((info.decide_by, info.n_decide_values, info.message_base), (0, 0, len(info.message)))
        n0, first, cap = ctypes.c_int64(), ctypes.c_int64(), ctypes.c_int64()
        self.assertEqual(self.lib.rcp_phi_converged_plan(d, self.const("RCPACK_N_AUTO"), ctypes.byref(n0),
                                                         ctypes.byref(first), ctypes.byref(cap)), 0)
        self.assertEqual(n0.value, 1000)
        self.assertGreaterEqual(cap.value, 1 << 26)

    def test_refusal_spelling_names_julia_constants(self):
        # RCPack.jl spells a format or unit value as RCPack.RCP_PSD_<NAME> /
        # RCPack.RCP_UNIT_<NAME>, NAME the library's name of the value
        # (rcp_psd_kind_name, rcp_unit_name) upper-cased, '-' as '_': each
        # such name must be a constant of RCPack.jl with that value.
        with open(JULIA, encoding="utf-8") as fh:
            text = fh.read()
        self.assertIn('(kind ? "RCPack.RCP_PSD_" : "RCPack.RCP_UNIT_") * uppercase(replace(unsafe_string(p), '
                      "'-' => '_'))", text)
        for prefix, namefunc, count in (("RCP_PSD_", self.lib.rcp_psd_kind_name, 7),
                                        ("RCP_UNIT_", self.lib.rcp_unit_name, 5)):
            for v in range(count):
                name = prefix + namefunc(v).decode().upper().replace("-", "_")
                self.assertEqual(self.const(name), v, name)
            self.assertIsNone(namefunc(count))  # NULL past the last: RCPack.jl keeps the library's message

    def test_viscosity_and_optimizer(self):
        eta = ctypes.c_double()
        self.assertEqual(self.lib.rcp_kd_viscosity(0.3, 0.64, 2.5, ctypes.byref(eta)), 0)
        self.assertAlmostEqual(eta.value, (1 - 0.3 / 0.64) ** (-2.5 * 0.64), delta=1e-12)
        self.assertEqual(self.lib.rcp_kd_viscosity(0.7, 0.64, 2.5, ctypes.byref(eta)), self.const("RCP_ERANGE"))
        k, n = 2, 2000
        d43 = (ctypes.c_double * k)(1.0, 5.0)
        shares = (ctypes.c_double * k)()
        phi, size = ctypes.c_double(), ctypes.c_double()
        evaluations = ctypes.c_int64()
        s = self.lib.rcp_optimize_shares(k, d43, None, None, None, n, shares, ctypes.byref(phi),
                                         ctypes.byref(evaluations), ctypes.byref(size))
        if s == self.const("RCP_EUNSUPPORTED"):
            self.skipTest("library built without GSL")
        self.assertEqual(s, 0)
        self.assertAlmostEqual(shares[0] + shares[1], 1.0, delta=1e-12)
        self.assertGreater(evaluations.value, 0)
        # phi_out is rcp_phi of that mixture (NULL sigma: monodisperse)
        d = self.dist()
        for i in range(k):
            self.assertEqual(self.lib.rcp_dist_add_mono(d, d43[i], shares[i]), 0)
        self.assertEqual(self.phi(d, n), phi.value)
        # and no worse than either pure component or the even mix
        for mix in ((1.0, 0.0), (0.0, 1.0), (0.5, 0.5)):
            m = self.dist()
            for i in range(k):
                self.assertEqual(self.lib.rcp_dist_add_mono(m, d43[i], mix[i]), 0)
            self.assertGreaterEqual(phi.value, self.phi(m, n) - 1e-12)

    def test_pack3d(self):
        opt, res = self.struct("rcp_pack3d_options"), self.struct("rcp_pack3d_result")
        self.assertEqual(ctypes.sizeof(opt), self.const("RCPACK_PACK3D_OPTIONS_SIZE_V1"))
        self.assertEqual(ctypes.sizeof(res), self.const("RCPACK_PACK3D_RESULT_SIZE_V1"))
        self.assertEqual(opt.progress.offset, 88)
        with open(JULIA, encoding="utf-8") as fh:
            text = fh.read()
        # The sizes RCPack.jl sets are the header's version 1.
        self.assertIn("rcp_pack3d_options(Int64(RCPACK_PACK3D_OPTIONS_SIZE_V1)", text)
        self.assertIn("rcp_pack3d_result(Int64(RCPACK_PACK3D_RESULT_SIZE_V1)", text)
        d = self.dist()
        self.assertEqual(self.lib.rcp_dist_add_mono(d, 1.0, 1.0), 0)
        n = 300
        diameters, counts = (ctypes.c_double * n)(), (ctypes.c_int64 * 1)()
        bits, n_min = ctypes.c_int64(-1), ctypes.c_int64(-1)
        self.assertEqual(self.lib.rcp_spheres(d, n, diameters, counts, ctypes.byref(bits), ctypes.byref(n_min)), 0)
        self.assertEqual((counts[0], bits.value, list(diameters)), (n, 0, [1.0] * n))
        o = opt(struct_size=self.const("RCPACK_PACK3D_OPTIONS_SIZE_V1"))
        self.assertEqual(self.lib.rcp_pack3d_defaults(ctypes.byref(o)), 0)
        self.assertEqual(o.spheres, self.const("RCPACK_PACK3D_SPHERES_DEFAULT"))
        o.spheres, o.seed = n, 7
        r = res(struct_size=self.const("RCPACK_PACK3D_RESULT_SIZE_V1"))
        positions, radii = (ctypes.c_double * (3 * n))(), (ctypes.c_double * n)()
        self.assertEqual(self.lib.rcp_pack3d(d, ctypes.byref(o), ctypes.byref(r), positions, radii), 0)
        self.assertTrue(0.55 < r.phi < 0.70 and r.jammed == 1 and r.stop == self.const("RCP_PACK3D_JAMMED"), r.phi)
        self.assertEqual(r.seed, 7)
        self.assertTrue(all(0 <= x < r.box for x in positions))
        self.assertAlmostEqual(math.fsum(4 / 3 * math.pi * x ** 3 for x in radii) / r.box ** 3 / r.phi, 1.0,
                               delta=1e-12)
        # Two packings from seed 6: the second is the one above.
        many = (res * 2)(*[res(struct_size=ctypes.sizeof(res)) for _ in range(2)])
        o.seed = 6
        pos2 = (ctypes.c_double * (6 * n))()
        self.assertEqual(self.lib.rcp_pack3d_many(d, ctypes.byref(o), 2, 2, many, pos2, None), 0)
        self.assertEqual((many[1].seed, many[1].phi), (7, r.phi))
        self.assertEqual(list(pos2[3 * n:]), list(positions))
        o.growth_rate = float("nan")
        self.assertEqual(self.lib.rcp_pack3d(d, ctypes.byref(o), ctypes.byref(r), None, None), self.const("RCP_EINVAL"))

    def test_version(self):
        v = [ctypes.c_int(-1) for _ in range(3)]
        self.assertEqual(self.lib.rcp_version(*[ctypes.byref(x) for x in v]), 0)
        self.assertEqual([x.value for x in v], [self.const("RCPACK_VERSION_MAJOR"),
                                                self.const("RCPACK_VERSION_MINOR"),
                                                self.const("RCPACK_VERSION_PATCH")])


if __name__ == "__main__":
    LIBRARY = sys.argv.pop(1)
    unittest.main(verbosity=2)
