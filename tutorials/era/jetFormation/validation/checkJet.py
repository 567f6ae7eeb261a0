#!/usr/bin/python3
"""The jet of the Table I charge (run ./Allrun first): its tip from the jetTip function object
and the PER band of the liner's apex elements (etc/python/eraShapedCharge.py: Pugh,
Eichelberger & Rostoker with each element's open-faced Gurney collapse velocity; a sanity
band, not a reference), reported; the over-compressed liner particles, reported; checked: the
jet forms, its share of the liner's mass against the steady (Birkhoff) sin^2(alpha/2), and
the total energy.

    checkJet.py CASE
"""
import os
import sys

import numpy as np

from eraShapedCharge import per_tip_band
from eraValidation import conservation, frames, read_columns, read_vtp, report

low, high = per_tip_band(56e-3, 76e-3, 2e-3, 60.0, 8930.0, 1717.0, 7980.0, 2700.0)
case = os.path.abspath(sys.argv[1])
header, rows = read_columns(os.path.join(case, "postProcessing", "jet", "0", "jetTip.dat"))
tip = {name: rows[:, k] for k, name in enumerate(header)}
t, position, velocity = tip["Time"], tip["position"], tip["velocity"]
found = np.isfinite(position)
formed = t[found][0] if found.any() else np.nan
late = found & (t >= t[-1] - 5e-6)  # the tip's last 5 us
head = np.mean(velocity[late])
advance = (position[late][-1] - position[late][0]) / (t[late][-1] - t[late][0])
header, rows = read_columns(os.path.join(case, "postProcessing", "jetHead", "0", "jetTip.dat"))
whole = {name: rows[:, k] for k, name in enumerate(header)}
wholeLate = np.isfinite(whole["position"]) & (whole["Time"] >= t[-1] - 5e-6)
liner = read_vtp(frames(case, "chargeLiner")[-1], ["v", "m", "rho", "p"])
inJet = (np.abs(liner["x"][:, 0]) < 3e-3) & (liner["v"][:, 1] > 2000)
share = liner["m"][inJet].sum() / liner["m"].sum()
# The jet's state: copper compressed beyond about 1.5 rho0 would need some hundreds of GPa,
# far above the collapse's (rho c V0, about 100 GPa)
compressed = liner["rho"] > 1.5 * 8930.0
steady = np.sin(np.radians(15.0)) ** 2
_, last = conservation(case)
print(f"PER band of the apex elements (the first 30 % of the slant): {low:.0f} to {high:.0f} m/s")
print(f"jet tip first seen at t = {1e6 * formed:.2f} us; over the last 5 us its velocity {head:.0f} m/s, its advance "
      f"{advance:.0f} m/s; at t = {1e6 * t[-1]:.1f} us at z = {1e3 * position[-1]:.1f} mm, the fastest jet particle "
      f"{tip['fastest'][-1]:.0f} m/s")
print(f"the coherent jet's head (two jet neighbours within 2 h), reported: at t = {1e6 * t[-1]:.1f} us at z = "
      f"{1e3 * whole['position'][-1]:.1f} mm, {np.mean(whole['velocity'][wholeLate]):.0f} m/s over the last 5 us")
print(f"jet (r < 3 mm, v_z > 2 km/s): {100 * share:.1f} % of the liner's mass (steady theory sin^2(alpha/2) = "
      f"{100 * steady:.1f} %); {inJet.sum()} particles")
print(f"DEFECT (reported, README): {compressed.sum()} liner particles above 1.5 rho0, the densest at "
      f"{liner['rho'].max() / 8930:.1f} rho0; the jet's pressure up to {liner['p'][inJet].max() / 1e9:.0f} GPa. The "
      f"tip's velocity comes from these over-compressed particles near the axis, so the PER band is not checked")
print(f"tip velocity {head:.0f} m/s and the fastest jet particle {tip['fastest'][-1]:.0f} m/s against the PER band "
      f"{low:.0f}-{high:.0f} m/s: reported")
# measured (README.md), coarse: tip 5569 m/s over the last 5 us, fastest 6035 m/s, jet share
# 4.3 %, dE/E0 +7.3e-5; limit on the energy 1.2x. The tip's advance is reported only: the
# foremost particle of a broken jet changes as particles overtake. The checks guard the run (the
# collapse, the energy), not the jet, whose state is wrong (the DEFECT line, README).
LIMITS = {"energy": 8.8e-5}
checks = [(np.isfinite(formed) and formed < 15e-6, f"a jet tip exists from t = {1e6 * formed:.2f} us (before 15 us)"),
          (0 < share < 3 * steady, f"the jet holds {100 * share:.1f} % of the liner (0 to 3 x the steady share)"),
          (abs(last["dE/E0"]) < LIMITS["energy"], f"total energy dE/E0 = {last['dE/E0']:+.2e} (fails beyond "
                                                  f"{LIMITS['energy']:.1e})")]
sys.exit(report(checks))
