#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Generate the Fortran module `rcpack` (capi/fortran/rcpack.f90) from the C
header include/rcpack.h, so that the two cannot drift.

    python3 capi/fortran/gen_fortran.py                 # rewrite rcpack.f90
    python3 capi/fortran/gen_fortran.py --check         # exit 1 if it differs
    python3 capi/fortran/gen_fortran.py --header H --output F90 [--check]

Python 3 standard library only. What it understands is the header's style:

  * `#define NAME value` with an integer, floating or simple integer
    expression value (casts to int/int64_t/double, << >> + - * / | & ~ and
    parentheses, earlier macros): a Fortran `parameter` of kind c_int,
    c_int64_t (a cast to int64_t or a value beyond 32 bits) or c_double;
  * `enum { NAME = value, ... };`: c_int parameters;
  * `typedef struct X X;`: an opaque handle, passed as type(c_ptr);
  * `typedef struct X { fields } X;` with fields of type int, int64_t,
    double, a fixed-size array of one of those (`int values[8]`:
    `integer(c_int) :: values(8)`, the size a number or an earlier macro)
    or char[N], or a pointer to one of those or void (`const char *name`:
    type(c_ptr), which the caller sets with c_loc or leaves c_null_ptr): a
    `type, bind(C) :: X`, passed as type(X) (X * is intent(inout), const
    X * intent(in));
  * function declarations returning int, int64_t, double, void or
    const char * (or a handle pointer), with parameters of type double,
    int64_t, int (by value), pointers to those, const double * (and other
    const T *), const char *, void *, X * / const X * and X ** for a handle X.

