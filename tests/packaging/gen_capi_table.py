#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""docs/c-api.md's table of every function, generated from include/rcpack.h.

One row per function, in the header's order: its section (the header's
"==== N. Title" banners), its name, and the first sentence of the comment
before it, whole ("Eq. 24" and "e.g." do not end a sentence). Functions
declared one after another without a comment between share the comment
before the first of them. The table is written between
<!-- function-table --> and <!-- /function-table --> in the manual.

Usage:
  gen_capi_table.py [--header H] [--doc D]           rewrite the table in D
  gen_capi_table.py [--header H] [--doc D] --check   fail if D's table differs
                                                     (CTest capi_function_table)
  gen_capi_table.py --self-test                      the parser on small headers
H and D default to include/rcpack.h and docs/c-api.md of this checkout.
python3 standard library only.
"""
import argparse
import difflib
import os
import re
import sys

BEGIN, END = "<!-- function-table -->", "<!-- /function-table -->"
TABLE_HEAD = ("| section | function | contract (first sentence; the header has the rest) |\n"
              "|---|---|---|")
# Words after which a period does not end a sentence.
ABBREVIATIONS = ("Eq", "Eqs", "Fig", "Figs", "Ref", "Sec", "cf", "vs", "etc", "al", "e.g", "i.e", "approx")


class HeaderError(Exception):
    pass


def _clean_comment(body):
    """The text of a comment: the leading '*' of each continuation line
    dropped (not of the first line: "/* *lwork = ..." keeps its '*')."""
    lines = []
    for i, line in enumerate(body.split("\n")):
        line = line.strip()
        if i and line.startswith("*"):
            line = line[1:]
        lines.append(line.strip())
    return "\n".join(lines).strip()


def _items(text):
    """The header's top level, C view, in order: ("comment", text) and
    ("decl", text without comments, whitespace collapsed)."""
    # C view: drop what #ifdef __cplusplus guards (extern "C" { and its }).
    out, skip = [], 0
    for line in text.split("\n"):
        s = line.strip()
        if re.match(r"#\s*ifdef\s+__cplusplus\b", s):
            skip += 1
        elif skip and re.match(r"#\s*if", s):
            skip += 1
        elif skip and re.match(r"#\s*endif\b", s):
            skip -= 1
            line = ""
        if skip:
            line = ""
        out.append(line)
    text = "\n".join(out)
    items, pos, n = [], 0, len(text)
    while pos < n:
        m = re.compile(r"\s+").match(text, pos)
        if m:
            pos = m.end()
            continue
        if text.startswith("/*", pos):
            end = text.find("*/", pos + 2)
            if end < 0:
                raise HeaderError("unterminated comment")
            items.append(("comment", _clean_comment(text[pos + 2:end])))
            pos = end + 2
            continue
        if text.startswith("//", pos):
            end = text.find("\n", pos)
            end = n if end < 0 else end
            items.append(("comment", text[pos + 2:end].strip()))
            pos = end
            continue
        if text.startswith("#", pos):  # a directive, with its continuation lines
            while True:
                nl = text.find("\n", pos)
                nl = n if nl < 0 else nl
                cont = text[pos:nl].rstrip().endswith("\\")
                pos = nl + 1
                if not cont or nl >= n:
                    break
            continue
        # A declaration up to ';' at brace depth 0; comments inside are dropped.
        depth, chunk, start = 0, [], pos
        while pos < n:
            if text.startswith("/*", pos):
                end = text.find("*/", pos + 2)
                if end < 0:
                    raise HeaderError("unterminated comment")
                chunk.append(" ")
                pos = end + 2
                continue
            if text.startswith("//", pos):
                end = text.find("\n", pos)
                pos = n if end < 0 else end
                continue
            c = text[pos]
            pos += 1
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
            elif c == ";" and depth == 0:
                break
            chunk.append(c)
        else:
            raise HeaderError("declaration without ';': %s" % " ".join(text[start:start + 60].split()))
        items.append(("decl", " ".join("".join(chunk).split())))
    return items


def first_sentence(doc):
    text = " ".join(doc.split())
    for m in re.finditer(r"\.(?=\s|$)", text):
        before = text[:m.start()]
        if before.endswith("."):  # an ellipsis
            continue
        word = re.search(r"(?:^|[\s(\[])([\w.]+)$", before)
        if word and word.group(1) in ABBREVIATIONS:
            continue
        return text[:m.end()]
    return text


def parse(header_text):
    """[(section, function, summary)] in the header's order."""
    rows = []
    section = None
    doc = None          # the comment that applies to the next declaration
    last = None         # kind of the previous item: "comment", "function" or "other"
    for kind, text in _items(header_text):
        if kind == "comment":
            banner = re.match(r"=+\s*(\d+\.\s.*?)\s*(?:\([^)]*\))?\s*=*\s*(?:\n|$)", text)
            if banner:
                section, doc, last = banner.group(1).strip(), None, "banner"
            else:
                doc, last = text, "comment"
            continue
        fm = None
        if not re.match(r"(typedef|enum|struct\s+\w+\s*\{)\b", text):
            fm = re.match(r"[\w\s*]*?\b(rcp_\w+)\s*\((.*)\)$", text)
        if not fm:
            if re.search(r"\brcp_\w+\s*\(", text) and not text.startswith("typedef"):
                raise HeaderError("cannot read the declaration '%s'" % text[:80])
            doc, last = None, "other"
            continue
        name = fm.group(1)
        if last not in ("comment", "function") or not doc:
            raise HeaderError("%s has no comment before it (the table takes its first sentence)" % name)
        if section is None:
            raise HeaderError("%s comes before the first '==== N. Title' section banner" % name)
        summary = first_sentence(doc)
        if not summary:
            raise HeaderError("%s: its comment is empty" % name)
        rows.append((section, name, summary))
        last = "function"
    if not rows:
        raise HeaderError("no function found")
    names = [r[1] for r in rows]
    dup = sorted({x for x in names if names.count(x) > 1})
    if dup:
        raise HeaderError("declared twice: %s" % ", ".join(dup))
    return rows


