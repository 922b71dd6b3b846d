#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""CTest psd_doc_messages: every message that the reader gives for a bad
file of tests/data/psd (as rcpack_psd_tests prints them) appears in the
refusals table of docs/psd-files.md, word for word.
Usage: check_psd_doc.py RCPACK_PSD_TESTS docs/psd-files.md"""
import subprocess
import sys

prog, doc = sys.argv[1], sys.argv[2]
out = subprocess.run([prog, "--gtest_filter=PsdCorpus.BadVariantsAreRefusedNamingTheLine"], check=True,
                     capture_output=True, text=True).stdout
text = open(doc, encoding="utf-8").read()
rows = [line.split(None, 1) for line in out.splitlines() if line.startswith("bad_")]
if len(rows) < 10:
    sys.exit("expected at least 10 bad files, got %d" % len(rows))
missing = ["%s: %s" % (f, m) for f, m in rows if "| `%s`" % f not in text or m not in text]
if missing:
    sys.exit("docs/psd-files.md lacks (or words differently):\n  " + "\n  ".join(missing))
print("docs/psd-files.md has the messages of all %d bad files" % len(rows))