Interfaces (bind(C), the C names):
  * scalars by value; X * and void * as type(c_ptr), value; X ** as
    type(c_ptr), intent(out);
  * const T * is an input array, assumed size: `rods(*)`, intent(in);
  * a non-const T * is an output ARRAY if its name (or "function.name") is in
    ARRAY_PARAMS below (rcp_psd_columns's columns) or the function's comment
    says "<name> must hold" (as the header does for rcp_rods's rods and
    rcp_pack_positions's left_ends); otherwise it is ONE
    output value. Both intent(inout): the library leaves outputs unchanged on
    an error status;
  * const char * results are type(c_ptr); for each such function a helper
    `<name>_f` with the same arguments returns a Fortran string.
Anything else stops the generator with an error naming the declaration, so a
header change it cannot translate fails the drift test instead of producing
a wrong interface.
"""

import argparse
import difflib
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
DEFAULT_HEADER = os.path.join(ROOT, "include", "rcpack.h")
DEFAULT_OUTPUT = os.path.join(HERE, "rcpack.f90")

# Non-const pointer parameters known to be arrays (in addition to the
# "<name> must hold" rule) or known to be single values: a parameter name
# (any function) or "function.parameter". rcp_psd_columns writes "the first
# min(*count, capacity)" to columns: an array the header does not word as
# "must hold".
ARRAY_PARAMS = {"rcp_psd_columns.columns", "rcp_psd_file_columns.columns",
                # section 7: "diameters: n doubles", "results: k structs", ...
                "rcp_spheres.diameters", "rcp_spheres.counts", "rcp_pack3d.positions", "rcp_pack3d.radii",
                "rcp_pack3d_many.results", "rcp_pack3d_many.positions", "rcp_pack3d_many.radii"}
SCALAR_PARAMS = set()
# Pointer parameters C accepts as NULL that the header words in a way the
# rules of optional_params do not read ("positions ... and radii ..., may
# each be NULL").
OPTIONAL_PARAMS = {"rcp_pack3d.positions", "rcp_pack3d.radii"}

SCALAR_TYPES = {"int": "c_int", "int64_t": "c_int64_t", "double": "c_double"}
STRUCTS = set()  # names of the header's bind(C) structs, set by generate()
FORTRAN_TYPE = {"c_int": "integer(c_int)", "c_int64_t": "integer(c_int64_t)",
                "c_double": "real(c_double)"}


class HeaderError(Exception):
    pass


# --------------------------------------------------------------------------
# Parsing the header


class CType:
    """A C type as written: base name, const-ness of the base, pointer depth."""

    def __init__(self, text):
        self.text = " ".join(text.replace("*", " * ").split())
        words = self.text.split()
        self.pointers = words.count("*")
        if self.pointers and words[-1] != "*" and "*" in words:
            # "const double * const" and similar are not in the header's style
            raise HeaderError("unsupported type '%s'" % self.text)
        base = [w for w in words if w not in ("*", "const")]
        self.const = "const" in words[: words.index("*")] if self.pointers else "const" in words
        if len(base) != 1:
            raise HeaderError("unsupported type '%s'" % self.text)
        self.base = base[0]

    def __repr__(self):
        return self.text


class Param:
    def __init__(self, ctype, name):
        self.ctype = ctype
        self.name = name


class Function:
    def __init__(self, ret, name, params, doc):
        self.ret = ret
        self.name = name
        self.params = params
        self.doc = doc


class Constant:
    def __init__(self, name, kind, value, doc=""):
        self.name = name
        self.kind = kind  # c_int, c_int64_t or c_double
        self.value = value
        self.doc = doc
        self.note = ""  # an enum entry's trailing comment


class Header:
    def __init__(self):
        self.constants = []   # in order: #defines and enum entries
        self.handles = []     # opaque struct typedef names
        self.structs = []     # (name, [(fortran type, field, dimension or None)], doc)
        self.field_c_types = {}  # {struct: {field: its C type, as "uint64_t", "int (*)(void *user)"}}
        self.callbacks = []   # Function: the signature of each function pointer field,
                              # named <struct>_<field> (an abstract interface)
        self.functions = []


_TOKEN = re.compile(r"\s*(?:(\d+\.\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|\d+[eE][-+]?\d+)"
                    r"|(0[xX][0-9a-fA-F]+|\d+)[uUlL]*|([A-Za-z_]\w*)|(<<|>>|[-+*/|&~()]))")


def eval_expr(text, known):
    """Evaluates a C constant expression; returns (value, kind)."""
    tokens = []
    pos = 0
    text = text.strip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise HeaderError("cannot evaluate '%s'" % text)
        pos = m.end()
        if m.group(1):
            tokens.append(("num", float(m.group(1)), "c_double"))
        elif m.group(2):
            lit = m.group(2)
            base = 16 if lit[:2].lower() == "0x" else 8 if len(lit) > 1 and lit[0] == "0" else 10
            tokens.append(("num", int(lit, base), "c_int"))
        elif m.group(3):
            tokens.append(("id", m.group(3)))
        else:
            tokens.append(("op", m.group(4)))
        if pos < len(text) and text[pos:].strip() == "":
            break
    state = {"i": 0, "int64": False}

    def peek():
        return tokens[state["i"]] if state["i"] < len(tokens) else ("end",)

    def take():
        t = peek()
        state["i"] += 1
        return t

    def primary():
        t = take()
        if t[0] == "num":
            return t[1], t[2]
        if t[0] == "id":
            if t[1] not in known:
                raise HeaderError("unknown name '%s' in '%s'" % (t[1], text))
            c = known[t[1]]
            return c.value, c.kind
        if t == ("op", "("):
            nxt = peek()
            if nxt[0] == "id" and nxt[1] in ("int64_t", "int", "double") and \
                    state["i"] + 1 < len(tokens) and tokens[state["i"] + 1] == ("op", ")"):
                cast = take()[1]
                take()
                v, _ = unary()
                if cast == "double":
                    return float(v), "c_double"
                if cast == "int64_t":
                    state["int64"] = True
                    return int(v), "c_int64_t"
                return int(v), "c_int"
            v = expr()
            if take() != ("op", ")"):
                raise HeaderError("unbalanced parentheses in '%s'" % text)
            return v
        if t == ("op", "-"):
            v, k = unary()
            return -v, k
        raise HeaderError("cannot evaluate '%s'" % text)

    def unary():
        t = peek()
        if t == ("op", "-"):
            take()
            v, k = unary()
            return -v, k
        if t == ("op", "+"):
            take()
            return unary()
        if t == ("op", "~"):
            take()
            v, k = unary()
            return ~int(v), k
        return primary()

    def join(a, b):
        if "c_double" in (a, b):
            return "c_double"
        if "c_int64_t" in (a, b):
            return "c_int64_t"
        return "c_int"

    def binary(level):
        ops = [("|",), ("&",), ("<<", ">>"), ("+", "-"), ("*", "/")]
        if level == len(ops):
            return unary()
        v, k = binary(level + 1)
        while peek()[0] == "op" and peek()[1] in ops[level]:
            op = take()[1]
            w, k2 = binary(level + 1)
            kind = join(k, k2)
            if op in ("|", "&", "<<", ">>") and kind == "c_double":
                raise HeaderError("bit operation on a floating value in '%s'" % text)
            if op == "|":
                v = v | w
            elif op == "&":
                v = v & w
            elif op == "<<":
                v = v << w
            elif op == ">>":
                v = v >> w
            elif op == "+":
                v = v + w
            elif op == "-":
                v = v - w
            elif op == "*":
                v = v * w
            elif kind == "c_double":
                v = v / w
            else:
                v = int(v / w)
            k = kind
        return v, k

    def expr():
        return binary(0)

    value, kind = expr()
    if peek()[0] != "end":
        raise HeaderError("cannot evaluate '%s'" % text)
    if kind == "c_int" and not -2**31 <= value < 2**31:
        kind = "c_int64_t"
    return value, kind


def _clean_comment(body):
    lines = []
    for line in body.split("\n"):
        line = line.strip()
        if line.startswith("*"):
            line = line[1:]
            if line.startswith(" "):
                line = line[1:]
        lines.append(line.rstrip())
    while lines and not lines[0]:
        lines.pop(0)
    while lines and not lines[-1]:
        lines.pop()
    return "\n".join(lines)


def _strip_comments(text):
    return re.sub(r"/\*.*?\*/|//[^\n]*", " ", text, flags=re.S)


def _strip_comments_open(text):
    """Whether text leaves a /* comment open at its end."""
    return "/*" in re.sub(r"/\*.*?\*/|//[^\n]*", " ", text, flags=re.S)


def parse_header(text):
    """Parses rcpack.h (C view: __cplusplus undefined) into a Header."""
    h = Header()
    known = {}
    pos = 0
    doc = ""
    active = []  # stack of booleans for #if blocks
    n = len(text)

    def is_active():
        return all(active)

    def add_constant(c):
        if c.name in known:
            raise HeaderError("'%s' defined twice" % c.name)
        known[c.name] = c
        h.constants.append(c)

    while pos < n:
        m = re.compile(r"\s+").match(text, pos)
        if m:
            pos = m.end()
            if pos >= n:
                break
        if not is_active() and not text.startswith("#", pos):
            end = text.find("\n", pos)  # inside #ifdef __cplusplus: skip lines
            pos = n if end < 0 else end
            continue
        if text.startswith("/*", pos):
            end = text.find("*/", pos + 2)
            if end < 0:
                raise HeaderError("unterminated comment")
            if is_active():
                doc = _clean_comment(text[pos + 2:end])
            pos = end + 2
            continue
        if text.startswith("//", pos):
            end = text.find("\n", pos)
            end = n if end < 0 else end
            if is_active():
                doc = text[pos + 2:end].strip()
            pos = end
            continue
        if text.startswith("#", pos):
            end = pos
            while True:
                nl = text.find("\n", end)
                nl = n if nl < 0 else nl
                if text[end:nl].rstrip().endswith("\\") and nl < n:
                    end = nl + 1
                    continue
                # A comment opened on the line and closed on a later one
                # (`#define A 2  /* ... \n ... */`): the directive ends
                # with the line that closes it.
                opened = _strip_comments_open(text[pos:nl])
                if opened:
                    close = text.find("*/", nl)
                    if close < 0:
                        raise HeaderError("unterminated comment")
                    end = close + 2
                    continue
                break
            line = _strip_comments(text[pos + 1:nl].replace("\\\n", " ")).strip()
            pos = nl
            words = line.split(None, 1)
            directive = words[0] if words else ""
            rest = words[1].strip() if len(words) > 1 else ""
            if directive == "ifdef":
                active.append(rest != "__cplusplus")
            elif directive == "ifndef":
                active.append(True)  # include guard, or "#ifndef __cplusplus"
            elif directive == "if":
                if "__cplusplus" in rest:
                    raise HeaderError("'#if %s' is not supported (use #ifdef __cplusplus)" % rest)
                active.append(True)
            elif directive == "else":
                if not active:
                    raise HeaderError("#else without #if")
                active[-1] = not active[-1]
            elif directive == "endif":
                if not active:
                    raise HeaderError("#endif without #if")
                active.pop()
            elif directive == "define" and is_active():
                dm = re.match(r"([A-Za-z_]\w*)(\()?\s*(.*)$", rest)
                if not dm:
                    raise HeaderError("cannot read '#%s'" % line)
                name, fn_like, value = dm.group(1), dm.group(2), dm.group(3).strip()
                if fn_like:
                    raise HeaderError("function-like macro '%s' is not supported" % name)
                if value:  # a macro without a value is an include guard
                    v, kind = eval_expr(value, known)
                    add_constant(Constant(name, kind, v, doc))
            elif directive in ("include", "pragma", "undef", "error", "warning", "elif", ""):
                if directive == "elif":
                    raise HeaderError("#elif is not supported")
            else:
                raise HeaderError("unsupported directive '#%s'" % directive)
            doc = ""
            continue
        # A declaration, up to ';' at brace depth 0, comments removed.
        depth = 0
        start = pos
        chunk = []
        while pos < n:
            if text.startswith("/*", pos):
                end = text.find("*/", pos + 2)
                chunk.append(" ")
                pos = end + 2
                continue
            if text.startswith("//", pos):
                end = text.find("\n", pos)
                pos = n if end < 0 else end
                continue
            c = text[pos]
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
                if depth < 0:
                    break
            elif c == ";" and depth == 0:
                pos += 1
                break
            chunk.append(c)
            pos += 1
        else:
            if "".join(chunk).strip():
                raise HeaderError("declaration without ';': %s" % text[start:start + 60])
        if depth < 0:  # the closing brace of extern "C" (inactive in C anyway)
            pos += 1
            continue
        decl = " ".join("".join(chunk).split())
        this_doc, doc = doc, ""
        if not is_active() or not decl:
            continue
        parse_declaration(decl, this_doc, h, known, add_constant, text[start:pos])
    if active:
        raise HeaderError("unterminated #if")
    return h


def enum_comments(raw):
    """Comments written after each entry of an enum body: {name: text}."""
    body = raw[raw.find("{") + 1:raw.rfind("}")]
    found = {}
    last = None
    for m in re.finditer(r"/\*(.*?)\*/|//([^\n]*)|([A-Za-z_]\w*)\s*(?:=[^,/]*)?,?", body, re.S):
        if m.group(3):
            last = m.group(3)
        elif last is not None:
            text = " ".join(_clean_comment(m.group(1) if m.group(1) is not None else m.group(2)).split())
            found[last] = (found[last] + " " + text) if last in found else text
    return found


def parse_declaration(decl, doc, h, known, add_constant, raw=""):
    em = re.match(r"^(?:typedef\s+)?enum\s*(\w+)?\s*\{(.*)\}\s*(\w+)?$", decl)
    if em:
        value = -1
        notes = enum_comments(raw)
        first = True
        for entry in em.group(2).split(","):
            entry = entry.strip()
            if not entry:
                continue
            e = re.match(r"^([A-Za-z_]\w*)\s*(?:=\s*(.+))?$", entry)
            if not e:
                raise HeaderError("cannot read enum entry '%s'" % entry)
            if e.group(2) is not None:
                value, kind = eval_expr(e.group(2), known)
                if kind != "c_int":
                    raise HeaderError("enum entry '%s' is not an int" % entry)
            else:
                value += 1
            add_constant(Constant(e.group(1), "c_int", value, doc if first else ""))
            known[e.group(1)].note = notes.get(e.group(1), "")
            first = False
        return
    sm = re.match(r"^typedef\s+struct\s+(\w+)\s*\{(.*)\}\s*(\w+)$", decl)
    if sm:
        if sm.group(1) != sm.group(3):
            raise HeaderError("typedef struct '%s': struct and type names differ" % sm.group(1))
        fields = []
        c_types = {}
        for f in sm.group(2).split(";"):
            f = f.strip()
            if not f:
                continue
            pm = re.match(r"^(?:const\s+)?(int|int64_t|double|char|void)\s*\*\s*([A-Za-z_]\w*)$", f)
            if pm:  # a pointer field (const char *name): type(c_ptr), set with c_loc
                fields.append(("type(c_ptr)", pm.group(2), None))
                c_types[pm.group(2)] = " ".join(f.replace("*", " * ").split()[:-1])
                continue
            cm = re.match(r"^(int|int64_t|double|void)\s*\(\s*\*\s*([A-Za-z_]\w*)\s*\)\s*\((.*)\)$", f)
            if cm:  # a function pointer field: type(c_funptr), set with c_funloc
                name = sm.group(1) + "_" + cm.group(2)
                params = []
                for q in cm.group(3).split(","):
                    qm = re.match(r"^(.*?[\s*])([A-Za-z_]\w*)$", q.strip())
                    if not qm:
                        raise HeaderError("struct %s: field '%s': parameter '%s' needs a type and a name"
                                          % (sm.group(1), cm.group(2), q.strip()))
                    params.append(Param(CType(qm.group(1)), qm.group(2)))
                h.callbacks.append(Function(CType(cm.group(1)), name, params, ""))
                fields.append(("type(c_funptr)", cm.group(2), None))
                c_types[cm.group(2)] = "%s (*)(%s)" % (cm.group(1), ", ".join(
                    " ".join(q.split()) for q in cm.group(3).split(",")))
                continue
            if re.match(r"^uint64_t\s+[A-Za-z_]\w*$", f):
                # No unsigned integers in Fortran: the same 64 bits as
                # integer(c_int64_t), values of 2^63 and above negative.
                fields.append(("integer(c_int64_t)", f.split()[1], None))
                c_types[f.split()[1]] = "uint64_t"
                continue
            fm = re.match(r"^(int|int64_t|double|char)\s+([A-Za-z_]\w*)\s*(?:\[\s*([A-Za-z_]\w*|\d+)\s*\])?$", f)
            if not fm or (fm.group(1) == "char" and fm.group(3) is None):
                raise HeaderError("struct %s: field '%s' is not int, int64_t, double, an array of one of "
                                  "those [N], char[N] or a pointer" % (sm.group(1), f))
            if fm.group(3) is not None and not fm.group(3).isdigit() and fm.group(3) not in known:
                raise HeaderError("struct %s: unknown size '%s'" % (sm.group(1), fm.group(3)))
            if fm.group(3) is not None:  # an array: its size a positive integer
                dim = fm.group(3)
                size = (int(dim), "c_int") if dim.isdigit() else (known[dim].value, known[dim].kind)
                if size[1] == "c_double":
                    raise HeaderError("struct %s: field '%s': the size is not an integer" % (sm.group(1), f))
                if size[0] < 1:
                    raise HeaderError("struct %s: field '%s' has no elements" % (sm.group(1), f))
            ftype = "character(kind=c_char)" if fm.group(1) == "char" else FORTRAN_TYPE[SCALAR_TYPES[fm.group(1)]]
            fields.append((ftype, fm.group(2), fm.group(3)))
            c_types[fm.group(2)] = fm.group(1)
        h.structs.append((sm.group(1), fields, doc))
        h.field_c_types[sm.group(1)] = c_types
        return
    tm = re.match(r"^typedef\s+struct\s+(\w+)\s+(\w+)$", decl)
    if tm:
        if tm.group(1) != tm.group(2):
            raise HeaderError("typedef '%s': struct and type names differ" % decl)
        h.handles.append(tm.group(2))
        return
    if decl.startswith("typedef"):
        raise HeaderError("unsupported typedef '%s'" % decl)
    fm = re.match(r"^(.*?[\s*])([A-Za-z_]\w*)\s*\((.*)\)$", decl)
    if not fm:
        raise HeaderError("cannot read declaration '%s'" % decl)
    ret = CType(fm.group(1))
    name = fm.group(2)
    params = []
    plist = fm.group(3).strip()
    if plist and plist != "void":
        for p in plist.split(","):
            pm = re.match(r"^(.*?[\s*])([A-Za-z_]\w*)$", p.strip())
            if not pm:
                raise HeaderError("%s: parameter '%s' needs a type and a name" % (name, p.strip()))
            params.append(Param(CType(pm.group(1)), pm.group(2)))
    h.functions.append(Function(ret, name, params, doc))


# --------------------------------------------------------------------------
# Writing Fortran


def is_array_out(fn, p):
    if p.name in SCALAR_PARAMS or fn.name + "." + p.name in SCALAR_PARAMS:
        return False
    if p.name in ARRAY_PARAMS or fn.name + "." + p.name in ARRAY_PARAMS:
        return True
    return re.search(r"\b%s\s+must\s+hold\b" % re.escape(p.name), fn.doc) is not None


def fortran_param(fn, p, handles, as_pointer=False):
    """(declaration, kinds used) of one dummy argument; as_pointer: a
    type(c_ptr), value (an optional argument's bind(C) form)."""
    t = p.ctype
    name = p.name
    if as_pointer:
        return "type(c_ptr), value :: %s" % name, {"c_ptr"}
    if t.pointers == 0:
        if t.base in SCALAR_TYPES:
            k = SCALAR_TYPES[t.base]
            return "%s, value :: %s" % (FORTRAN_TYPE[k], name), {k}
        raise HeaderError("%s: parameter '%s' of type '%s' is not supported" % (fn.name, name, t))
    if t.pointers == 1:
        if t.base in handles or t.base == "void":
            return "type(c_ptr), value :: %s" % name, {"c_ptr"}
        if t.base in STRUCTS:  # one struct, or an array of them (ARRAY_PARAMS)
            dim = "(*)" if is_array_out(fn, p) else ""
            return "type(%s), intent(%s) :: %s%s" % (t.base, "in" if t.const else "inout", name, dim), {t.base}
        if t.base == "char" and t.const:
            return "character(kind=c_char), intent(in) :: %s(*)" % name, {"c_char"}
        if t.base in SCALAR_TYPES:
            k = SCALAR_TYPES[t.base]
            if t.const:
                return "%s, intent(in) :: %s(*)" % (FORTRAN_TYPE[k], name), {k}
            if is_array_out(fn, p):
                return "%s, intent(inout) :: %s(*)" % (FORTRAN_TYPE[k], name), {k}
            return "%s, intent(inout) :: %s" % (FORTRAN_TYPE[k], name), {k}
    if t.pointers == 2 and t.base in handles and not t.const:
        return "type(c_ptr), intent(out) :: %s" % name, {"c_ptr"}
    raise HeaderError("%s: parameter '%s' of type '%s' is not supported" % (fn.name, name, t))


def fortran_result(fn, handles):
    """(declaration of the result or None for a subroutine, kinds used)."""
    t = fn.ret
    if t.pointers == 0:
        if t.base == "void":
            return None, set()
        if t.base in SCALAR_TYPES:
            k = SCALAR_TYPES[t.base]
            return FORTRAN_TYPE[k], {k}
    if t.pointers == 1 and ((t.base == "char" and t.const) or t.base in handles or t.base == "void"):
        return "type(c_ptr)", {"c_ptr"}
    raise HeaderError("%s: return type '%s' is not supported" % (fn.name, t))


def wrap(line, indent):
    """Free-form lines stay below 100 columns: break after ', ' with '&'."""
    limit = 100
    out = []
    while len(line) > limit:
        cut = line.rfind(", ", 0, limit - 2)
        if cut <= len(indent):
            break
        out.append(line[:cut + 1] + " &")
        line = indent + "    " + line[cut + 2:]
    out.append(line)
    return out


def wrap_comment(line, limit=100):
    """A declaration with a trailing '! note' longer than limit: the note's
    overflow continues on comment lines aligned with it."""
    if len(line) <= limit or " ! " not in line:
        return [line]
    code, note = line.split(" ! ", 1)
    col = len(code) + 3
    words = note.split()
    out, cur = [], code + " !"
    for word in words:
        if len(cur) + 1 + len(word) > limit and len(cur) > col:
            out.append(cur)
            cur = " " * (col - 2) + "!"
        cur += " " + word
    out.append(cur)
    return out


def comment_lines(text, indent):
    return [(indent + "! " + line).rstrip() for line in text.split("\n")] if text else []


def fortran_literal(c):
    if c.kind == "c_double":
        v = float(c.value)
        r = repr(v)
        if "e" not in r and abs(v) >= 1e7:  # 1e12, not 1000000000000.0
            r = next(t for t in ("%.*e" % (p, v) for p in range(17)) if float(t) == v)
            m, e = r.split("e")
            r = m + "e" + str(int(e))
        if "e" not in r and "." not in r:
            r += ".0"
        return r + "_c_double"
    if c.kind == "c_int64_t":
        return "%d_c_int64_t" % c.value
    return "%d" % c.value


def check_names(h):
    """Fortran names: case-insensitive, <= 63 characters, start with a letter."""
    seen = {}
    names = [c.name for c in h.constants] + [f.name for f in h.functions] + [st[0] for st in h.structs] + \
        [cb.name for cb in h.callbacks] + \
        [sp for f in h.functions if generic(f, h.handles) for sp in specifics(f, h.handles)] + \
        [f.name + "_c" for f in h.functions if generic(f, h.handles) and optional_params(f, h.handles)] + \
        [f.name + "_f" for f in h.functions if f.ret.base == "char"] + ["c_strlen"]
    for name in names:
        if len(name) > 63 or not re.match(r"^[A-Za-z]\w*$", name):
            raise HeaderError("'%s' is not a valid Fortran name" % name)
        if name.lower() in seen:
            raise HeaderError("'%s' and '%s' are the same Fortran name" % (seen[name.lower()], name))
        seen[name.lower()] = name
    for f in h.functions:
        low = [p.name.lower() for p in f.params]
        if len(set(low)) != len(low):
            raise HeaderError("%s: parameter names differ only in case" % f.name)


def result_name(fn):
    names = {p.name.lower() for p in fn.params}
    r = "res"
    while r in names:
        r += "_"
    return r


def optional_params(fn, handles):
    """The pointer parameters of fn that C accepts as NULL, from the header's
    words: "P NULL", "P == NULL", "*P (if not NULL)", "P may be NULL", or
    "Any output/pointer may be NULL" (every non-handle pointer). They become
    optional dummies of a module procedure (absent: NULL)."""
    doc = " ".join(fn.doc.split())
    doc = re.sub(r"RCP_ENULL \([^)]*\)", "", doc)  # "RCP_ENULL (d or phi NULL)": required ones
    ptrs = [p for p in fn.params if p.ctype.pointers == 1 and p.ctype.base not in handles
            and p.ctype.base not in ("void", "char")]
    if re.search(r"\bAny (output|pointer) may be NULL\b", doc):
        return ptrs
    out = []
    for p in ptrs:
        n = re.escape(p.name)
        if fn.name + "." + p.name in OPTIONAL_PARAMS or \
                re.search(r"(?<![\w*])\*?%s (?:== NULL|NULL\b|may be NULL\b|\(if not NULL\)|\(or NULL\))" % n, doc) or \
                re.search(r"(?<![\w*])\*?%s: [^;:]*?\bor NULL\b" % n, doc):  # "radii: k * N or NULL"
            out.append(p)
    return out


def generic(fn, handles):
    """Whether fn becomes a generic interface (int64_t by value, or optional
    arguments), never where it takes a string."""
    return not has_char_param(fn) and bool(int64_values(fn) or optional_params(fn, handles))


def specifics(fn, handles):
    """The specific names of fn's generic: <name>_c64 (int64_t as in C) and
    <name>_int (default integers) where it has int64_t by value, else
    <name>_opt (optional arguments only)."""
    if int64_values(fn):
        return [fn.name + "_c64", fn.name + "_int"]
    return [fn.name + "_opt"]


def d_is_array(fn, p, handles):
    t = p.ctype
    return t.pointers == 1 and ((t.base in SCALAR_TYPES and t.const) or
                                ((t.base in SCALAR_TYPES or t.base in STRUCTS) and is_array_out(fn, p)))


def has_char_param(fn):
    return any(p.ctype.pointers == 1 and p.ctype.base == "char" for p in fn.params)


def int64_values(fn):
    """The by-value int64_t parameters of fn: a generic with a default-integer
    specific is made for such a function. Not where fn takes a const char *
    (character text(*)): a generic would refuse the scalar strings that a
    specific accepts by sequence association."""
    if has_char_param(fn):
        return []
    return [p for p in fn.params if p.ctype.pointers == 0 and p.ctype.base == "int64_t"]


def interface_body(fn, handles, bind, indent, fname=None, pointers=(), abstract=False):
    """Lines of one interface body (bind=True) or the head of a helper; fname:
    the Fortran name of the specific (default: the C name); pointers: names
    of the parameters declared type(c_ptr), value; abstract: bind(C) without
    a name (an abstract interface: a callback's)."""
    res, kinds = fortran_result(fn, handles)
    decls = []
    for p in fn.params:
        d, k = fortran_param(fn, p, handles, p.name in pointers)
        decls.append(d)
        kinds |= k
    args = ", ".join(p.name for p in fn.params)
    lines = []
    if bind:
        kw = "function" if res else "subroutine"
        fname = fname or fn.name
        head = "%s%s %s(%s) bind(C%s)" % (indent, kw, fname, args, "" if abstract else ", name=\"%s\"" % fn.name)
        if res:
            head += " result(%s)" % result_name(fn)
        lines += wrap(head, indent)
        lines.append(indent + "  import :: " + ", ".join(sorted(kinds)))
        lines.append(indent + "  implicit none")
        lines += [indent + "  " + d for d in decls]
        if res:
            lines.append(indent + "  %s :: %s" % (res, result_name(fn)))
        lines.append(indent + "end %s %s" % (kw, fname))
    return lines, decls


def generate(h, header_name, module="rcpack"):
    check_names(h)
    STRUCTS.clear()
    STRUCTS.update(name for name, _, _ in h.structs)
    out = []
    w = out.append
    w("! SPDX-License-Identifier: MIT")
    w("! %s.f90 - Fortran 2008 interfaces to lib%s (module %s)." % (module, module, module))
    w("!")
    w("! GENERATED from %s by capi/fortran/gen_fortran.py: do not edit." % header_name)
    w("! Regenerate with `python3 capi/fortran/gen_fortran.py`; the CTest test")
    w("! fortran_module_up_to_date fails when this file and the header differ.")
    w("!")
    w("! Every C function of the header, under the same name (bind(C)). Handles")
    w("! are type(c_ptr); an int64_t argument by value takes integer(c_int64_t)")
    w("! or a default integer (a generic interface, rcp_phi(d, 16000, phi); its")
    w("! bind(C) specific is <name>_c64); const double * arguments are arrays rods(*); output")
    w("! arguments keep their value when a call returns an error status.")
    w("! Each function returning const char * has a helper <name>_f returning")
    w("! a Fortran string, e.g. rcp_strerror_f(status).")
    w("!")
    w("! Compile: gfortran -c %s.f90; link your program with -l%s." % (module, module))
    w("module %s" % module)
    w("  use, intrinsic :: iso_c_binding, only: c_int, c_int64_t, c_double, c_ptr, c_char, &")
    w("      c_size_t, c_associated, c_f_pointer, c_loc, c_null_ptr, c_funptr, c_null_funptr")
    w("  implicit none")
    w("  private :: c_strlen")
    w("")
    w("  ! ---- Constants (#define and enum of the header)")
    for c in h.constants:
        out.extend(comment_lines(c.doc, "  "))
        decl = "  %s, parameter :: %s = %s" % (FORTRAN_TYPE[c.kind], c.name, fortran_literal(c))
        if c.note:
            decl = "%-52s ! %s" % (decl, c.note)
        out.extend(wrap_comment(decl))
    if h.structs:
        w("")
        w("  ! ---- Structures (bind(C): the layout of the C struct)")
    for name, fields, doc in h.structs:
        out.extend(comment_lines(doc, "  "))
        w("  type, bind(C) :: %s" % name)
        c_types = h.field_c_types.get(name, {})
        for ftype, field, dim in fields:
            decl = "    %s :: %s%s" % (ftype, field, "(%s)" % dim if dim else "")
            if c_types.get(field) == "uint64_t":
                decl = "%-44s ! uint64_t in C: values >= 2**63 read as negative" % decl
            elif ftype == "type(c_funptr)":
                decl = "%-44s ! %s: c_funloc of a bind(C) function of interface %s_%s, or " \
                       "c_null_funptr" % (decl, c_types[field], name, field)
            out.extend(wrap_comment(decl))
        w("  end type %s" % name)
    if h.callbacks:
        w("")
        w("  ! ---- Callbacks: the interface of each function pointer field")
        w("  ! <struct>_<field>, for procedure(<struct>_<field>) declarations.")
        w("  abstract interface")
        for cb in h.callbacks:
            lines, _ = interface_body(cb, h.handles, True, "    ", abstract=True)
            out.extend(lines)
        w("  end interface")
    w("")
    w("  ! ---- Functions")
    w("  interface")
    for fn in h.functions:
        if generic(fn, h.handles):
            continue
        out.extend(comment_lines(fn.doc, "    "))
        lines, _ = interface_body(fn, h.handles, True, "    ")
        out.extend(lines)
        w("")
    w("    ! strlen(3), for the string helpers.")
    w("    function c_strlen(s) bind(C, name=\"strlen\") result(n)")
    w("      import :: c_ptr, c_size_t")
    w("      implicit none")
    w("      type(c_ptr), value :: s")
    w("      integer(c_size_t) :: n")
    w("    end function c_strlen")
    w("  end interface")
    w("")
    w("  ! ---- Generic functions: those with int64_t arguments by value (a")
    w("  ! specific <name>_int takes default integers, converted exactly) and")
    w("  ! those with arguments C accepts as NULL (optional: absent is NULL).")
    for fn in h.functions:
        if not generic(fn, h.handles):
            continue
        opts = [p.name for p in optional_params(fn, h.handles)]
        out.extend(comment_lines(fn.doc, "  "))
        w("  interface %s" % fn.name)
        if opts:
            w("    module procedure %s" % ", ".join(specifics(fn, h.handles)))
        else:
            lines, _ = interface_body(fn, h.handles, True, "    ", fn.name + "_c64")
            out.extend(lines)
            w("    module procedure %s_int" % fn.name)
        w("  end interface %s" % fn.name)
        w("  private :: %s" % ", ".join(p for p in specifics(fn, h.handles) if not p.endswith("_c64") or opts))
        w("")
    # The bind(C) bodies of functions with optional arguments, NULL-able
    # parameters as type(c_ptr).
    bodies = [fn for fn in h.functions if generic(fn, h.handles) and optional_params(fn, h.handles)]
    if bodies:
        w("  interface")
        for fn in bodies:
            opts = [p.name for p in optional_params(fn, h.handles)]
            lines, _ = interface_body(fn, h.handles, True, "    ", fn.name + "_c", opts)
            out.extend(lines)
        w("  end interface")
        out.extend(wrap("  private :: %s" % ", ".join(fn.name + "_c" for fn in bodies), "  "))
        w("")
    w("contains")
    for fn in h.functions:
        if not generic(fn, h.handles):
            continue
        opts = {p.name for p in optional_params(fn, h.handles)}
        ints = {p.name for p in int64_values(fn)}
        res, _ = fortran_result(fn, h.handles)
        _, decls = interface_body(fn, h.handles, False, "  ")
        args = ", ".join(p.name for p in fn.params)
        kw = "function" if res else "subroutine"
        for spec in specifics(fn, h.handles):
            default_int = spec.endswith("_int")
            if not opts and not default_int:
                continue  # the bind(C) body itself
            w("")
            what = []
            if default_int:
                what.append("default-integer " + ", ".join(sorted(ints)))
            if opts:
                what.append("optional " + ", ".join(p.name for p in fn.params if p.name in opts))
            w("  ! %s with %s." % (fn.name, "; ".join(what)))
            head = "  %s %s(%s)" % (kw, spec, args) + (" result(%s)" % result_name(fn) if res else "")
            out.extend(wrap(head, "  "))
            w("    implicit none")
            for p, d in zip(fn.params, decls):
                if default_int and p.name in ints:
                    d = "integer, intent(in) :: %s" % p.name
                elif p.name in opts:
                    d = d.replace(" :: ", ", optional, target :: ", 1)
                w("    " + d)
            if res:
                w("    %s :: %s" % (res, result_name(fn)))
            for p in fn.params:
                if p.name in opts:
                    w("    type(c_ptr) :: p_%s" % p.name)
            for p in fn.params:
                if p.name in opts:
                    loc = "%s(1)" % p.name if d_is_array(fn, p, h.handles) else p.name
                    w("    p_%s = c_null_ptr" % p.name)
                    w("    if (present(%s)) p_%s = c_loc(%s)" % (p.name, p.name, loc))
            target = fn.name + ("_c" if opts else "_c64")
            call_args = ", ".join("int(%s, c_int64_t)" % p.name if default_int and p.name in ints
                                  else "p_" + p.name if p.name in opts else p.name for p in fn.params)
            call = "%s(%s)" % (target, call_args)
            out.extend(wrap("    %s = %s" % (result_name(fn), call) if res else "    call " + call, "    "))
            w("  end %s %s" % (kw, spec))
    for fn in h.functions:
        if not (fn.ret.pointers == 1 and fn.ret.base == "char"):
            continue
        _, decls = interface_body(fn, h.handles, False, "  ")
        args = ", ".join(p.name for p in fn.params)
        w("")
        w("  ! %s as a Fortran string ('' for a NULL result)." % fn.name)
        out.extend(wrap("  function %s_f(%s) result(str)" % (fn.name, args), "  "))
        w("    " + "implicit none")
        for d in decls:
            w("    " + d)
        w("    character(len=:), allocatable :: str")
        w("    type(c_ptr) :: p")
        w("    character(kind=c_char), pointer :: chars(:)")
        w("    integer(c_size_t) :: length, i")
        w("    p = %s(%s)" % (fn.name, args))
        w("    if (.not. c_associated(p)) then")
        w("      str = ''")
        w("      return")
        w("    end if")
        w("    length = c_strlen(p)")
        w("    call c_f_pointer(p, chars, [length])")
        w("    allocate(character(len=length) :: str)")
        w("    do i = 1, length")
        w("      str(i:i) = chars(i)")
        w("    end do")
        w("  end function %s_f" % fn.name)
    w("")
    w("end module %s" % module)
    return "\n".join(out) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--header", default=DEFAULT_HEADER)
    ap.add_argument("--output", default=DEFAULT_OUTPUT)
    ap.add_argument("--module", default="rcpack", help="Fortran module name")
    ap.add_argument("--check", action="store_true",
                    help="do not write; exit 1 if the output file differs")
    args = ap.parse_args(argv)
    try:
        with open(args.header, encoding="utf-8") as fh:
            h = parse_header(fh.read())
        text = generate(h, "include/" + os.path.basename(args.header), args.module)
    except HeaderError as e:
        print("gen_fortran.py: %s: %s" % (args.header, e), file=sys.stderr)
        return 1
    if args.check:
        try:
            with open(args.output, encoding="utf-8") as fh:
                old = fh.read()
        except OSError as e:
            print("gen_fortran.py: %s" % e, file=sys.stderr)
            return 1
        if old != text:
            sys.stdout.writelines(difflib.unified_diff(
                old.splitlines(True), text.splitlines(True), args.output, "generated"))
            print("gen_fortran.py: %s is out of date with %s; run python3 "
                  "capi/fortran/gen_fortran.py and commit the result" % (args.output, args.header),
                  file=sys.stderr)
            return 1
        return 0
    with open(args.output, "w", encoding="utf-8") as fh:
        fh.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
