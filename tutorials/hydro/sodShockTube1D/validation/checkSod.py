#!/usr/bin/python3
"""Check the L1 errors of the Sod run at t = 0.2 (last row of exactError.dat) against thresholds.

Thresholds are the errors measured for the tutorial as shipped (quintic spline, summation
density, 900 particles per unit length on the left, 500 in [0, 1]) plus about 10 %:
measured L1(rho) 0.00374, L1(v) 0.0120, L1(p) 0.00418. Conservation (second argument): mass exact,
momentum 1.3e-17 (the free ends exert no force: exact), |dE/E0| 1.1e-6.
"""
import sys

THRESHOLDS = {"L1(rho)": 0.0041, "L1(v)": 0.0133, "L1(p)": 0.0046}
# `-policy NAME`: the same tube with that density (validation/validate runs both):
#   generalised        measured L1(rho) 0.00388, L1(v) 0.0134, L1(p) 0.00503 (its particles at the
#                      free ends' expansion front have no similar neighbour and sum)
#   generalisedSwitch  measured L1(rho) 0.00875, L1(v) 0.0166, L1(p) 0.00778 (continuity at the
#                      shock and the contact, where neighbours differ by more than xi = 0.2)
if "-policy" in sys.argv:
    policy = sys.argv.pop(sys.argv.index("-policy") + 1)
    sys.argv.remove("-policy")
    THRESHOLDS = {"generalised": {"L1(rho)": 0.0043, "L1(v)": 0.0148, "L1(p)": 0.0056},
                  "generalisedSwitch": {"L1(rho)": 0.0097, "L1(v)": 0.0184, "L1(p)": 0.0086}}[policy]
ENERGY_DRIFT = 1.5e-6     # measured 1.1e-6
MOMENTUM = 1e-14          # measured 1.3e-17 (of a momentum scale M c = 1.3)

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

if len(sys.argv) > 2:
    header, rows = None, []
    with open(sys.argv[2]) as f:
        for line in f:
            if line.startswith("# Time"):
                header = line[1:].split()
            elif not line.startswith("#") and line.strip():
                rows.append(dict(zip(header, (float(w) for w in line.split()))))
    first, last = rows[0], rows[-1]
    checks = [(last["mass"] == first["mass"], f"mass {last['mass']!r} (initially {first['mass']!r}, exact)"),
              (abs(last["dE/E0"]) < ENERGY_DRIFT, f"|dE/E0| = {abs(last['dE/E0']):.2e} (threshold {ENERGY_DRIFT:.1e})"),
              (abs(last["momentum_x"]) < MOMENTUM, f"|P_x| = {abs(last['momentum_x']):.1e} (threshold {MOMENTUM:.0e})")]
    for ok, text in checks:
        failed |= not ok
        print(f"{'ok  ' if ok else 'FAIL'} {text}")
sys.exit(1 if failed else 0)
