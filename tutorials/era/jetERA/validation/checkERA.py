#!/usr/bin/python3
"""The jet against the ERA sandwich (run ./Allrun first): the Held initiation of the sheet
explosive (postProcessing/sandwichBurn/0/held.dat), the jet tip's velocity before the strike and
its residual velocity after the sandwich (postProcessing/jet), the plates' mass-averaged
velocities against the asymmetric Gurney sandwich (etc/python/eraGurney.py: the 1D formula,
which has no edges, no jet and no strength) and the total energy.

    checkERA.py CASE [H1_MM]     (the upper plate's thickness, 2 mm by default)
"""
import os
import sys

from eraShapedCharge import per_tip_band
from eraStudy import summary, table
from eraValidation import conservation, report

case = os.path.abspath(sys.argv[1])
h1 = float(sys.argv[2]) * 1e-3 if len(sys.argv) > 2 else 2e-3
K = 3.5e4
run = summary(case, h1, 90.0)
fired, vBefore, vAfter = run["held"], run["tipBefore"], run["residual"]
vUp, vLow, gUp, gLow = run["upper"], run["lower"], run["gurneyUpper"], run["gurneyLower"]
centre = table(case, "upperPlateCentre", "0", "setAverage.dat")
_, last = conservation(case)
print(f"{run['evaluations']} Held evaluation(s)", end="")
if fired is not None:
    print(f"; initiated at t = {1e6 * fired[0]:.2f} us, contact ({1e3 * fired[1]:.2f}, {1e3 * fired[2]:.2f}) mm: v0 "
          f"{fired[4]:.0f} m/s, d {1e3 * fired[5]:.2f} mm, v0^2 d {fired[6] / 1e3:.1f} mm^3/us^2 (k 35)")
else:
    print(": not initiated")
low, high = per_tip_band(56e-3, 76e-3, 2e-3, 60.0, 8930.0, 1717.0, 7980.0, 2700.0)
print(f"jet tip: {vBefore:.0f} m/s over the 5 us before the strike (PER band of the r-z charge's apex elements "
      f"{low:.0f}-{high:.0f} m/s: {100 * (vBefore / low - 1):+.1f} % from its low end, reported); residual "
      f"{vAfter:.0f} m/s over the last 5 us ({100 * (vAfter / vBefore - 1):+.1f} %)")
print(f"plates at t = {1e6 * centre['Time'][-1]:.1f} us: upper {vUp:.0f} m/s back toward the charge (Gurney {gUp:.0f}: "
      f"{100 * (vUp / gUp - 1):+.1f} %), lower {vLow:.0f} m/s on (Gurney {gLow:.0f}: {100 * (vLow / gLow - 1):+.1f} %), "
      "reported")
vCentre = -centre["v_y"]
print(f"the upper plate's middle (|x| < 10 mm): {vCentre[-1]:.0f} m/s at the end, at most {vCentre.max():.0f} m/s "
      f"({100 * (vCentre.max() / gUp - 1):+.1f} % from Gurney), reported")
# measured (README.md), coarse, h1 = 2 mm: initiated at 28.95 us, v0 4431 m/s, d 5.78 mm; tip
# 4317 m/s before, residual 2357 m/s (-45 %); plates 924 and 1187 m/s; dE/E0 +1.07e-4. Limits:
# energy 1.2x; the ERA must slow the jet by at least 20 %, and push the plates apart.
LIMITS = {"energy": 1.3e-4, "slowing": 0.2}
checks = [(fired is not None and fired[6] >= K, "the Held criterion fired: the sheet explosive is lit"),
          (fired is not None and abs(fired[4] / vBefore - 1) < 0.05,
           "Held's v0 within 5 % of the jet tip's velocity before the strike"),
          (vAfter < (1 - LIMITS["slowing"]) * vBefore, f"the sandwich slows the jet's tip by {100 * (1 - vAfter / vBefore):.0f} % "
                                                       f"(at least {100 * LIMITS['slowing']:.0f} %)"),
          (vUp > 0 and vLow > 0, "the plates fly apart: the upper back toward the charge, the lower on"),
          (abs(last["dE/E0"]) < LIMITS["energy"], f"total energy dE/E0 = {last['dE/E0']:+.2e} (fails beyond "
                                                  f"{LIMITS['energy']:.1e}; removed particles included)")]
sys.exit(report(checks))
