#!/usr/bin/env python3
"""Writes good-small.las and derives from it the broken raw logs of bad/ (refused, with
bad/EXPECTED.csv) and the odd ones of warn/ (read on with a warning, with warn/EXPECTED.csv).

Run from this directory: python3 make_bad_files.py. Each file differs from good-small.las by one
fault. bad/EXPECTED.csv gives the line the reader must name (0: no line applies) and a fragment of
its message. warn/EXPECTED.csv gives, per file, each warning the reader must give beside any other:
the line (0: none applies), the stable kind code (io/Warning.h) and a fragment of its English,
and the samples the log keeps. The directory case is made by the test itself (git keeps no empty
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
warn = []  # (file, text, [(line, kind, fragment)], samples kept)


def add(name, content, line, fragment):
    bad.append((name, content, line, fragment))


def add_warning(name, content, warnings, samples=20):
    warn.append((name, content, warnings, samples))


# Structure
# A recorder that stops inside its last row: the file ends after a few of that row's values. The
# row is dropped with a warning; the same cut row in the middle of the data is refused.
cut = GOOD.rstrip("\n")
cut = cut[: cut.rfind(" ", 0, len(cut) - 20)]
add_warning("truncated-mid-row.las", cut,
            [(FIRST_DATA + 19, "last-row-cut", "the last row has 5 of 8 values")], 19)
cut_rows = rows()
cut_line = fmt(cut_rows[9])
cut_line = cut_line[: cut_line.rfind(" ", 0, len(cut_line) - 20)]
add("cut-row-mid-file.las",
    HEADER + "".join(fmt(r) + "\n" for r in cut_rows[:9]) + cut_line + "\n" +
    "".join(fmt(r) + "\n" for r in cut_rows[10:]),
    FIRST_DATA + 9, "expected 8 values (one per curve), found 5")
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
add_warning("time-repeated.las", with_rows(set_cell(10, 0, "0.180")),
            [(FIRST_DATA + 10, "time-repeated", "TIME 0.18 s repeats the previous row (line %d)"
              % (FIRST_DATA + 9))], 19)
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

# Oddities read on with a warning (raw-log.md "Bad files", cli.md "Warnings").
v0, v1 = GOOD.index("~VERSION"), GOOD.index("~WELL")
add_warning("no-version-section.las", GOOD[:v0] + GOOD[v1:],
            [(0, "no-version-section", "no ~VERSION (~V) section; read as LAS 2.0")])
add_warning("no-null-item.las", drop_lines(GOOD, "NULL."),
            [(line_of("~WELL"), "no-null", "no NULL item")])
add_warning("stop-against-data.las", replace_line(GOOD, "STOP.", " STOP.S              9.000 : STOP"),
            [(line_of("STOP."), "stop-mismatch", "STOP 9.000 differs from the last index value 0.38")])
add_warning("number-overflow.las", with_rows(set_cell(5, 2, "1e400")),
            [(FIRST_DATA + 5, "number-overflow", "curve 'GYRO': '1e400' is beyond the range")])


def run_on(data):
    # ACCX and ACCY written with no blank between them: "-0.0196289-0.0040013".
    data[5][4] = "-" + data[5][4]
    data[5][3] = data[5][3] + data[5][4]
    del data[5][4]


add_warning("run-on-numbers.las", with_rows(run_on),
            [(FIRST_DATA + 5, "run-on-split", "split at the minus sign")])


def gap(data):
    for r in data[12:]:
        r[0] = f"{float(r[0]) + 1.0:.3f}"


add_warning("time-gap.las", with_rows(gap),
            [(FIRST_DATA + 12, "time-gap", "a gap in time of 1.02 s before this row")])
add_warning("temperature-all-null.las", with_rows(null_column(7)),
            [(line_of("TEMP."), "temperature-unusable", "curve TEMP has no usable sample")])
add_warning("repeated-mnemonic.las",
            replace_line(GOOD, "OPER.", " OPER.              J. DOE : LOGGING ENGINEER\n"
                         " OPER.              A. ROE : SECOND ENGINEER"),
            [(line_of("OPER.") + 1, "repeated-mnemonic", "mnemonic 'OPER' repeated")])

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
    os.makedirs("warn", exist_ok=True)
    expected = ["file,line,kind,message_contains,samples"]
    for name, content, warnings, samples in warn:
        with open(os.path.join("warn", name), "wb") as f:
            f.write(content.encode())
        for line, kind, fragment in warnings:
            expected.append(f"{name},{line},{kind},{fragment},{samples}")
    with open("warn/EXPECTED.csv", "w") as f:
        f.write("\n".join(expected) + "\n")
