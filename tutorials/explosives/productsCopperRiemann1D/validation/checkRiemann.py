#!/usr/bin/python3
"""The products / copper Riemann problem (reference-data.md 1.7) at t = 73 us against its exact
solution, computed here for the JWL products (PBX-9404) and the Cochran-Chan copper:
  - the products' rarefaction: along the isentrope de = p / rho^2 drho from the left state,
    u = int_rho^rho_L c / rho' drho' (a left-facing fan, x = x0 + (u - c) t);
  - the copper's shock: the Hugoniot e = e_R + (p + p_R)(1/rho_R - 1/rho) / 2 (p linear in e, so
    solved exactly at each rho), u = sqrt((p - p_R)(1/rho_R - 1/rho)), speed rho u / (rho - rho_R);
  - the star state where the two meet in (p, u).
The digitized reference (blastFoam's u_zheng.csv, p_zheng.csv) gives u* ~ 620 m/s, p* ~ 2.75-2.77e10
Pa and the shock at ~0.87 m; the exact values are printed beside them.
Errors: u and p of the star region (the copper between the contact and the shock, away from both
by 0.03 m, and the products between the fan's tail and the contact), the largest pressure
deviation within 5 h of the contact (a spurious spike or dip), and L1 of p, u and rho over the
domain, normalised by p*, u* and the copper's rho*.

    checkRiemann.py CASE [-policy DENSITY-FORM]   (the thresholds of that density policy and
                                                   pressureGradient form; default generalised-interface)
"""
import os
import sys

import numpy as np

from eraDetonation import isentrope, jwl
from eraValidation import conservation, frames, read_vtp, report

X0, T = 0.5, 73e-6
# products: PBX-9404 JWL (etc/materials/pbx9404); copper: Cochran-Chan (constant/materialProperties)
PRODUCTS = jwl(1840.0, 854.5e9, 20.51e9, 4.6, 1.35, 0.25)
RHO0C, AC, BC, E1, E2, G0 = 8900.0, 1.45667e11, 1.4775e11, 2.994, 1.994, 2.0
RHO_L, E_L, RHO_R, E_R = 2485.37, 8.14482e6, 8900.0, 117028.0


def copper(rho, e):
    V = RHO0C / rho
    pRef = AC * V ** -E1 - BC * V ** -E2
    eRef = -AC / ((1 - E1) * RHO0C) * (V ** (1 - E1) - 1) + BC / ((1 - E2) * RHO0C) * (V ** (1 - E2) - 1)
    return pRef + G0 * rho * (e - eRef), pRef, eRef


def products_isentrope(steps=20000):
    """rho, p, u, c along the products' isentrope from the left state down to 0.6 rho_L: a
    left-facing fan, u = int_rho^rho_L c / rho' drho'."""
    rho = np.linspace(RHO_L, 0.6 * RHO_L, steps)
    e, p, c, u = isentrope(PRODUCTS, rho, E_L)
    return rho, p, u, c


def hugoniot(rho):
    """p and u behind a right-facing shock into the copper at rest."""
    pR = copper(RHO_R, E_R)[0]
    dv = 1 / RHO_R - 1 / rho
    _, pRef, eRef = copper(rho, 0.0)
    p = (pRef + G0 * rho * (E_R + 0.5 * pR * dv - eRef)) / (1 - 0.5 * G0 * rho * dv)
    return p, np.sqrt(np.maximum((p - pR) * dv, 0))


gasRho, gasP, gasU, gasC = products_isentrope()
cuRho = np.linspace(RHO_R * (1 + 1e-9), 1.6 * RHO_R, 200001)
cuP, cuU = hugoniot(cuRho)
# the star pressure: u_products(p) = u_copper(p), by bisection
lo, hi = 1e9, 3.7e10
for _ in range(200):
    mid = 0.5 * (lo + hi)
    uGas = np.interp(mid, gasP[::-1], gasU[::-1])
    uCu = np.interp(mid, cuP, cuU)
    lo, hi = (mid, hi) if uGas > uCu else (lo, mid)
pStar = 0.5 * (lo + hi)
uStar = np.interp(pStar, cuP, cuU)
rhoCu = np.interp(pStar, cuP, cuRho)
rhoGas = np.interp(pStar, gasP[::-1], gasRho[::-1])
cGas = np.interp(pStar, gasP[::-1], gasC[::-1])
shockSpeed = rhoCu * uStar / (rhoCu - RHO_R)
contact, shock = X0 + uStar * T, X0 + shockSpeed * T
tail = X0 + (uStar - cGas) * T


def exact(x):
    """u, p, rho of the exact solution at t = 73 us."""
    inFan = gasRho >= rhoGas  # the isentrope from the left state down to the star state
    fan = X0 + (gasU[inFan] - gasC[inFan]) * T  # increasing along the arrays
    u = np.where(x < contact, np.interp(x, fan, gasU[inFan], left=0.0, right=uStar), np.where(x < shock, uStar, 0.0))
    p = np.where(x < contact, np.interp(x, fan, gasP[inFan], left=gasP[0], right=pStar),
                 np.where(x < shock, pStar, copper(RHO_R, E_R)[0]))
    rho = np.where(x < contact, np.interp(x, fan, gasRho[inFan], left=RHO_L, right=rhoGas),
                   np.where(x < shock, rhoCu, RHO_R))
    return u, p, rho


