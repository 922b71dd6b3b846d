#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest spdx_headers: every source, header, script and CMake file of the
tree that we wrote says its license, `SPDX-License-Identifier: MIT`, in its
first 5 lines (LICENSE; NOTICE for the terms of a build with GSL).

The files: those git lists (tracked, and untracked but not ignored, so that
a new file fails before it is committed) whose name ends in .c .h .cpp .hpp
.py .sh .jl .f90 .cjs .cmake .cmake.in, named CMakeLists.txt, under .ci/, or
starting with a shebang (#!). Exempt, as data or the output of a program:
EXEMPT below (the corpora of tests/data/ and tests/fuzz/, the ABI baseline,
the results of bench/, the figures of docs/, setuptools' egg-info); a code
file inside tests/data/ (make_corpus.py) is still checked. A generated
source (GENERATED: the Fortran module) is checked too: its generator must
write the line. tests/packaging/add_spdx.py inserts the line where it lacks.

Usage: check_spdx.py ROOT | --self-test WORKDIR (a scratch git tree: a file
without the line must be named, one with it and a data file must pass)"""
import fnmatch
import os
import shutil
import subprocess
import sys

TAG = "SPDX-License-Identifier: MIT"
HEAD_LINES = 5
EXTENSIONS = (".c", ".h", ".cpp", ".hpp", ".py", ".sh", ".jl", ".f90", ".cjs", ".cmake", ".cmake.in")
NAMES = ("CMakeLists.txt",)
EXEMPT = ("tests/data/*", "tests/fuzz/corpus_*/*", "tests/fuzz/regressions/*", "abi/*.abi",
          "bench/results/*", "docs/figures/*", "python/rcpack.egg-info/*")
# Written by a program: the line comes from the program (add_spdx.py leaves
# these alone; their up-to-date tests would fail on an edited copy).
GENERATED = {"capi/fortran/rcpack.f90": "capi/fortran/gen_fortran.py"}


def listed_files(root):
    """The paths git lists under root (relative, '/'-separated), or None
    where root is not a git work tree or git is missing."""
    try:
        p = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    except OSError:
        return None
    if p.returncode != 0:
        return None
    return sorted(set(f for f in p.stdout.decode("utf-8", "surrogateescape").split("\0") if f))


def is_code_name(rel):
    name = rel.rsplit("/", 1)[-1]
    return name.endswith(EXTENSIONS) or name in NAMES or rel.startswith(".ci/")


def is_exempt(rel):
    return any(fnmatch.fnmatchcase(rel, pattern) for pattern in EXEMPT)


def head(path, n=HEAD_LINES):
    """The first n lines of a file as text (undecodable bytes replaced)."""
    with open(path, "rb") as f:
        lines = []
        for _ in range(n):
            line = f.readline()
            if not line:
                break
            lines.append(line.decode("utf-8", "replace"))
    return lines


def to_check(root, files):
    """The files of the list that must carry the line: code by name
    anywhere (also inside an exempt folder), and anything else with a
    shebang outside the exempt folders."""
    out = []
    for rel in files:
        path = os.path.join(root, rel)
        if not os.path.isfile(path) or os.path.islink(path):
            continue  # deleted in the work tree, or a link to a file listed itself
        if is_code_name(rel):
            out.append(rel)
        elif not is_exempt(rel):
            with open(path, "rb") as f:
                if f.read(2) == b"#!":
                    out.append(rel)
    return out


def check(root):
    files = listed_files(root)
    if files is None:
        print("skipped: %s is not a git work tree (or git is missing): no file list" % root)
        return []
    checked = to_check(root, files)
    problems = []
    for rel in checked:
        if not any(TAG in line for line in head(os.path.join(root, rel))):
            hint = " (its generator %s must write it)" % GENERATED[rel] if rel in GENERATED else ""
            problems.append("%s: no '%s' in its first %d lines%s" % (rel, TAG, HEAD_LINES, hint))
    if problems:
        problems.append("%d of %d files lack the line; python3 tests/packaging/add_spdx.py %s inserts it"
                        % (len(problems), len(checked), root))
    else:
        print("%d files checked, each says %s" % (len(checked), TAG))
    return problems


def self_test(work):
    """A scratch git tree: with a C file, a script and a CMake file that
    have the line, a data file and a fuzz input that need none, and then
    one file without it: the first must pass, the second fail naming the
    file and nothing else."""
    work = os.path.join(work, "tree")
    shutil.rmtree(work, ignore_errors=True)  # this folder is the self-test's own
    os.makedirs(os.path.join(work, "tests", "data"), exist_ok=True)
    os.makedirs(os.path.join(work, "tests", "fuzz", "corpus_x"), exist_ok=True)
    if subprocess.run(["git", "init", "-q", work], stdout=subprocess.PIPE, stderr=subprocess.STDOUT).returncode:
        return ["self-test: git init failed in %s" % work]
    files = {
        "a.c": "/* SPDX-License-Identifier: MIT */\nint a;\n",
        "run": "#!/bin/sh\n# SPDX-License-Identifier: MIT\necho\n",
        "CMakeLists.txt": "# SPDX-License-Identifier: MIT\nproject(x)\n",
        "tests/data/table.csv": "size,volume\n1,1\n",
        "tests/fuzz/corpus_x/0123": "#!not a script\n",
    }
    for rel, text in files.items():
        with open(os.path.join(work, rel), "w") as f:
            f.write(text)
    got = check(work)
    if got:
        return ["self-test: a tree where every file has the line failed: %s" % got]
    print("self-test: a tree with the line everywhere passes")
    bad = "tests/data/make.py"  # code inside a data folder is still checked
    with open(os.path.join(work, bad), "w") as f:
        f.write("#!/usr/bin/env python3\n\"\"\"Makes the table.\"\"\"\n# License: MIT, see LICENSE\n")
    got = check(work)
    if len(got) != 2 or not got[0].startswith(bad + ":"):
        return ["self-test: %s lacks the line, expected it named (and only it), got %s" % (bad, got)]
    print("self-test: the file without the line is named: %s" % got[0])
    return []


if __name__ == "__main__":
    if len(sys.argv) != 3 and not (len(sys.argv) == 2 and sys.argv[1] != "--self-test"):
        sys.exit(__doc__)
    problems = self_test(sys.argv[2]) if sys.argv[1] == "--self-test" else check(sys.argv[1])
    for p in problems:
        print(p)
    sys.exit(1 if problems else 0)
