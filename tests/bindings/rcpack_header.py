# SPDX-License-Identifier: MIT
"""The #define values and the struct fields of include/rcpack.h, read by the
Fortran generator's parser (python3 stdlib), for the tests of the Python
package that check it against the header."""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def constants_and_structs():
    """({name: value} of the constants, {struct: [field names]})."""
    sys.path.insert(0, os.path.join(ROOT, "capi", "fortran"))
    try:
        import gen_fortran
    finally:
        sys.path.pop(0)
    with open(os.path.join(ROOT, "include", "rcpack.h"), encoding="utf-8") as fh:
        h = gen_fortran.parse_header(fh.read())
    return {c.name: c.value for c in h.constants}, {name: [f[1] for f in fields] for name, fields, _ in h.structs}