# measured (README.md) per density policy and pressure-gradient form: |star u|, |star p| (copper
# side), the largest deviation at the contact, L1(p), L1(u), L1(rho), |dE/E0|; limits 1.2x the
# measured value and at least 0.2 points (1e-6 for the energy) above it
MEASURED = {
    "continuity-standard": (0.00013, 0.00045, 0.1925, 0.0057, 0.0086, 0.0007, 1.9e-6),
    "continuity-interface": (0.00019, 0.00052, 0.3747, 0.0043, 0.0043, 0.0005, 8.4e-8),
    "summation-standard": (0.00013, 0.00043, 0.2725, 0.0055, 0.0079, 0.0007, 1.1e-6),
    "summation-interface": (0.00035, 0.00070, 3.0839, 0.0090, 0.0052, 0.0009, 1.07e-3),
    "generalised-standard": (0.00011, 0.00041, 0.1652, 0.0055, 0.0090, 0.0007, 2.0e-5),
    "generalised-interface": (0.00018, 0.00050, 0.1510, 0.0041, 0.0045, 0.0005, 9.4e-8),
    "generalisedSwitch-standard": (0.00012, 0.00042, 0.1892, 0.0057, 0.0090, 0.0007, 1.7e-6),
    "generalisedSwitch-interface": (0.00018, 0.00050, 0.3744, 0.0045, 0.0044, 0.0006, 1.3e-7),
    "ownMassSummation-standard": (0.00012, 0.00043, 0.1751, 0.0054, 0.0089, 0.0007, 1.9e-6),
    "ownMassSummation-interface": (0.00018, 0.00050, 0.3412, 0.0045, 0.0045, 0.0005, 1.3e-7),
    "hybridSummation-standard": (0.00119, 0.00171, 1.5276, 0.0129, 0.0099, 0.0513, 1.3e-6),
    "hybridSummation-interface": (0.00116, 0.00167, 2.1006, 0.0128, 0.0078, 0.0513, 3.5e-7),
}
policy = sys.argv[sys.argv.index("-policy") + 1] if "-policy" in sys.argv else "generalised-interface"
case = os.path.abspath(sys.argv[1])
parts = {name: read_vtp(frames(case, name)[-1], ["rho", "p", "v", "h"], sort_by=0) for name in ("products", "copper")}
f = {k: np.concatenate([parts["products"][k], parts["copper"][k]]) for k in ("x", "rho", "p", "v", "h")}
t, x, p, u, rho = parts["copper"]["t"], f["x"][:, 0], f["p"], f["v"][:, 0], f["rho"]
uE, pE, rhoE = exact(x)
xContact = 0.5 * (parts["products"]["x"][:, 0].max() + parts["copper"]["x"][:, 0].min())
h = np.median(f["h"])
cuStar = (x > xContact + 0.03) & (x < shock - 0.03)
gasStar = (x > tail + 0.03) & (x < xContact - 0.03)
near = np.abs(x - xContact) < 5 * h
uErr = np.mean(u[cuStar]) / uStar - 1
pErr = np.mean(p[cuStar]) / pStar - 1
pGasErr = np.mean(p[gasStar]) / pStar - 1
spike = np.max(np.abs(p[near] - pStar)) / pStar
dx = np.gradient(x)
inside = (x > 0.05) & (x < 0.95)
l1 = lambda a, b, s: np.sum((np.abs(a - b) * dx)[inside]) / np.sum(dx[inside]) / s
l1p, l1u, l1rho = l1(p, pE, pStar), l1(u, uE, uStar), l1(rho, rhoE, rhoCu)
print(f"exact: u* {uStar:.1f} m/s (digitized ~620), p* {pStar / 1e9:.3f} GPa (digitized 27.5-27.7), shock at "
      f"{shock:.4f} m (digitized ~0.87), contact {contact:.4f} m, products' rho* {rhoGas:.1f}, copper's rho* {rhoCu:.1f}")
print(f"{policy}: t = {1e6 * t:.1f} us; star u {np.mean(u[cuStar]):.1f} m/s ({100 * uErr:+.3f} %), p {np.mean(p[cuStar]) / 1e9:.3f} "
      f"GPa ({100 * pErr:+.3f} %), products' side p ({100 * pGasErr:+.3f} %); contact at {xContact:.4f} m; largest "
      f"|p - p*| within 5 h of it {100 * spike:.2f} % of p*; L1(p) {l1p:.4f}, L1(u) {l1u:.4f}, L1(rho) {l1rho:.4f}")
if policy not in MEASURED:
    sys.exit(0)
limits = [max(1.2 * m, m + 0.002) for m in MEASURED[policy][:6]] + [max(1.2 * MEASURED[policy][6], MEASURED[policy][6] + 1e-6)]
first, last = conservation(case)
checks = [(abs(t - T) < 1e-9, f"last output at t = {1e6 * t:.2f} us (expected 73 us)"),
          (abs(uErr) < limits[0], f"star u {100 * uErr:+.3f} % (fails beyond {100 * limits[0]:.2f} %)"),
          (abs(pErr) < limits[1], f"star p {100 * pErr:+.3f} % (fails beyond {100 * limits[1]:.2f} %)"),
          (spike < limits[2], f"contact: largest |p - p*| {100 * spike:.2f} % of p* (fails beyond {100 * limits[2]:.2f} %)"),
          (l1p < limits[3], f"L1(p)/p* {l1p:.4f} (fails beyond {limits[3]:.4f})"),
          (l1u < limits[4], f"L1(u)/u* {l1u:.4f} (fails beyond {limits[4]:.4f})"),
          (l1rho < limits[5], f"L1(rho)/rho* {l1rho:.4f} (fails beyond {limits[5]:.4f})"),
          (abs(last["dE/E0"]) < limits[6], f"total energy dE/E0 = {last['dE/E0']:+.2e} (fails beyond {limits[6]:.1e})")]
sys.exit(report(checks))
