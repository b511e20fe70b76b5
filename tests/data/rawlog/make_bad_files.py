#!/usr/bin/env python3
"""Writes good-small.las and derives the broken raw logs of bad/ from it, with bad/EXPECTED.csv.

Run from this directory: python3 make_bad_files.py. Each broken file differs from good-small.las
by one fault; EXPECTED.csv gives the line the reader must name (0: no line applies) and a
fragment of its message. The directory case is made by the test itself (git keeps no empty
directories): reading a directory must fail with "is a directory" and line 0.
"""
import math
import os
import random

HEADER = """~VERSION INFORMATION
 VERS.                 2.0 : CWLS LOG ASCII STANDARD - VERSION 2.0
 WRAP.                  NO : ONE LINE PER TIME STEP
~WELL INFORMATION
 STRT.S              0.000 : START TIME
 STOP.S              0.380 : STOP TIME
 STEP.S              0.020 : STEP
 NULL.             -999.25 : NULL VALUE
 COMP.       TEST OPERATOR : COMPANY
 WELL.          good-small : WELL
 FLD.           TEST FIELD : FIELD
 LOC.                PAD 7 : LOCATION
 SRVC.        TEST SERVICE : SERVICE COMPANY
 DATE.          2026-12-01 : LOG DATE
 UWI.           good-small : UNIQUE WELL ID
 LATI.DEG        55.750000 : WELLHEAD LATITUDE
 LONG.DEG        37.620000 : WELLHEAD LONGITUDE
 ELEV.M              150.0 : WELLHEAD ELEVATION
 EKB.M               155.5 : ROTARY TABLE ELEVATION
~PARAMETER INFORMATION
 TOOL.           GI-1AX-42 : TOOL MODEL
 SNUM.                0017 : TOOL SERIAL
 GKX.DEG/H/G        0.0200 : GYRO G-SENSITIVITY X
 GKY.DEG/H/G       -0.0150 : GYRO G-SENSITIVITY Y
 GKZ.DEG/H/G        0.0100 : GYRO G-SENSITIVITY Z
 GSF.PPM             120.0 : GYRO SCALE-FACTOR ERROR
 FOFS.DEG             12.5 : WHIPSTOCK OFFSET
 TIEMD.M             100.0 : TIE-ON MD
 TIETVD.M             99.5 : TIE-ON TVD
 TIEN.M                3.2 : TIE-ON NORTH
 TIEE.M               -1.1 : TIE-ON EAST
 TIEINC.DEG            5.5 : TIE-ON INCLINATION
 TIEAZ.DEG           123.4 : TIE-ON TRUE AZIMUTH
 OPER.              J. DOE : LOGGING ENGINEER
~CURVE INFORMATION
 TIME.S                    : ELAPSED TIME
 DEPT.M                    : CABLE DEPTH
 GYRO.DEG/H                : ANGULAR RATE ALONG GYRO INPUT AXIS
 ACCX.G                    : ACCELEROMETER X
 ACCY.G                    : ACCELEROMETER Y
 ACCZ.G                    : ACCELEROMETER Z
 FRAM.DEG                  : FRAME ANGLE TO HOUSING
 TEMP.DEGC                 : PROBE TEMPERATURE
~OTHER
 A tiny raw log for the tests: 20 rows at 50 Hz, the probe at rest at 50 m.
~A  TIME     DEPT      GYRO       ACCX       ACCY       ACCZ    FRAM   TEMP
"""

CURVES = ["TIME", "DEPT", "GYRO", "ACCX", "ACCY", "ACCZ", "FRAM", "TEMP"]


def rows():
    rng = random.Random(7)
    out = []
    for i in range(20):
        t = 0.02 * i
        fram = 271.25 if i < 10 else 1.50
        out.append([f"{t:.3f}", "50.000", f"{-8.0 + rng.gauss(0, 2):.4f}",
                    f"{-0.0198 + rng.gauss(0, 2e-4):.7f}", f"{0.0039 + rng.gauss(0, 2e-4):.7f}",
                    f"{1.0016 + rng.gauss(0, 2e-4):.7f}", f"{fram:.2f}", "25.50"])
    return out


def fmt(row):
    widths = [6, 8, 9, 10, 10, 10, 7, 6]
    return " ".join(v.rjust(w) for v, w in zip(row, widths + [6] * (len(row) - len(widths))))


def text(header=HEADER, data=None):
    data = rows() if data is None else data
    return header + "".join(fmt(r) + "\n" for r in data)


GOOD = text()
LINES = GOOD.splitlines(keepends=True)
FIRST_DATA = next(i for i, l in enumerate(LINES) if l.startswith("~A")) + 2  # 1-based


def line_of(prefix, t=GOOD):
    for i, l in enumerate(t.splitlines(), 1):
        if l.strip().startswith(prefix):
            return i
    raise KeyError(prefix)


def drop_lines(t, *prefixes):
    return "".join(l for l in t.splitlines(keepends=True)
                   if not any(l.strip().startswith(p) for p in prefixes))


def replace_line(t, prefix, new):
    return "".join((new + "\n") if l.strip().startswith(prefix) else l
                   for l in t.splitlines(keepends=True))


def without_curve(name):
    k = CURVES.index(name)
    data = [r[:k] + r[k + 1:] for r in rows()]
    header = drop_lines(HEADER, name + ".")
    return "".join(header) + "".join(" ".join(r) + "\n" for r in data)


def with_rows(change):
    data = rows()
    change(data)
    return text(data=data)


bad = []  # (file, bytes or text, line, message fragment)


