#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the size-distribution export corpus of this folder (Python 3
standard library only). Run from anywhere: python3 make_corpus.py

Five distributions, each written once as a plain three-column table (the
"twin": lower, upper, volume or mass %) and then in the styles of
particle-sizing software, so that every styled file must give the twin's
classes:

  - a laser-diffraction result: 60 log-spaced classes from 0.1 to 1000 um,
    a bimodal powder (35% of the volume about 3 um, 65% about 80 um);
  - a sieve analysis of a concrete aggregate on the EN 933-2 sieves from
    0.063 to 63 mm;
  - powder P: 40 log-spaced classes from 1 to 200 um, lognormal by volume
    (median 20 um, sigma 0.6 in ln units);
  - powder Q, the second sample of the two-sample files: the same 40
    classes, median 35 um, sigma 0.4;
  - a sandy gravel sieved on half-phi sieves from -6 phi (64 mm) to 4 phi
    (62.5 um), for the files on the phi scale (phi = -log2(D / 1 mm)); its
    twin gives the edges in micrometres, 1000 * 2**-phi printed "%.17g".

Values are integers of hundredths of a percent (the powders: of
ten-thousandths, printed with four decimals), so every style prints the
same decimal numbers (cumulative columns are exact sums of class values).
The styles follow the conventions of the instruments' text exports
(metadata above a header, their column names, separators, decimal marks,
order of rows, units); they are made here, not copied from any instrument.
Besides vertical tables: horizontal tables (Mastersizer 3000: the sizes
across one row, each record's values across a row below), statistics
blocks after the table (Mastersizer 2000, Sympatec), UTF-16 with a
byte-order mark (Horiba LA-960: little endian; a generic table: big
endian), percent signs and units written after the numbers, spreadsheets
saved with quoted fields and thousands separators (English and German
locales), two samples side by side, and the phi scale (a GRADISTAT-like
sieving sheet, a sediment lab's cumulative coarser curve).
Files named bad_* are malformed or ambiguous variants that must be refused
with a one-line message naming a line; files named plain_* are the twins.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
BOM = {"utf-8": b"\xef\xbb\xbf", "utf-16-le": b"\xff\xfe", "utf-16-be": b"\xfe\xff"}


def write(name, text, bom=False, crlf=False, encoding="utf-8", cut=0):
    """cut: bytes dropped from the end (a truncated file)."""
    if crlf:
        text = text.replace("\n", "\r\n")
    data = text.encode(encoding)
    if bom:
        data = BOM[encoding] + data
    data = data[: len(data) - cut]
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def parts(weights, whole):
    """Integers summing to whole in proportion to weights (largest remainder)."""
    total = sum(weights)
    raw = [float(whole) * w / total for w in weights]
    out = [int(math.floor(r)) for r in raw]
    for i in sorted(range(len(raw)), key=lambda i: out[i] - raw[i])[: whole - sum(out)]:
        out[i] += 1
    return out


def hundredths(weights):
    """Integers summing to 10000 in proportion to weights (largest remainder)."""
    return parts(weights, 10000)


def pct(h):
    return "%d.%02d" % (h // 100, h % 100)


def pct4(t):
    """Percent from ten-thousandths of a percent: four decimals, exact."""
    return "%d.%04d" % (t // 10000, t % 10000)


def grouped(s, sep):
    """A whole number with a thousands separator: grouped("31500", ",") is 31,500."""
    assert s.isdigit()
    head = len(s) % 3 or 3
    return sep.join([s[:head]] + [s[i:i + 3] for i in range(head, len(s), 3)])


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

# A spreadsheet saved by Excel in an English locale ("CSV UTF-8": BOM,
# CRLF), every field quoted, sizes in micrometres with thousands separators
# (1,000), passing with decimal points, fine to coarse.
t = "\"Sieve (\u00b5m)\",\"Passing (%)\"\n"
for k in range(len(SIEVES)):
    t += "\"%s\",\"%s\"\n" % (grouped(um[k], ","), pct(PASSING[k]))
write("excel_thousands.csv", t, bom=True, crlf=True)

# The same sheet saved in a German locale: semicolons, decimal commas and
# '.' thousands separators (1.000), CRLF, coarse to fine.
t = "Sieve (\u00b5m);Passing (%)\n"
for k in range(len(SIEVES) - 1, -1, -1):
    t += "%s;%s\n" % (grouped(um[k], "."), comma(pct(PASSING[k])))
write("semicolon_thousands.csv", t, crlf=True)

# ---- The powders P and Q ----------------------------------------------------
M = 40
PEDGES = ["%.4g" % (200.0 ** (k / M)) for k in range(M + 1)]
PEDGES[0], PEDGES[-1] = "1", "200"
PE = [float(e) for e in PEDGES]


def lognormal_classes(median, sigma):
    """Ten-thousandths of a percent (summing to 1000000) of a volume lognormal."""
    below = [ncdf(math.log(d / median) / sigma) for d in PE]
    return parts([below[k + 1] - below[k] for k in range(M)], 1000000)


PCLASS = lognormal_classes(20.0, 0.6)
QCLASS = lognormal_classes(35.0, 0.4)
PUNDER = [sum(PCLASS[:k]) for k in range(M + 1)]  # cumulative at each edge, ten-thousandths
QUNDER = [sum(QCLASS[:k]) for k in range(M + 1)]
assert PUNDER[-1] == QUNDER[-1] == 1000000


def d_at(under, q):
    """The size below which the share q (0..1) lies, uniform in ln D in a class."""
    target = q * under[-1]
    k = max(i for i in range(M) if under[i] <= target and under[i + 1] > under[i])
    return PE[k] * (PE[k + 1] / PE[k]) ** ((target - under[k]) / float(under[k + 1] - under[k]))


D10, D50, D90 = d_at(PUNDER, 0.1), d_at(PUNDER, 0.5), d_at(PUNDER, 0.9)
MID = [math.sqrt(PE[k] * PE[k + 1]) for k in range(M)]  # geometric middle of each class
D32 = 1000000.0 / sum(PCLASS[k] / MID[k] for k in range(M))
UNIFORMITY = sum(PCLASS[k] * abs(MID[k] - D50) for k in range(M)) / (D50 * 1000000.0)
DENSITY = 2.65  # g/cm3: specific surface area 6 / (density * D[3,2]) in m2/g

for name, cls, what in (("plain_powder.csv", PCLASS, "Powder P"), ("plain_powder_q.csv", QCLASS, "Powder Q")):
    plain = "# %s as a plain table (twin of the powder files).\n" % what
    plain += "lower_um,upper_um,volume_percent\n"
    plain += "".join("%s,%s,%s\n" % (PEDGES[k], PEDGES[k + 1], pct4(cls[k])) for k in range(M))
    write(name, plain)

# Malvern Mastersizer 3000 style: a horizontal table, comma separated: a
# few "label,value" metadata lines, the 41 edges across one row and the 40
# class values across the next.
META3000 = "Measurement Date Time,16/12/2026 10:41:07\n"
META3000 += "Result Units,Volume\n"
META3000 += "Particle Refractive Index,1.52\n"
META3000 += "Dispersant Name,Water\n"
META3000 += "Laser Obscuration,6.93\n"
t = "Sample Name,Powder P-3\n" + META3000
t += "Size Classes (\u00b5m)," + ",".join(PEDGES) + "\n"
t += "Volume In (%)," + ",".join(pct4(c) for c in PCLASS) + "\n"
write("mastersizer3000_horizontal.csv", t)

# The same software's export of two records: one size row, one value row
# per record (powder P, then powder Q).
t = "Sample Name,Powders P-3 and Q-1\n" + META3000
t += "Size Classes (\u00b5m)," + ",".join(PEDGES) + "\n"
t += "Volume In (%) - P-3 record 1," + ",".join(pct4(c) for c in PCLASS) + "\n"
t += "Volume In (%) - Q-1 record 2," + ",".join(pct4(c) for c in QCLASS) + "\n"
write("mastersizer3000_records.csv", t)

# Malvern Mastersizer 2000 style: like mastersizer_classes.txt (tab, BOM,
# CRLF, "Key:<TAB>value" metadata), with the result's statistics after the
# table, each line led by its label, some with as many fields as the table.
t = "Sample Name:\tPowder P-3\n"
t += "SOP Name:\twet silica 2000 rpm\n"
t += "Measurement Date and Time:\t16/12/2026 11:02:19\n"
t += "Result Units:\tVolume\n"
t += "Obscuration:\t12.06\n"
t += "\n"
t += "Size Low (\u00b5m)\tSize High (\u00b5m)\tVolume In %\n"
t += "".join("%s\t%s\t%s\n" % (PEDGES[k], PEDGES[k + 1], pct4(PCLASS[k])) for k in range(M))
t += "\n"
t += "D (0.1)\t%.3f\tum\n" % D10
t += "D (0.5)\t%.3f\tum\n" % D50
t += "D (0.9)\t%.3f\tum\n" % D90
t += "Span\t%.3f\n" % ((D90 - D10) / D50)
t += "Uniformity\t%.3f\n" % UNIFORMITY
t += "Surface Weighted Mean D[3,2]\t%.3f\tum\n" % D32
t += "Specific Surface Area\t%.3f\tm\u00b2/g\n" % (6.0 / (DENSITY * D32))
t += "Residual\t0.45 %\n"
write("mastersizer2000_stats.txt", t, bom=True, crlf=True)

# Horiba LA-960 style: UTF-16 little endian with a byte-order mark, tabs,
# CRLF; the diameter, q(%) of the class below it and the undersize, fine to
# coarse.
t = "Sample Name\tPowder P-3\n"
t += "Refractive Index\t1.52 - 0.00i\n"
t += "Distribution Base\tVolume\n"
t += "Median (\u00b5m)\t%.3f\n" % D50
t += "Diameter (\u00b5m)\tq (%)\tUndersize (%)\n"
t += "".join("%s\t%s\t%s\n" % (PEDGES[k], pct4(PCLASS[k - 1]) if k else "0", pct4(PUNDER[k])) for k in range(M + 1))
write("horiba_la960_utf16.txt", t, bom=True, crlf=True, encoding="utf-16-le")

# A classes table in UTF-16 big endian with a byte-order mark, LF.
t = "From (\u00b5m)\tTo (\u00b5m)\tVolume (%)\n"
t += "".join("%s\t%s\t%s\n" % (PEDGES[k], PEDGES[k + 1], pct4(PCLASS[k])) for k in range(M))
write("utf16be_classes.txt", t, bom=True, encoding="utf-16-be")

# Sympatec style as a comma separated export: the Q3 curve, then a blank
# line and the characteristic sizes, two fields each like the table's rows.
t = "x0 (\u00b5m),Q3 (%)\n"
t += "".join("%s,%s\n" % (PEDGES[k], pct4(PUNDER[k])) for k in range(M + 1))
t += "\n"
t += "D10 (um),%.1f\nD50 (um),%.1f\nD90 (um),%.1f\n" % (D10, D50, D90)
write("sympatec_stats.csv", t)

# Cumulative passing written with a percent sign after each value (four
# decimals: the powders' cumulative sums need them to be exact).
t = "Size (um),Passing\n"
t += "".join("%s,%s%%\n" % (PEDGES[k], pct4(PUNDER[k])) for k in range(M + 1))
write("percent_suffix.csv", t)

# Classes with the unit written after each size.
t = "Size from,Size to,Volume (%)\n"
t += "".join("%s um,%s um,%s\n" % (PEDGES[k], PEDGES[k + 1], pct4(PCLASS[k])) for k in range(M))
write("unit_suffix.csv", t)

# Two samples side by side on the same classes: A is powder P, B powder Q.
t = "Lower (um),Upper (um),Sample A (%),Sample B (%)\n"
t += "".join("%s,%s,%s,%s\n" % (PEDGES[k], PEDGES[k + 1], pct4(PCLASS[k]), pct4(QCLASS[k])) for k in range(M))
write("two_samples.csv", t)

# ---- The sediment on the phi scale ------------------------------------------
SED_PHI = [-6.0 + 0.5 * k for k in range(21)]  # sieves coarse to fine: 64 mm ... 62.5 um
# Class k lies between sieves k and k+1 (from 2**-SED_PHI[k] mm down to the
# next finer sieve), hundredths of %: a sandy gravel, 62.8% gravel (coarser
# than 2 mm, -1 phi) and 37.2% sand; nothing passes 4 phi and nothing is
# retained on -6 phi, so the cumulative curve runs from 0 to 100.
SED_CLASS = [120, 310, 560, 820, 960, 1010, 900, 680, 520, 400,
             330, 350, 420, 510, 560, 480, 390, 290, 230, 160]
assert sum(SED_CLASS) == 10000 and len(SED_CLASS) == len(SED_PHI) - 1
SED_FINER = [sum(SED_CLASS[k:]) for k in range(len(SED_PHI))]  # passing sieve k, hundredths
SED_UM = ["%.17g" % (1000.0 * 2.0 ** -p) for p in SED_PHI]

plain = "# The sediment as a plain table in micrometres, 1000 * 2**-phi (twin of the phi files).\n"
plain += "lower_um,upper_um,mass_percent\n"
plain += "".join("%s,%s,%s\n" % (SED_UM[k + 1], SED_UM[k], pct(SED_CLASS[k]))
                 for k in range(len(SED_CLASS) - 1, -1, -1))  # ascending sizes
write("plain_sediment.csv", plain)

# GRADISTAT-like sieving sheet: apertures in phi, coarse to fine, the weight
# of the class just finer than each sieve and the cumulative finer.
t = "SAMPLE IDENTITY:,S-12 gravel bar\n"
t += "SIEVING:,half phi\n"
t += "Aperture (phi),Class weight (%),Cumulative finer (%)\n"
for k in range(len(SED_PHI)):
    t += "%g,%s,%s\n" % (SED_PHI[k], pct(SED_CLASS[k]) if k < len(SED_CLASS) else "0.00", pct(SED_FINER[k]))
write("gradistat_phi.csv", t)

# A sediment lab's curve: tab separated, the Greek letter phi as the size
# header, the cumulative coarser (oversize), from -6 to 4 phi.
t = "Sample\tS-12 gravel bar, dry sieved\n"
t += "\u03c6\tCumulative coarser (%)\n"
t += "".join("%g\t%s\n" % (SED_PHI[k], pct(10000 - SED_FINER[k])) for k in range(len(SED_PHI)))
write("sediment_phi.txt", t)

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
t = "\"Size\",\"Passing (%)\"\n" + "".join(
    "\"%s\",\"%d\"\n" % (grouped(s, ","), p) for s, p in (("1000", 0), ("2000", 25), ("4000", 60), ("8000", 100)))
write("bad_thousands_undecided.csv", t)  # "1,000": 1000 or 1? Nothing decides it
t = "Size (um);Passing (%)\n500,0;0,00\n1.000,5;12,40\n2.000,0;31,75\n4.000,0;58,10\n"
t += "8.000,0;84.50\n16.000,0;100,00\n"  # line 6: a decimal point among decimal commas
write("bad_mixed_decimal_marks.csv", t)
SMALL = "From (um)\tTo (um)\tVolume (%)\n1\t2\t30.00\n2\t4\t45.00\n4\t8\t25.00\n"
write("bad_utf16_no_bom.txt", SMALL, crlf=True, encoding="utf-16-le")
rows = ["%s,%s\n" % (PEDGES[k], pct4(PUNDER[k])) for k in range(M + 1)]
write("bad_stats_between_rows.csv",  # line 23: a statistic between the rows
      "Size (um),Passing (%)\n" + "".join(rows[:21]) + "D50 (um),20.0\n" + "".join(rows[21:]))
t = "Size (um),Passing (%)\n" + "".join(
    "%s,%s\n" % (um[k], pct(PASSING[k] if k < len(SIEVES) - 1 else 9800)) for k in range(len(SIEVES)))
write("bad_cumulative_ends_98.csv", t)
t = "Size (\u00b5m)," + ",".join(PEDGES[:M]) + "\nVolume (%)," + ",".join(pct4(c) for c in PCLASS) + "\n"
write("bad_horizontal_edges_undecided.csv", t)
# Cut inside the last row: its CRLF and the high byte of its last character.
write("bad_utf16_odd_length.txt", SMALL, bom=True, crlf=True, encoding="utf-16-le", cut=5)
