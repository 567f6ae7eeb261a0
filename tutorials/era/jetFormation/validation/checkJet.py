#!/usr/bin/python3
"""The jet of the Table I charge (run ./Allrun first): its tip from the jetTip function object
against the PER band of the liner's apex elements (etc/python/eraShapedCharge.py: Pugh,
Eichelberger & Rostoker with each element's open-faced Gurney collapse velocity; a sanity
band, not a reference). Checked: the jet forms and stays whole, its head's velocity is in the
band, no liner particle is compressed beyond what the collapse can give, its share of the
liner's mass against the steady (Birkhoff) sin^2(alpha/2), and the total energy.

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
print(f"liner particles above 1.5 rho0: {compressed.sum()}, the densest at {liner['rho'].max() / 8930:.2f} rho0; "
      f"the jet's pressure up to {liner['p'][inJet].max() / 1e9:.0f} GPa")
wholeHead = np.mean(whole["velocity"][wholeLate])
gap = position[-1] - whole["position"][-1]
# measured (README.md), coarse: the coherent head at the foremost particle (140.7 mm), 5816 m/s
# over the last 5 us; the densest liner particle 1.05 rho0; jet share 5.4 %; dE/E0 +1.05e-4,
# limit 1.2x. The PER band is that of 1D open-faced Gurney collapse velocities, an upper bound
# (no lateral release), hence the 10 % below it (and above) that the head may take.
LIMITS = {"energy": 1.3e-4, "band": 0.1, "gap": 5e-3}
checks = [(np.isfinite(formed) and formed < 15e-6, f"a jet tip exists from t = {1e6 * formed:.2f} us (before 15 us)"),
          (np.isfinite(gap) and abs(gap) < LIMITS["gap"],
           f"the jet is whole: its coherent head {1e3 * gap:.1f} mm behind the foremost particle (fails beyond "
           f"{1e3 * LIMITS['gap']:.0f} mm)"),
          ((1 - LIMITS["band"]) * low < wholeHead < (1 + LIMITS["band"]) * high,
           f"the head's velocity {wholeHead:.0f} m/s within the PER band {low:.0f}-{high:.0f} m/s widened by "
           f"{100 * LIMITS['band']:.0f} %"),
          (compressed.sum() == 0, f"no liner particle above 1.5 rho0 (the densest {liner['rho'].max() / 8930:.2f} rho0)"),
          (0.5 * steady < share < 1.5 * steady,
           f"the jet holds {100 * share:.1f} % of the liner (0.5 to 1.5 x the steady share)"),
          (abs(last["dE/E0"]) < LIMITS["energy"], f"total energy dE/E0 = {last['dE/E0']:+.2e} (fails beyond "
                                                  f"{LIMITS['energy']:.1e})")]
sys.exit(report(checks))
