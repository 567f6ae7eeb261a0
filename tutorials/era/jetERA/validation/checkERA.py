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

import numpy as np

from eraGurney import asymmetric
from eraShapedCharge import per_tip_band
from eraValidation import conservation, read_columns, report

case = os.path.abspath(sys.argv[1])
h1 = float(sys.argv[2]) * 1e-3 if len(sys.argv) > 2 else 2e-3
RHO_STEEL, RHO_E, H2, H3, SQRT2E, K = 7830.0, 1717.0, 4e-3, 2e-3, 2700.0, 3.5e4


def table(*path):
    header, rows = read_columns(os.path.join(case, "postProcessing", *path))
    return {name: rows[:, k] for k, name in enumerate(header)}


held = np.atleast_2d(np.loadtxt(os.path.join(case, "postProcessing", "sandwichBurn", "0", "held.dat")))
fired = held[held[:, 8] == 1]
tip = table("jet", "0", "jetTip.dat")
upper, lower = table("upperPlate", "0", "setAverage.dat"), table("lowerPlate", "0", "setAverage.dat")
centre = table("upperPlateCentre", "0", "setAverage.dat")
_, last = conservation(case)
t = tip["Time"]
print(f"{len(held)} Held evaluation(s)", end="")
if len(fired):
    tf, v0, d, crit = fired[0, 0], fired[0, 4], fired[0, 5], fired[0, 6]
    print(f"; initiated at t = {1e6 * tf:.2f} us, contact ({1e3 * fired[0, 1]:.2f}, {1e3 * fired[0, 2]:.2f}) mm: v0 "
          f"{v0:.0f} m/s, d {1e3 * d:.2f} mm, v0^2 d {crit / 1e3:.1f} mm^3/us^2 (k 35)")
else:
    tf = np.nan
    print(": not initiated")
before = np.isfinite(tip["velocity"]) & (t < tf) & (t >= tf - 5e-6)
after = np.isfinite(tip["velocity"]) & (t >= t[-1] - 5e-6)
vBefore, vAfter = np.mean(tip["velocity"][before]), np.mean(tip["velocity"][after])
low, high = per_tip_band(56e-3, 76e-3, 2e-3, 60.0, 8930.0, RHO_E, 7980.0, SQRT2E)
print(f"jet tip: {vBefore:.0f} m/s over the 5 us before the strike (PER band of the r-z charge's apex elements "
      f"{low:.0f}-{high:.0f} m/s: {100 * (vBefore / low - 1):+.1f} % from its low end, reported); residual "
      f"{vAfter:.0f} m/s over the last 5 us ({100 * (vAfter / vBefore - 1):+.1f} %)")
vUp, vLow = -upper["v_y"][-1], lower["v_y"][-1]
gUp, gLow = (SQRT2E * g for g in asymmetric(RHO_STEEL * h1 / (RHO_E * H2), RHO_STEEL * H3 / (RHO_E * H2)))
print(f"plates at t = {1e6 * t[-1]:.1f} us: upper {vUp:.0f} m/s back toward the charge (Gurney {gUp:.0f}: "
      f"{100 * (vUp / gUp - 1):+.1f} %), lower {vLow:.0f} m/s on (Gurney {gLow:.0f}: {100 * (vLow / gLow - 1):+.1f} %), "
      "reported")
vCentre = -centre["v_y"]
print(f"the upper plate's middle (|x| < 10 mm): {vCentre[-1]:.0f} m/s at the end, at most {vCentre.max():.0f} m/s "
      f"({100 * (vCentre.max() / gUp - 1):+.1f} % from Gurney), reported")
# measured (README.md), coarse, h1 = 2 mm: initiated at 28.95 us, v0 4431 m/s, d 5.78 mm; tip
# 4315 m/s before, residual 2334 m/s (-46 %); plates 926 and 1187 m/s; dE/E0 +1.07e-4. Limits:
# energy 1.2x; the ERA must slow the jet by at least 20 %, and push the plates apart.
LIMITS = {"energy": 1.3e-4, "slowing": 0.2}
checks = [(len(fired) > 0 and fired[0, 6] >= K, "the Held criterion fired: the sheet explosive is lit"),
          (len(fired) > 0 and abs(fired[0, 4] / vBefore - 1) < 0.05,
           "Held's v0 within 5 % of the jet tip's velocity before the strike"),
          (vAfter < (1 - LIMITS["slowing"]) * vBefore, f"the sandwich slows the jet's tip by {100 * (1 - vAfter / vBefore):.0f} % "
                                                       f"(at least {100 * LIMITS['slowing']:.0f} %)"),
          (vUp > 0 and vLow > 0, "the plates fly apart: the upper back toward the charge, the lower on"),
          (abs(last["dE/E0"]) < LIMITS["energy"], f"total energy dE/E0 = {last['dE/E0']:+.2e} (fails beyond "
                                                  f"{LIMITS['energy']:.1e}; removed particles included)")]
sys.exit(report(checks))
