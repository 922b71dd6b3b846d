#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The manual's bad-input table (docs/c-api.md, between <!-- bad-input-table -->
and <!-- /bad-input-table -->) must equal what the test program prints with
--markdown. Usage: check_bad_input_table.py TEST_PROGRAM docs/c-api.md"""
import subprocess, sys
prog, doc = sys.argv[1], sys.argv[2]
want = subprocess.run([prog, "--markdown"], check=True, capture_output=True, text=True).stdout.strip()
text = open(doc, encoding="utf-8").read()
try:
    got = text.split("<!-- bad-input-table -->", 1)[1].split("<!-- /bad-input-table -->", 1)[0].strip()
except IndexError:
    sys.exit("%s has no <!-- bad-input-table --> section" % doc)
if got != want:
    sys.exit("the bad-input table of %s differs from tests/api/test_bad_input.cpp; regenerate with:\n  %s --markdown"
             % (doc, prog))
print("the bad-input table of %s matches the tested rows" % doc)
