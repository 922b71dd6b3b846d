#!/usr/bin/env python3
"""Writes the size-distribution export corpus of this folder (Python 3
standard library only). Run from anywhere: python3 make_corpus.py

Two distributions, each written once as a plain three-column table (the
"twin": lower, upper, volume %) and then in the styles of particle-sizing
software, so that every styled file must give the twin's classes:

  - a laser-diffraction result: 60 log-spaced classes from 0.1 to 1000 um,
    a bimodal powder (35% of the volume about 3 um, 65% about 80 um);
  - a sieve analysis of a concrete aggregate on the EN 933-2 sieves from
    0.063 to 63 mm.

Values are integers of hundredths of a percent, so every style prints the
same decimal numbers (cumulative columns are exact sums of class values).
The styles follow the conventions of the instruments' text exports
(metadata above a header, their column names, separators, decimal marks,
order of rows, units); they are made here, not copied from any instrument.
Files named bad_* are malformed or ambiguous variants that must be refused
with a one-line message naming a line; files named plain_* are the twins.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, text, bom=False, crlf=False):
    if crlf:
        text = text.replace("\n", "\r\n")
    data = text.encode("utf-8")
    if bom:
        data = b"\xef\xbb\xbf" + data
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def hundredths(weights):
    """Integers summing to 10000 in proportion to weights (largest remainder)."""
    total = sum(weights)
    raw = [10000.0 * w / total for w in weights]
    out = [int(math.floor(r)) for r in raw]
    for i in sorted(range(len(raw)), key=lambda i: out[i] - raw[i])[: 10000 - sum(out)]:
        out[i] += 1
    return out


def pct(h):
    return "%d.%02d" % (h // 100, h % 100)


def comma(s):
    return s.replace(".", ",")


def ncdf(x):
    return 0.5 * math.erfc(-x / math.sqrt(2.0))


# ---- The laser-diffraction result -------------------------------------------
N = 60
EDGES = ["%.4g" % (0.1 * 10 ** (4.0 * k / N)) for k in range(N + 1)]
EDGES[0], EDGES[-1] = "0.1", "1000"


def mass_below(d):
    return 0.35 * ncdf(math.log(d / 3.0) / 0.6) + 0.65 * ncdf(math.log(d / 80.0) / 0.7)


E = [float(e) for e in EDGES]
CLASS = hundredths([mass_below(E[k + 1]) - mass_below(E[k]) for k in range(N)])
UNDER = [sum(CLASS[:k]) for k in range(N + 1)]  # cumulative at each edge, hundredths

plain = "# The laser-diffraction test distribution as a plain table (twin of the styled files).\n"
plain += "lower_um,upper_um,volume_percent\n"
plain += "".join("%s,%s,%s\n" % (EDGES[k], EDGES[k + 1], pct(CLASS[k])) for k in range(N))
write("plain_laser.csv", plain)

# Malvern Mastersizer style: tab separated, a block of "Key:<TAB>value"
# metadata, one row per class with both edges, UTF-8 BOM and CRLF.
t = "Sample Name:\tPowder B-17 average\n"
t += "SOP Name:\tdry powder 2 bar\n"
t += "Measurement Date and Time:\t15/12/2026 09:12:44\n"
t += "Result Units:\tVolume\n"
t += "Obscuration:\t4.81\n"
t += "\n"
t += "Size Low (\u00b5m)\tSize High (\u00b5m)\tVolume In %\n"
t += "".join("%s\t%s\t%s\n" % (EDGES[k], EDGES[k + 1], pct(CLASS[k])) for k in range(N))
write("mastersizer_classes.txt", t, bom=True, crlf=True)

# Horiba LA style: comma separated, a few metadata lines, diameter with the
# frequency q(%) and the cumulative undersize, rows fine to coarse.
t = "Sample ID,B-17\n"
t += "Refractive index,1.60-0.01i\n"
t += "Distribution base,Volume\n"
t += "Diameter(\u00b5m),q(%),Undersize(%)\n"
t += "".join("%s,%s,%s\n" % (EDGES[k], pct(CLASS[k - 1]) if k else "0.00", pct(UNDER[k])) for k in range(N + 1))
write("horiba_la_undersize.csv", t)

# Sympatec HELOS style: blank-aligned columns x0/um, Q3/%, q3lg (a
# density, ignored), header words as the software prints them.
t = "HELOS (H1234) & RODOS, R5: 0.5/4.5...875um\n"
t += "Trigger condition: ch. 12 >= 0.2%\n"
t += "\n"
t += "    x0/\u00b5m      Q3/%     q3lg\n"
for k in range(N + 1):
    t += "%10s %9s %8.3f\n" % (EDGES[k], pct(UNDER[k]), 0.0)
write("sympatec_helos_q3.txt", t)

# Microtrac style: semicolon separated with decimal commas (a German
# locale), rows from coarse to fine, %Chan (per channel) and %Pass.
t = "Microtrac S3500;Serial 7A-113\n"
t += "Title;Powder B-17\n"
t += "Size(\u00b5m);%Chan;%Pass\n"
for k in range(N, -1, -1):
    t += "%s;%s;%s\n" % (comma(EDGES[k]), comma(pct(CLASS[k - 1]) if k else "0.00"), comma(pct(UNDER[k])))
write("microtrac_pass.csv", t)

# Cumulative oversize as fractions, sizes in nm, tab separated, coarse first.
t = "Size [nm]\tCumulative oversize\n"
for k in range(N, -1, -1):
    nm = "%.6g" % (float(EDGES[k]) * 1000.0)
    t += "%s\t%.4f\n" % (nm, (10000 - UNDER[k]) / 10000.0)
write("oversize_fraction_nm.tsv", t)

# Class fractions summing to 1 instead of percent, quoted fields, trailing
# separators, blank lines between rows.
t = "\"From (um)\",\"To (um)\",\"Fraction\",\n"
for k in range(N):
    t += "\"%s\",\"%s\",\"%.4f\",\n" % (EDGES[k], EDGES[k + 1], CLASS[k] / 10000.0)
    if k % 10 == 9:
        t += "\n"
write("fractions_quoted.csv", t)

# ---- The sieve analysis ------------------------------------------------------
SIEVES = ["0.063", "0.125", "0.25", "0.5", "1", "2", "4", "8", "16", "31.5", "63"]
RETAINED = [0, 180, 420, 910, 1270, 1390, 1180, 1460, 1750, 1440, 0]  # hundredths of % on each sieve
# Retained on sieve k: the class [SIEVES[k], SIEVES[k+1]]; nothing on 63 mm
# (all passes) and nothing passes 0.063 mm (a washed aggregate).
RETAINED[0] = 10000 - sum(RETAINED)
PASSING = [sum(RETAINED[:k]) for k in range(len(SIEVES))]  # passing sieve k, hundredths
assert PASSING[0] == 0 and PASSING[-1] + RETAINED[-1] == 10000 and RETAINED[-1] == 0

um = ["%g" % (float(s) * 1000.0) for s in SIEVES]
plain = "# The sieve analysis as a plain table in micrometres (twin of the sieve files).\n"
plain += "lower_um,upper_um,mass_percent\n"
plain += "".join("%s,%s,%s\n" % (um[k], um[k + 1], pct(RETAINED[k])) for k in range(len(SIEVES) - 1))
write("plain_sieve.csv", plain)

# EN 933-1 style (a European laboratory sheet): semicolons, decimal commas,
# sizes in mm, coarse to fine, mass and percent retained, cumulative passing.
DRY = 2500.0
t = "Sieve analysis EN 933-1;Sample 26-0412 gravel 0/63\n"
t += "Dry mass (g):;2500,0\n"
t += "Sieve size (mm);Retained (g);Retained (%);Cumulative passing (%)\n"
for k in range(len(SIEVES) - 1, -1, -1):
    g = "%.1f" % (DRY * RETAINED[k] / 10000.0)
    t += "%s;%s;%s;%s\n" % (comma(SIEVES[k]), comma(g), comma(pct(RETAINED[k])), comma(pct(PASSING[k])))
write("sieve_en933_passing.csv", t)

# ASTM C136 style: comma separated, opening in mm, individual and
# cumulative percent retained (the oversize), fine to coarse.
t = "ASTM C136 sieve analysis,coarse aggregate\n"
t += "Opening (mm),Individual retained (%),Cumulative retained (%)\n"
for k in range(len(SIEVES)):
    t += "%s,%s,%s\n" % (SIEVES[k], pct(RETAINED[k]), pct(10000 - PASSING[k]))
write("astm_c136_retained.csv", t)

# ---- Bad and ambiguous variants ---------------------------------------------
rows = "".join("%s,%s\n" % (EDGES[k], pct(CLASS[k])) for k in range(N))
write("bad_size_volume_ambiguous.csv", "Size (\u00b5m),Volume (%)\n" + rows)
write("bad_no_header_two_columns.csv", rows)
t = "Diameter(um),Undersize(%)\n" + "".join(
    "%s,%s\n" % (EDGES[k], pct(UNDER[k] if k != 30 else UNDER[k] - 300)) for k in range(N + 1))
write("bad_cumulative_falls.csv", t)
t = "lower_um,upper_um,volume_percent\n" + "".join(
    "%s,%s,%s\n" % (EDGES[k], EDGES[k + 1], pct(CLASS[k] if k != 40 else CLASS[k] // 4)) for k in range(N))
write("bad_sum.csv", t)
t = "Sieve size (mm);Cumulative passing (%)\n" + "".join(
    "%s;%s\n" % (comma(SIEVES[k]), comma(pct(PASSING[k] + (210 if k < len(SIEVES) - 1 else 0))))
    for k in range(len(SIEVES) - 1, -1, -1))
write("bad_fines_below_smallest_sieve.csv", t)
t = "size_um,passing_percent\n" + "".join(
    "%s,%s\n" % (comma(EDGES[k]), comma(pct(UNDER[k]))) for k in range(N + 1))
write("bad_decimal_comma_with_comma_separator.csv", t)
t = "lower_um,upper_um,volume_percent\n" + "".join(
    "%s,%s,%s\n" % (EDGES[k], EDGES[k + 1], pct(CLASS[k]) if k != 7 else "n/a") for k in range(N))
write("bad_text_in_data.csv", t)
write("bad_mesh.csv", "Mesh,% passing\n" + "".join("%d,%s\n" % (m, p) for m, p in
                                                    ((400, "0.00"), (200, "12.50"), (100, "48.00"), (50, "100.00"))))
t = "Lower (mm),Upper (\u00b5m),Volume %\n" + "".join(
    "%s,%s,%s\n" % (EDGES[k], EDGES[k + 1], pct(CLASS[k])) for k in range(N))
write("bad_units_disagree.csv", t)
t = "lower_um,upper_um,volume_percent\n" + "".join(
    "%s,%s,%s\n" % (EDGES[k], EDGES[k + 1] if k != 20 else EDGES[k + 2], pct(CLASS[k])) for k in range(N))
write("bad_classes_overlap.csv", t)
