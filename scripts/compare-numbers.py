#!/usr/bin/env python3
"""Compares two output trees (or two files) of terramob number by number.

Used by scripts/compare-outputs.sh --tolerance when two builds are meant to
agree to the solver tolerances rather than byte for byte (docs/PERFORMANCE.md,
"Vector evaluation"). Every file of OLD must exist in NEW. Text that is not
a number (statuses, GO/NOGO, reasons, limited_by, headers) must be equal;
numbers must agree within the tolerance of their column:

  rut and other depths (columns ending in _m)         1e-7 absolute [m]
  the same in cm (columns ending in _cm or with _cm_) 1e-5 absolute [cm]
  coefficients per weight (*coeff*, margin)           1e-6 absolute
  grades in % (grade_rule_90_pct = 100 DP/W; grade_equilibrium_pct and
    the report's equilibrium_pct_*, whose root search stops at 1e-5 in
    DP/W, about 1e-3 %)                               1e-4 absolute [%]
  speed_kmh and speed_kmh_* (the speed search's tolerance
    kSpeedTol = 1e-4 m/s, products/speed_made_good.hpp) 3.6e-4 absolute [km/h]
  an axle's load, forces and torque (axleK_..._N, axleK_..._Nm): the V3
    tolerance in force, 1e-6 of the row's summed axle loads (~W) [N, N m]
    (an axle's load is V3's DP times h/L, and its forces follow it:
    docs/MODEL.md V3)
  tractive_efficiency in a row with drawbar_coeff D (a drawbar table):
    eta = D W / (sum T omega / v), so D's tolerance 1e-6 moves it by
    eta 1e-6 / |D| and the wheel power's 1e-6 relative by eta 1e-6:
                                                      eta (1e-6 / |D| + 1e-6) absolute
  coordinates in an SVG figure (printed to 0.01)      0.01 absolute
  every other number                                  1e-6 relative (floor 1e-9)

CSV files are compared cell by cell by column name; other text files token
by token (whitespace, commas, '|' and '=' separate tokens) with the last
rule. Prints the largest difference of each column that differs and exits 1
when any is beyond its tolerance or any text differs.

usage: compare-numbers.py OLD NEW
"""
import csv
import math
import os
import re
import sys


AXLE_FORCE = re.compile(r"^axle\d+_\w+_(n|nm)$")


def tolerance(column, row_load_N=None, row_efficiency=None):
    name = column.lower()
    if name == "tractive_efficiency" and row_efficiency:
        eta, d = row_efficiency
        return ("abs", max(abs(eta) * (1e-6 / abs(d) + 1e-6), 1e-9))
    if name.endswith("_m"):
        return ("abs", 1e-7)
    if name.endswith("_cm") or "_cm_" in name:
        return ("abs", 1e-5)
    if "coeff" in name or name == "margin":
        return ("abs", 1e-6)
    if name in ("grade_rule_90_pct", "grade_equilibrium_pct") or name.startswith("equilibrium_pct"):
        return ("abs", 1e-4)
    if name.startswith("speed_kmh"):
        return ("abs", 3.6e-4)
    if row_load_N and AXLE_FORCE.match(name):
        return ("abs", 1e-6 * row_load_N)
    if name == "svg":
        return ("abs", 0.01 + 1e-9)
    return ("rel", 1e-6)


AXLE_LOAD = re.compile(r"^axle\d+_load_N$")


def row_load(load_columns, row):
    """Sum of the row's axle loads [N] (the cells at load_columns, a header's
    axleK_load_N), None without them."""
    total = 0.0
    for k in load_columns:
        value = number(row[k]) if k < len(row) else None
        if value is not None and math.isfinite(value):
            total += abs(value)
    return total or None


def number(text):
    try:
        value = float(text)
    except ValueError:
        return None
    return value


def excess(kind, limit, a, b):
    """Difference of a and b divided by what the tolerance allows (> 1: beyond)."""
    if math.isnan(a) and math.isnan(b):
        return 0.0, 0.0
    if a == b:
        return 0.0, 0.0
    diff = abs(a - b)
    if kind == "abs":
        return diff, diff / limit
    allowed = max(limit * max(abs(a), abs(b)), 1e-9)
    return diff, diff / allowed