def add(name, content, line, fragment):
    bad.append((name, content, line, fragment))


# Structure
cut = GOOD.rstrip("\n")
cut = cut[: cut.rfind(" ", 0, len(cut) - 20)]  # the last row ends after a few of its values
add("truncated-mid-row.las", cut, FIRST_DATA + 19, "values (one per curve)")
add("no-ascii-section.las", GOOD[: GOOD.index("~A")], 0, "missing ~A")
c0, c1 = GOOD.index("~CURVE"), GOOD.index("~OTHER")
add("no-curve-section.las", GOOD[:c0] + GOOD[c1:], 0, "missing ~C")
add("no-data-rows.las", HEADER, line_of("~A"), "holds no data rows")
add("empty.las", "", 0, "the file is empty")
add("blanks.las", "   \n\t\n      \n\n", 1, "not a LAS file")
rng = random.Random(42)
binary = bytes(rng.randrange(256) for _ in range(400))
binary = binary[:50] + b"\0\0\0\0" + binary[50:200] + b"\0" + binary[200:]
add("binary.las", binary, 1, "not a LAS file")
units16 = [0xFEFF] + [rng.randrange(0x4E00, 0x9FFF) for _ in range(60)] + [0xD800, 0x0041, 0x000A]
add("utf16-garbage.las", b"".join(u.to_bytes(2, "little") for u in units16), 0,
    "cannot decode the text")

# Curves
ct = line_of("~CURVE")
for name in ["TIME", "GYRO", "FRAM", "ACCZ"]:
    add(f"missing-curve-{name.lower()}.las", without_curve(name), ct,
        f"required curve {name} is missing")
add("wrong-unit-gyro.las", replace_line(GOOD, "GYRO.", " GYRO.MV                   : RATE"),
    line_of("GYRO."), "unit 'MV' is not known")
add("wrong-unit-fram.las", replace_line(GOOD, "FRAM.", " FRAM.GRAD                 : FRAME"),
    line_of("FRAM."), "unit 'GRAD' is not known")
add("missing-unit-accx.las", replace_line(GOOD, "ACCX.", " ACCX.                     : ACC X"),
    line_of("ACCX."), "curve ACCX has no unit")


def null_column(k):
    def change(data):
        for r in data:
            r[k] = "-999.25"
    return change


add("null-gyro.las", with_rows(null_column(2)), line_of("GYRO."), "GYRO has no usable sample")

# Data rows
def set_cell(i, k, v):
    def change(data):
        data[i][k] = v
    return change


add("time-decreasing.las", with_rows(set_cell(10, 0, "0.150")), FIRST_DATA + 10,
    "does not increase")
add("time-repeated.las", with_rows(set_cell(10, 0, "0.180")), FIRST_DATA + 10,
    "does not increase")
add("time-null.las", with_rows(set_cell(4, 0, "-999.25")), FIRST_DATA + 4, "TIME is missing")
add("time-nan.las", with_rows(set_cell(4, 0, "NaN")), FIRST_DATA + 4, "TIME is missing")
add("text-in-number.las", with_rows(set_cell(6, 4, "abc")), FIRST_DATA + 6,
    "'abc' is not a number")


def drop_cells(i, n):
    def change(data):
        del data[i][-n:]
    return change


add("too-few-values.las", with_rows(drop_cells(7, 2)), FIRST_DATA + 7, "found 6")
add("too-many-values.las", with_rows(lambda d: d[12].append("1.0")), FIRST_DATA + 12, "found 9")

# Well site
add("no-latitude.las", drop_lines(GOOD, "LATI."), 0, "no latitude")
add("latitude-empty.las", replace_line(GOOD, "LATI.", " LATI.DEG                  : LATITUDE"),
    0, "give --latitude")
add("latitude-out-of-range.las", replace_line(GOOD, "LATI.", " LATI.DEG   95.5 : LATITUDE"),
    line_of("LATI."), "out of range")
add("longitude-not-a-number.las", replace_line(GOOD, "LONG.", " LONG.DEG   EAST : LONGITUDE"),
    line_of("LONG."), "'EAST' is not a number")
add("longitude-out-of-range.las", replace_line(GOOD, "LONG.", " LONG.DEG  200.0 : LONGITUDE"),
    line_of("LONG."), "out of range")
add("no-longitude.las", drop_lines(GOOD, "LONG."), 0, "no longitude")

# Parameters
add("partial-tie-on.las", drop_lines(GOOD, "TIEN.", "TIEE."), line_of("TIEMD."),
    "partial tie-on")
add("tie-inclination-alone.las", drop_lines(GOOD, "TIEMD.", "TIETVD.", "TIEN.", "TIEE."),
    line_of("TIEINC.") - 4, "partial tie-on")
add("gsf-not-a-number.las", replace_line(GOOD, "GSF.", " GSF.PPM   12O.0 : GYRO SCALE"),
    line_of("GSF."), "'12O.0' is not a number")
add("gkx-unknown-unit.las", replace_line(GOOD, "GKX.", " GKX.MV/G   0.02 : GYRO G X"),
    line_of("GKX."), "unit 'MV/G' is not known")

if __name__ == "__main__":
    with open("good-small.las", "w") as f:
        f.write(GOOD)
    expected = ["file,line,message_contains"]
    for name, content, line, fragment in bad:
        data = content if isinstance(content, bytes) else content.encode()
        with open(os.path.join("bad", name), "wb") as f:
            f.write(data)
        expected.append(f"{name},{line},{fragment}")
    with open("bad/EXPECTED.csv", "w") as f:
        f.write("\n".join(expected) + "\n")
