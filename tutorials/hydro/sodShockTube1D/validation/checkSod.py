#!/usr/bin/python3
"""Check the L1 errors of the Sod run at t = 0.2 (last row of exactError.dat) against thresholds.

Thresholds are the errors measured for the tutorial as shipped (quintic spline, summation
density, 900 particles per unit length on the left, 500 in [0, 1]) plus about 10 %:
measured L1(rho) 0.00374, L1(v) 0.0120, L1(p) 0.00418.
"""
import sys

THRESHOLDS = {"L1(rho)": 0.0041, "L1(v)": 0.0133, "L1(p)": 0.0046}

header, last = None, None
with open(sys.argv[1]) as f:
    for line in f:
        if line.startswith("# Time"):
            header = line[1:].split()
        elif not line.startswith("#") and line.strip():
            last = [float(w) for w in line.split()]
row = dict(zip(header, last))
failed = False
if abs(row["Time"] - 0.2) > 1e-9:
    print(f"FAIL last sample at t = {row['Time']}, expected 0.2")
    failed = True
for key, limit in THRESHOLDS.items():
    ok = row[key] < limit
    failed |= not ok
    print(f"{'ok  ' if ok else 'FAIL'} {key} = {row[key]:.5f} (threshold {limit}) over {int(row['count'])} particles")
sys.exit(1 if failed else 0)
