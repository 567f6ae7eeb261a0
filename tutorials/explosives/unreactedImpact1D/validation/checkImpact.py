#!/usr/bin/python3
"""A 4340 steel flyer at 1000 m/s on unlit Composition B at t = 1.5 us against the exact
solution: a left-facing shock into the steel on its Mie-Gruneisen Hugoniot, p = rho0 (c0 + s w) w
(w the steel's velocity jump), and a right-facing shock into the explosive on the Hugoniot of its
unreacted JWL from rest (rho0, e_ref, p = 0), meeting at the contact where the pressures and
velocities are equal. Errors: the star state's u and p (mean over the shocked regions away from
the shocks and the contact by 0.5 mm), the explosive's shock position (where p crosses p*/2),
L1 of p and u over the domain normalised by p* and u*, and the total energy.

    checkImpact.py CASE
"""
import os
import sys

import numpy as np

from eraDetonation import UNREACTED_COMPOSITION_B, hugoniot, jwl, zero_pressure_energy
from eraValidation import conservation, frames, read_vtp, report

T, V0 = 1.5e-6, 1000.0
RHO_S, C0, S = 7830.0, 4568.0, 1.49  # etc/materials/steel4340
RHO_E = UNREACTED_COMPOSITION_B[0]
UNREACTED = jwl(*UNREACTED_COMPOSITION_B)
pressure = lambda rho, e: UNREACTED(rho, e)[0]
E_REF = zero_pressure_energy(pressure, RHO_E)

# the explosive's Hugoniot, and the contact where it meets the steel's (bisection on u*)
rho = np.linspace(RHO_E * (1 + 1e-9), 1.8 * RHO_E, 400001)
pE, _, uE, usE = hugoniot(pressure, RHO_E, E_REF, 0.0, rho)
steel = lambda u: RHO_S * (C0 + S * (V0 - u)) * (V0 - u)
lo, hi = 0.0, V0
for _ in range(200):
    mid = 0.5 * (lo + hi)
    lo, hi = (mid, hi) if np.interp(mid, uE, pE) < steel(mid) else (lo, mid)
uStar = 0.5 * (lo + hi)
pStar = steel(uStar)
rhoStar = np.interp(uStar, uE, rho)
shockE = np.interp(uStar, uE, usE) * T                 # the explosive's shock, from x = 0
shockS = (V0 - (C0 + S * (V0 - uStar))) * T            # the steel's, moving left in the lab
contact = uStar * T


def exact(x):
    u = np.where((x > shockS) & (x < shockE), uStar, np.where(x <= shockS, V0, 0.0))
    p = np.where((x > shockS) & (x < shockE), pStar, 0.0)
    return u, p


case = os.path.abspath(sys.argv[1])
parts = {name: read_vtp(frames(case, name)[-1], ["rho", "p", "v", "h"], sort_by=0) for name in ("flyer", "charge")}
f = {k: np.concatenate([parts["flyer"][k], parts["charge"][k]]) for k in ("x", "rho", "p", "v", "h")}
t, x, p, u = parts["charge"]["t"], f["x"][:, 0], f["p"], f["v"][:, 0]
uX, pX = exact(x)
xContact = 0.5 * (parts["flyer"]["x"][:, 0].max() + parts["charge"]["x"][:, 0].min())
steelStar = (x > shockS + 5e-4) & (x < xContact - 5e-4)
chargeStar = (x > xContact + 5e-4) & (x < shockE - 5e-4)
uErr = np.mean(u[chargeStar]) / uStar - 1
pErr = np.mean(p[chargeStar]) / pStar - 1
pSteelErr = np.mean(p[steelStar]) / pStar - 1
xc = parts["charge"]["x"][:, 0]
shockAt = xc[np.nonzero(parts["charge"]["p"] > 0.5 * pStar)[0].max()]
h = np.median(f["h"])
shockErr = (shockAt - shockE) / h
dx = np.gradient(x)
inside = (x > -9.5e-3) & (x < 14.5e-3)
l1 = lambda a, b, s: np.sum((np.abs(a - b) * dx)[inside]) / np.sum(dx[inside]) / s
l1p, l1u = l1(p, pX, pStar), l1(u, uX, uStar)
first, last = conservation(case)
print(f"exact: u* {uStar:.2f} m/s, p* {pStar / 1e9:.4f} GPa, explosive rho* {rhoStar:.1f} kg/m^3, shock speeds "
      f"{shockE / T:.1f} m/s (explosive) and {C0 + S * (V0 - uStar):.1f} m/s (steel, into it); e_ref {E_REF:.1f} J/kg")
print(f"t = {1e6 * t:.2f} us: star u {np.mean(u[chargeStar]):.2f} m/s ({100 * uErr:+.3f} %), p {np.mean(p[chargeStar]) / 1e9:.4f} "
      f"GPa ({100 * pErr:+.3f} %), steel side p ({100 * pSteelErr:+.3f} %); explosive shock at {1e3 * shockAt:.4f} mm "
      f"(exact {1e3 * shockE:.4f}: {shockErr:+.2f} h); L1(p) {l1p:.4f}, L1(u) {l1u:.4f}")
# measured (README.md): star u -0.013 %, p +0.227 % (explosive side) and +0.094 % (steel side),
# the explosive's shock +0.36 h, L1(p) 0.0093, L1(u) 0.0031, dE/E0 +1.24e-6; limits about 1.2x
# and at least 0.05 points above
LIMITS = {"u": 0.0005, "p": 0.003, "pSteel": 0.0015, "shock": 0.45, "L1(p)": 0.011, "L1(u)": 0.004, "energy": 1.5e-6}
checks = [(abs(t - T) < 1e-12, f"last output at t = {1e6 * t:.2f} us (expected 1.5 us)"),
          (abs(uErr) < LIMITS["u"], f"star u {100 * uErr:+.3f} % (fails beyond {100 * LIMITS['u']:.2f} %)"),
          (abs(pErr) < LIMITS["p"], f"star p, explosive side {100 * pErr:+.3f} % (fails beyond {100 * LIMITS['p']:.2f} %)"),
          (abs(pSteelErr) < LIMITS["pSteel"],
           f"star p, steel side {100 * pSteelErr:+.3f} % (fails beyond {100 * LIMITS['pSteel']:.2f} %)"),
          (abs(shockErr) < LIMITS["shock"], f"explosive shock {shockErr:+.2f} h from exact (fails beyond {LIMITS['shock']} h)"),
          (l1p < LIMITS["L1(p)"], f"L1(p)/p* {l1p:.4f} (fails beyond {LIMITS['L1(p)']})"),
          (l1u < LIMITS["L1(u)"], f"L1(u)/u* {l1u:.4f} (fails beyond {LIMITS['L1(u)']})"),
          (abs(last["dE/E0"]) < LIMITS["energy"], f"total energy dE/E0 = {last['dE/E0']:+.2e} (fails beyond {LIMITS['energy']:.1e})"),
          (np.all(read_vtp(frames(case, "charge")[-1], ["burnFraction"])["burnFraction"] == 0), "the charge stays unlit")]
sys.exit(report(checks))