def table(rows):
    cell = lambda s: s.replace("|", "\\|")
    return "\n".join([TABLE_HEAD] + ["| %s | `%s` | %s |" % (cell(s), f, cell(t)) for s, f, t in rows])


def splice(doc_text, tab):
    if doc_text.count(BEGIN) != 1 or doc_text.count(END) != 1 or doc_text.index(BEGIN) > doc_text.index(END):
        raise HeaderError("the manual needs one %s ... %s section" % (BEGIN, END))
    head, rest = doc_text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return head + BEGIN + "\n" + tab + "\n" + END + tail


def self_test():
    header = r'''
#ifndef X_H
#define X_H
#define RCPACK_A 1  /* rcp_not_a_function(x) in a comment */
#ifdef __cplusplus
extern "C" {
#endif
/* ==== 1. First part (docs/x.md, "First") ====
 *
 * The section's preamble. */
/* Opaque. */
typedef struct rcp_t rcp_t;
/* The n rods of Eq. 24, L_i = F^-1(x), i = 1..n, e.g. ten. Next sentence. */
int rcp_one(rcp_t *t,
            int64_t n);
/* Kind or unit (a | b); NULL out of range. More. */
const char *rcp_two(int k);
const char *rcp_three(int u);
enum { RCP_X = 0 /* not a function */ };
/* ==== 2. Second part ===
 */
/* A width, sqrt(ln(d43/d32)). sigma == 0 is lowercase after the period. */
double rcp_four(double sigma);
/* *out = a width: the pointer's star stays,
 * and so does *this one. */
int rcp_five(double *out);
#ifdef __cplusplus
}
#endif
#endif
'''
    want = [("1. First part", "rcp_one", "The n rods of Eq. 24, L_i = F^-1(x), i = 1..n, e.g. ten."),
            ("1. First part", "rcp_two", "Kind or unit (a | b); NULL out of range."),
            ("1. First part", "rcp_three", "Kind or unit (a | b); NULL out of range."),
            ("2. Second part", "rcp_four", "A width, sqrt(ln(d43/d32))."),
            ("2. Second part", "rcp_five", "*out = a width: the pointer's star stays, and so does *this one.")]
    problems = []
    got = parse(header)
    if got != want:
        problems.append("self-test: parsed\n  %s\nwanted\n  %s" % (got, want))
    if "(a \\| b)" not in table(got):
        problems.append("self-test: '|' not escaped in the table")
    for bad, why in (("/* ==== 1. A ==== */\nint rcp_x(void);\n", "no comment"),
                     ("/* ==== 1. A ==== */\n/* X. */\ntypedef int t;\nint rcp_x(void);\n", "no comment"),
                     ("/* X. */\nint rcp_x(void);\n", "section banner"),
                     ("/* ==== 1. A ==== */\n/* X. */\nint rcp_x(void);\n/* Y. */\nint rcp_x(void);\n", "twice")):
        try:
            parse(bad)
            problems.append("self-test: %r was accepted (wanted: %s)" % (bad, why))
        except HeaderError as e:
            if why not in str(e):
                problems.append("self-test: %r: %s (wanted: %s)" % (bad, e, why))
            else:
                print("self-test: refused as it should be: %s" % e)
    doc = "a\n%s\nold\n%s\nb\n" % (BEGIN, END)
    if splice(doc, "T") != "a\n%s\nT\n%s\nb\n" % (BEGIN, END):
        problems.append("self-test: splice")
    return problems


def main():
    top = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--header", default=os.path.join(top, "include", "rcpack.h"))
    ap.add_argument("--doc", default=os.path.join(top, "docs", "c-api.md"))
    ap.add_argument("--check", action="store_true", help="fail if the manual's table differs; write nothing")
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        problems = self_test()
        for p in problems:
            print(p)
        print("self-test: %s" % ("FAILED" if problems else "passed"))
        return 1 if problems else 0
    try:
        with open(args.header, encoding="utf-8") as fh:
            rows = parse(fh.read())
        with open(args.doc, encoding="utf-8") as fh:
            old = fh.read()
        new = splice(old, table(rows))
    except HeaderError as e:
        print("gen_capi_table.py: %s" % e)
        return 1
    if args.check:
        if new != old:
            sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True),
                                                       args.doc, "generated from " + args.header))
            print("\nthe function table of %s differs from %s; regenerate with:\n  python3 %s --header %s --doc %s"
                  % (args.doc, args.header, os.path.abspath(__file__), args.header, args.doc))
            return 1
        print("the function table of %s matches %s (%d functions)" % (args.doc, args.header, len(rows)))
        return 0
    if new != old:
        with open(args.doc, "w", encoding="utf-8") as fh:
            fh.write(new)
    print("%s: %d functions, %s" % (args.doc, len(rows), "rewritten" if new != old else "unchanged"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
