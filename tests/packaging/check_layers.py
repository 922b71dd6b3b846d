#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest libsrc_layers: the folders of libsrc/ are layered as libsrc/README.md
says (its table: layer, folder(s)). A folder may include its own headers and
those of a lower layer, never one of its own layer or above; every source
lives in a listed folder; every include names a file that exists.
Usage: check_layers.py LIBSRC_DIR | --self-test WORKDIR (a tree going up,
one going sideways and one that is fine: the first two must fail)"""
import os
import re
import sys


def check(root):
    layer = {}
    for line in open(os.path.join(root, "README.md"), encoding="utf-8"):
        m = re.match(r"\|\s*(\d+)\s*\|(.*?)\|", line)
        if m:
            for folder in re.findall(r"`([a-z0-9_]+)/`", m.group(2)):
                layer[folder] = int(m.group(1))
    if len(layer) < 2:
        return ["libsrc/README.md: no layer table found"]
    problems = []
    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
    for dirpath, dirnames, filenames in os.walk(root):
        for name in filenames:
            if not name.endswith((".cpp", ".hpp", ".h", ".cc")):
                continue
            path = os.path.join(dirpath, name)
            rel = os.path.relpath(path, root)
            folder = rel.split(os.sep)[0] if os.sep in rel else None
            if folder not in layer:
                problems.append("%s: not in a folder of the layer table" % rel)
                continue
            for target in include.findall(open(path, encoding="utf-8").read()):
                tfolder = target.split("/")[0] if "/" in target else None
                if tfolder not in layer:
                    problems.append("%s includes \"%s\": not a path from the include root libsrc/" % (rel, target))
                elif not os.path.exists(os.path.join(root, target)):
                    problems.append("%s includes \"%s\", which does not exist" % (rel, target))
                elif tfolder != folder and layer[tfolder] >= layer[folder]:
                    problems.append("%s (layer %d) includes %s (layer %d): a folder uses only those below it"
                                    % (rel, layer[folder], target, layer[tfolder]))
    if not problems:
        print("libsrc: %d folders in %d layers, every include goes down" % (len(layer), len(set(layer.values()))))
    return problems


def self_test(work):
    table = "| 0 | `low/` | a |\n| 1 | `high/`, `side/` | b |\n"
    cases = {"fine": ("high/x.cpp", "low/a.hpp"), "up": ("low/a.cpp", "high/x.hpp"),
             "sideways": ("side/y.cpp", "high/x.hpp")}
    for name, (src, inc) in cases.items():
        root = os.path.join(work, name)
        for d in ("low", "high", "side"):
            os.makedirs(os.path.join(root, d), exist_ok=True)
        open(os.path.join(root, "README.md"), "w").write(table)
        for f in ("low/a.hpp", "high/x.hpp"):
            open(os.path.join(root, f), "w").write("#pragma once\n")
        open(os.path.join(root, src), "w").write('#include "%s"\n' % inc)
        got = check(root)
        if bool(got) != (name != "fine"):
            return ["self-test %s: expected %s, got %s" % (name, "a failure" if name != "fine" else "none", got)]
        print("self-test %s: %s" % (name, got[0] if got else "passes"))
    return []


problems = self_test(sys.argv[2]) if sys.argv[1] == "--self-test" else check(sys.argv[1])
for p in problems:
    print(p)
sys.exit(1 if problems else 0)
