#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Inserts `SPDX-License-Identifier: MIT` into every file that CTest
spdx_headers (check_spdx.py, which chooses the files) finds without it, as
a comment of the file's language on a line of its own:
  /* ... */  C (.c, .h: the style of the C sources and of the public header)
  // ...     C++ (.cpp, .hpp) and JavaScript (.cjs, a node shebang)
  # ...      Python, shell, CMake, Julia, .ci/ and other shebang scripts
  ! ...      Fortran (.f90)
as the first line, or after the first line where that is a shebang (#!),
and for Python after an encoding declaration on line 1 or 2 as well (PEP
263 wants it there). Idempotent: a file that has the line in its first 5
lines is left as it is. Every other byte of a file is kept (its line
endings, a UTF-8 byte-order mark). Generated files (check_spdx.GENERATED)
are left to their generators, and named.

Usage: add_spdx.py ROOT [--dry-run]"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_spdx  # noqa: E402  (the file list and the rules live there)

CODING = re.compile(rb"^[ \t\f]*#.*?coding[:=][ \t]*[-\w.]+")


def comment_for(rel, first_line):
    name = rel.rsplit("/", 1)[-1]
    if name.endswith((".c", ".h")):
        return "/* %s */" % check_spdx.TAG
    if name.endswith((".cpp", ".hpp", ".cjs")) or (first_line.startswith(b"#!") and b"node" in first_line):
        return "// %s" % check_spdx.TAG
    if name.endswith(".f90"):
        return "! %s" % check_spdx.TAG
    return "# %s" % check_spdx.TAG  # .py .sh .jl .cmake .cmake.in CMakeLists.txt .ci/ shebang scripts


def with_tag(rel, data):
    """data (bytes) with the comment inserted where it belongs."""
    bom = b"\xef\xbb\xbf" if data.startswith(b"\xef\xbb\xbf") else b""
    body = data[len(bom):]
    lines = body.splitlines(keepends=True)
    newline = b"\r\n" if lines and lines[0].endswith(b"\r\n") else b"\n"
    at = 0
    if lines and lines[0].startswith(b"#!"):
        at = 1
    if rel.endswith(".py"):
        for i in range(at, min(2, len(lines))):
            if CODING.match(lines[i]):
                at = i + 1
    if at > 0 and not lines[at - 1].endswith((b"\n", b"\r")):
        lines[at - 1] += newline  # a file of one line without its end of line
    line = comment_for(rel, lines[0] if lines else b"").encode("ascii") + newline
    return bom + b"".join(lines[:at]) + line + b"".join(lines[at:])


def main(argv):
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] != "--dry-run"):
        sys.exit(__doc__)
    root, dry = argv[1], len(argv) == 3
    files = check_spdx.listed_files(root)
    if files is None:
        sys.exit("%s is not a git work tree (or git is missing): no file list" % root)
    added, left, had = [], [], 0
    for rel in check_spdx.to_check(root, files):
        path = os.path.join(root, rel)
        if any(check_spdx.TAG in line for line in check_spdx.head(path)):
            had += 1
            continue
        if rel in check_spdx.GENERATED:
            left.append(rel)
            continue
        with open(path, "rb") as f:
            data = f.read()
        if not dry:
            mode = os.stat(path).st_mode
            with open(path, "wb") as f:
                f.write(with_tag(rel, data))
            os.chmod(path, mode)
        added.append(rel)
    for rel in added:
        print("%s %s" % ("would add:" if dry else "added:", rel))
    for rel in left:
        print("left to its generator %s: %s" % (check_spdx.GENERATED[rel], rel))
    print("%d files %s the line, %d had it, %d left to their generators"
          % (len(added), "would get" if dry else "got", had, len(left)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
