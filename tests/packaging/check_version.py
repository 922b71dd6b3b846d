#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest version_consistent: the version of rcpack is written in five
places, and they say one version:
  CMakeLists.txt        project(rcpack VERSION X.Y.Z ...): the library's
                        file name, SONAME, rcpack.pc and the CMake package
  include/rcpack.h      RCPACK_VERSION_MAJOR, _MINOR, _PATCH (what
                        rcp_version returns, and the Fortran and Julia
                        constants, which their own tests compare with it)
  python/pyproject.toml version = "X.Y.Z" of [project]
  CITATION.cff          version: X.Y.Z (the software as cited)
  CHANGELOG.md          the newest version heading, "## X.Y.Z"
The CHANGELOG's rule: its headings (##) are versions, newest first, and the
first of them may instead be "Unreleased" (the changes made since the
newest release; a release renames it to the new version and raises the
other four places with it). So the newest version heading is the version of
the tree, and "Unreleased" anywhere but first is an error.

Usage: check_version.py ROOT | --self-test WORKDIR (a consistent set of the
five files passes; each file changed alone must fail, naming it)"""
import os
import re
import shutil
import sys

VERSION = r"(\d+\.\d+\.\d+)"


def read(root, rel):
    with open(os.path.join(root, rel), encoding="utf-8") as f:
        return f.read()


def from_cmake(text):
    m = re.search(r"^\s*project\s*\(\s*rcpack\b[^)]*?\bVERSION\s+" + VERSION, text, re.M | re.I)
    return m.group(1) if m else None


def from_header(text):
    parts = []
    for part in ("MAJOR", "MINOR", "PATCH"):
        m = re.search(r"^\s*#\s*define\s+RCPACK_VERSION_%s\s+(\d+)\s*$" % part, text, re.M)
        if not m:
            return None
        parts.append(m.group(1))
    return ".".join(parts)


def from_pyproject(text):
    m = re.search(r"^\[project\]\s*$(.*?)(?=^\[|\Z)", text, re.M | re.S)
    v = m and re.search(r"^version\s*=\s*[\"']" + VERSION + r"[\"']\s*$", m.group(1), re.M)
    return v.group(1) if v else None


def from_citation(text):
    m = re.search(r"^version:\s*[\"']?" + VERSION + r"[\"']?\s*(#.*)?$", text, re.M)  # top level: no indent
    return m.group(1) if m else None


def from_changelog(text):
    """(version, None) from the newest version heading, or (None, why)."""
    versions = []
    for i, h in enumerate(re.findall(r"^##\s+(.*?)\s*$", text, re.M)):
        if re.fullmatch(r"\[?unreleased\]?", h, re.I):
            if i != 0:
                return None, "'## %s' is heading number %d: it goes first, above the newest release" % (h, i + 1)
            continue
        m = re.fullmatch(r"\[?v?" + VERSION + r"\]?(\s.*)?", h)
        if not m:
            return None, "heading '## %s' is neither a version nor 'Unreleased'" % h
        versions.append(m.group(1))
    if not versions:
        return None, "no version heading ('## X.Y.Z')"
    return versions[0], None


SOURCES = (("CMakeLists.txt", "project(rcpack VERSION ...)", from_cmake),
           ("include/rcpack.h", "RCPACK_VERSION_MAJOR/MINOR/PATCH", from_header),
           ("python/pyproject.toml", "[project] version", from_pyproject),
           ("CITATION.cff", "version:", from_citation))


def check(root):
    found, problems = {}, []
    for rel, what, parse in SOURCES:
        try:
            v = parse(read(root, rel))
        except OSError as e:
            problems.append("%s: cannot be read (%s)" % (rel, e.strerror))
            continue
        if v is None:
            problems.append("%s: no %s found" % (rel, what))
        else:
            found[rel] = v
    try:
        v, why = from_changelog(read(root, "CHANGELOG.md"))
        if v is None:
            problems.append("CHANGELOG.md: %s" % why)
        else:
            found["CHANGELOG.md"] = v
    except OSError as e:
        problems.append("CHANGELOG.md: cannot be read (%s)" % e.strerror)
    # The odd ones out are named: those that differ from the version most
    # files say (all of them where no version has a majority).
    counts = {}
    for v in found.values():
        counts[v] = counts.get(v, 0) + 1
    if len(counts) > 1:
        top = max(counts.values())
        majority = [v for v, c in counts.items() if c == top]
        common = majority[0] if len(majority) == 1 and top > len(found) / 2 else None
        for rel, v in found.items():
            if v != common:
                others = ", ".join("%s %s" % (r, w) for r, w in found.items() if r != rel)
                problems.append("%s says %s; the others: %s" % (rel, v, others))
    if not problems:
        print("version %s in %s" % (found["CMakeLists.txt"], ", ".join(found)))
    return problems


def self_test(work):
    good = {
        "CMakeLists.txt": "cmake_minimum_required(VERSION 3.21)\nproject(rcpack VERSION 2.3.4 LANGUAGES CXX)\n",
        "include/rcpack.h": "#define RCPACK_VERSION_MAJOR 2\n#define RCPACK_VERSION_MINOR 3\n#define RCPACK_VERSION_PATCH 4\n",
        "python/pyproject.toml": "[build-system]\nrequires = [\"setuptools>=61\"]\n\n[project]\nname = \"rcpack\"\nversion = \"2.3.4\"\n",
        "CITATION.cff": "cff-version: 1.2.0\ntitle: \"rcpack\"\nversion: \"2.3.4\"\nreferences:\n  - version: \"9.9.9\"\n",
        "CHANGELOG.md": "# Changelog\n\n## Unreleased\n\n- x\n\n## 2.3.4\n\n- y\n\n## 2.3.3\n",
    }
    # (name, file, its text): each must fail, naming the file.
    bad = [("cmake", "CMakeLists.txt", good["CMakeLists.txt"].replace("2.3.4", "2.3.5")),
           ("header", "include/rcpack.h", good["include/rcpack.h"].replace("MINOR 3", "MINOR 4")),
           ("pyproject", "python/pyproject.toml", good["python/pyproject.toml"].replace('"2.3.4"', '"2.4.0"')),
           ("citation", "CITATION.cff", good["CITATION.cff"].replace('version: "2.3.4"', 'version: "2.3.3"')),
           ("changelog-newest", "CHANGELOG.md", good["CHANGELOG.md"].replace("## 2.3.4", "## 2.3.5")),
           ("changelog-unreleased-below", "CHANGELOG.md",
            "# Changelog\n\n## 2.3.4\n\n## Unreleased\n\n## 2.3.3\n"),
           ("changelog-none", "CHANGELOG.md", "# Changelog\n\n## Unreleased\n")]
    cases = [("fine", None, None),
             ("fine-no-unreleased", "CHANGELOG.md", "# Changelog\n\n## 2.3.4 (2026-01-02)\n\n## 2.3.3\n")] + bad
    for name, rel, text in cases:
        root = os.path.join(work, name)
        shutil.rmtree(root, ignore_errors=True)  # the self-test's own folder
        for f, t in good.items():
            os.makedirs(os.path.dirname(os.path.join(root, f)), exist_ok=True)
            with open(os.path.join(root, f), "w", encoding="utf-8") as out:
                out.write(text if f == rel else t)
        got = check(root)
        if name.startswith("fine"):
            if got:
                return ["self-test %s: expected no failure, got %s" % (name, got)]
            print("self-test %s: passes" % name)
        else:
            if not any(p.startswith(rel) for p in got):
                return ["self-test %s: expected a failure naming %s, got %s" % (name, rel, got or "none")]
            print("self-test %s: %s" % (name, got[0]))
    return []


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3) or (len(sys.argv) == 3) != (sys.argv[1] == "--self-test"):
        sys.exit(__doc__)
    problems = self_test(sys.argv[2]) if sys.argv[1] == "--self-test" else check(sys.argv[1])
    for p in problems:
        print(p)
    sys.exit(1 if problems else 0)
