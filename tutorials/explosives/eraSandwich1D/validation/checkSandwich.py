#!/usr/bin/python3
"""The ERA sandwich in 1D (reference-data.md section 4): steel h1 / Composition B 4 mm / steel
2 mm, lit at the upper plate's face. Both plates' mass-averaged velocities
(postProcessing/upperPlate, lowerPlate) against
  - an independent 1D Lagrangian finite-difference run of the same slabs, equations of state and
    programmed burn (etc/python/eraLagrangian1D.py, at twice the SPH resolution): the largest
    difference from 2 us on, relative to the plate's final speed;
  - the asymmetric Gurney formula with sqrt(2E) = 2.70 km/s (M the upper plate, N the lower,
    C the charge), at the end.
h1 is read from the upper plate's initial centre (-h1/2). Total energy: checked.

    checkSandwich.py CASE [-report]   (-report: print, check nothing; any h1)
"""
import os
import sys

import numpy as np

from eraGurney import asymmetric, compare, history, plate_history
from eraLagrangian1D import composition_b, run, steel4340
from eraValidation import conservation, read_columns, report

case = os.path.abspath(sys.argv[1])
reportOnly = "-report" in sys.argv
header, rows = read_columns(os.path.join(case, "postProcessing", "upperPlate", "0", "setAverage.dat"))
h1 = -2 * rows[0, header.index("x_x")]
key = f"{1e3 * h1:.0f}"
# measured (README.md) per h1 in mm: largest difference from the Lagrangian run (upper, lower),
# difference from Gurney at 20 us (upper, lower), dE/E0; limits 1.2x (at least 0.2 points above
# for the Lagrangian difference, 0.5 points for Gurney's)
MEASURED = {"2": (0.0080, 0.0073, 0.0145, 0.0338, 8.1e-5), "6": (0.0076, 0.0106, 0.0037, 0.0220, 8.1e-5),
            "10": (0.0080, 0.0103, 0.0182, 0.0046, 8.2e-5)}
if key not in MEASURED and not reportOnly:
    sys.exit(f"checkSandwich.py: no measured thresholds for h1 = {key} mm (measured: {', '.join(MEASURED)})")

vM, vN = asymmetric(7830 * h1 / (1717 * 4e-3), 7830 * 2e-3 / (1717 * 4e-3))
gurney = (2700 * vM, 2700 * vN)
dx = 1e-5
tU, vU = plate_history(case, "upperPlate")
tL, vL = plate_history(case, "lowerPlate")
samples = np.arange(0, tU[-1] * (1 + 1e-12), 0.5e-6)
lagrangian = run([steel4340(h1, round(h1 / dx)), composition_b(4e-3, 400), steel4340(2e-3, 200)],
                 start=-h1, detonatorAt=0.0, tEnd=tU[-1], sampleTimes=samples)
checks = []
limits = MEASURED.get(key, (1, 1, 1, 1, 1))
for k, (name, t, v, vLag, g) in enumerate([("upper", tU, -vU, -lagrangian[:, 1], gurney[0]),
                                           ("lower", tL, vL, lagrangian[:, 2], gurney[1])]):
    worst, end, vSph = compare(t, v, samples, vLag)
    error = vSph[-1] / g - 1
    print(f"h1 = {key} mm, {name} plate at t = {1e6 * t[-1]:.1f} us: {vSph[-1]:.1f} m/s; Lagrangian 1D "
          f"{vLag[-1]:.1f} m/s ({100 * end:+.2f} %); Gurney {g:.1f} m/s ({100 * error:+.2f} %)")
    print(history(samples, vSph, vLag, 8))
    limitLag, limitGurney = max(1.2 * limits[k], limits[k] + 0.002), max(1.2 * abs(limits[2 + k]), abs(limits[2 + k]) + 0.005)
    checks += [(worst < limitLag, f"h1 = {key} mm, {name} plate: largest |v_SPH - v_Lagrangian| from 2 us on "
                                  f"{100 * worst:.2f} % (fails beyond {100 * limitLag:.2f} %)"),
               (abs(error) < limitGurney, f"h1 = {key} mm, {name} plate: {100 * error:+.2f} % from Gurney at the end "
                                          f"(fails beyond {100 * limitGurney:.2f} %)")]
if reportOnly:
    sys.exit(0)
first, last = conservation(case)
limitE = 1.2 * limits[4]
checks.append((abs(last["dE/E0"]) < limitE, f"h1 = {key} mm: total energy dE/E0 = {last['dE/E0']:+.2e} "
                                             f"(fails beyond {limitE:.2e})"))
sys.exit(report(checks))
