#!/usr/bin/env python3
"""The README's bad-input table (between <!-- bad-input-table --> and
<!-- /bad-input-table -->) must equal what the test program prints with
--markdown. Usage: check_bad_input_table.py TEST_PROGRAM README.md"""
import subprocess, sys
prog, readme = sys.argv[1], sys.argv[2]
want = subprocess.run([prog, "--markdown"], check=True, capture_output=True, text=True).stdout.strip()
text = open(readme).read()
try:
    got = text.split("<!-- bad-input-table -->", 1)[1].split("<!-- /bad-input-table -->", 1)[0].strip()
except IndexError:
    sys.exit("README.md has no <!-- bad-input-table --> section")
if got != want:
    sys.exit("README bad-input table differs from tests/api/test_bad_input.cpp; regenerate with:\n  %s --markdown" % prog)
print("README bad-input table matches the tested rows")