class Report:
    def __init__(self):
        self.failures = []
        self.largest = {}  # (file, column) -> (diff, ratio)

    def number(self, where, column, a, b, row_load_N=None, row_efficiency=None):
        kind, limit = tolerance(column, row_load_N, row_efficiency)
        diff, ratio = excess(kind, limit, a, b)
        key = (where, column)
        if diff > self.largest.get(key, (0.0, 0.0))[0]:
            self.largest[key] = (diff, ratio)
        if not ratio <= 1.0:
            self.failures.append(f"{where}: {column}: {a!r} against {b!r}")

    def cell(self, where, column, a, b, row_load_N=None, row_efficiency=None):
        x, y = number(a), number(b)
        if x is None or y is None:
            if a != b:
                self.failures.append(f"{where}: {column}: '{a}' against '{b}'")
            return
        self.number(where, column, x, y, row_load_N, row_efficiency)


def efficiency_context(header, row):
    """(eta, D) of a row with tractive_efficiency and drawbar_coeff columns
    (a drawbar table), None otherwise or where D is 0 or not a number."""
    if "tractive_efficiency" not in header or "drawbar_coeff" not in header:
        return None
    eta = number(row[header.index("tractive_efficiency")])
    d = number(row[header.index("drawbar_coeff")])
    if eta is None or d is None or not math.isfinite(eta) or not math.isfinite(d) or d == 0.0:
        return None
    return (eta, d)


def compare_csv(name, old, new, report):
    with open(old, newline="") as f:
        rows_old = list(csv.reader(f))
    with open(new, newline="") as f:
        rows_new = list(csv.reader(f))
    if not rows_old or not rows_new or rows_old[0] != rows_new[0]:
        report.failures.append(f"{name}: header differs")
        return
    if len(rows_old) != len(rows_new):
        report.failures.append(f"{name}: {len(rows_old)} rows against {len(rows_new)}")
        return
    header = rows_old[0]
    load_columns = [k for k, column in enumerate(header) if AXLE_LOAD.match(column)]
    for line, (a, b) in enumerate(zip(rows_old[1:], rows_new[1:]), start=2):
        if len(a) != len(b):
            report.failures.append(f"{name}:{line}: cell count differs")
            continue
        load = row_load(load_columns, a)
        efficiency = efficiency_context(header, a)
        for k, (x, y) in enumerate(zip(a, b)):
            column = header[k] if k < len(header) else f"column {k + 1}"
            report.cell(f"{name}:{line}", column, x, y, load, efficiency)


TOKEN = re.compile(r"[\s,|=]+")


def compare_text(name, old, new, report):
    with open(old, errors="replace") as f:
        a = [t for t in TOKEN.split(f.read()) if t]
    with open(new, errors="replace") as f:
        b = [t for t in TOKEN.split(f.read()) if t]
    if len(a) != len(b):
        report.failures.append(f"{name}: {len(a)} tokens against {len(b)}")
        return
    column = "svg" if name.endswith(".svg") else "text"
    for x, y in zip(a, b):
        report.cell(name, column, x.rstrip("%;:)").lstrip("("), y.rstrip("%;:)").lstrip("("))


def files_of(root):
    if os.path.isfile(root):
        return [""]
    out = []
    for base, _, names in os.walk(root):
        for n in names:
            out.append(os.path.relpath(os.path.join(base, n), root))
    return sorted(out)


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    old_root, new_root = sys.argv[1], sys.argv[2]
    report = Report()
    compared = 0
    for rel in files_of(old_root):
        old = os.path.join(old_root, rel) if rel else old_root
        new = os.path.join(new_root, rel) if rel else new_root
        name = rel or os.path.basename(old)
        if not os.path.exists(new):
            report.failures.append(f"{name}: missing in {new_root}")
            continue
        with open(old, "rb") as f:
            data_old = f.read()
        with open(new, "rb") as f:
            data_new = f.read()
        compared += 1
        if data_old == data_new:
            continue
        if b"\0" in data_old or b"\0" in data_new:
            report.failures.append(f"{name}: binary files differ")
        elif name.endswith(".csv"):
            compare_csv(name, old, new, report)
        else:
            compare_text(name, old, new, report)
    by_column = {}
    for (where, column), (diff, ratio) in report.largest.items():
        file = where.split(":")[0]
        key = (file, column)
        if diff > by_column.get(key, (0.0, 0.0, ""))[0]:
            by_column[key] = (diff, ratio, where)
    for (file, column), (diff, ratio, where) in sorted(by_column.items()):
        print(f"{file}: {column}: largest difference {diff:.3g} ({ratio:.3g} of its tolerance) at {where}")
    for failure in report.failures[:50]:
        print("beyond tolerance: " + failure, file=sys.stderr)
    if report.failures:
        print(f"compare-numbers: {len(report.failures)} differences beyond tolerance", file=sys.stderr)
        return 1
    print(f"compare-numbers: {compared} files within tolerance")
    return 0


if __name__ == "__main__":
    sys.exit(main())
