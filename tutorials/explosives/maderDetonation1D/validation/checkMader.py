#!/usr/bin/python3
"""The Mader problem (reference-data.md 1.5; ExactPack exactpack/solvers/mader) at each written
time against the exact solution: a CJ detonation at D from the rigid wall x = 0, followed by the
Taylor wave of the gamma = 3 products (u - c = -D/2 along it) down to rest at x = D t / 2:
    D t / 2 < x < D t:  u = (x/t - D/2) / 2,  c = (x/t + D/2) / 2,
                        p = P_CJ (c / c_CJ)^3,  rho = rho_CJ c / c_CJ,
    x < D t / 2:        u = 0, p = 8/27 P_CJ = 8.889 GPa, rho = 5/3 g/cc = 1666.7 kg/m^3,
    x > D t:            the unburnt explosive at rest, rho0 = 1875 kg/m^3, p = 0,
with c_CJ = 3D/4, u_CJ = D/4, rho_CJ = 2500 kg/m^3. Errors: L1 of p, u and rho over
0 < x < 0.95 D t (normalised by P_CJ, u_CJ and rho_CJ), the plateau's mean pressure over
0.1 < x/(D t) < 0.4, the peak pressure against P_CJ, and the front (the last particle with F > 0.5)
against D t.

    checkMader.py CASE [-report]
"""
import os
import sys

import numpy as np

from eraValidation import conservation, frames, read_vtp, report

D, PCJ, RHO_CJ = 8000.0, 30e9, 2500.0
C_CJ, U_CJ = 0.75 * D, 0.25 * D

# measured (README.md) at t = 2.5 us (the larger errors; 5 us: 0.0009, 0.0018, 0.0011, +0.01 %,
# -0.20 h): L1(p)/P_CJ 0.0020, L1(u)/u_CJ 0.0036, L1(rho)/rho_CJ 0.0021, plateau +0.13 %, front
# -0.22 h (F = 1/2 where the front's compression burns), the peak +4.4 % of P_CJ at 5 us (the
# task's target: 10 %), dE/E0 +5.1e-5 (the time integration of the burn's ramp); limits about 1.2x
LIMITS = {"L1(p)": 0.0024, "L1(u)": 0.0043, "L1(rho)": 0.0025, "plateau": 0.0016, "front": 0.5, "peak": 0.053,
          "energy": 6.2e-5}


def exact(x, t):
    s = np.clip(x / t, D / 2, D)
    c = (s + D / 2) / 2
    u, p, rho = (s - D / 2) / 2, PCJ * (c / C_CJ) ** 3, RHO_CJ * c / C_CJ
    ahead = x > D * t
    return np.where(ahead, 0.0, u), np.where(ahead, 0.0, p), np.where(ahead, 1875.0, rho)


case = os.path.abspath([a for a in sys.argv[1:] if not a.startswith("-")][0] if len(sys.argv) > 1 else ".")
checks = []
for path in frames(case, "charge")[1:]:
    f = read_vtp(path, ["rho", "p", "v", "burnFraction", "h"], sort_by=0)
    t, x = f["t"], f["x"][:, 0]
    u, p, rho = exact(x, t)
    dx = np.gradient(x)
    inside = x < 0.95 * D * t
    norm = lambda a, b, scale: np.sum(np.abs(a - b)[inside] * dx[inside]) / np.sum(dx[inside]) / scale
    l1p, l1u, l1rho = norm(f["p"], p, PCJ), norm(f["v"][:, 0], u, U_CJ), norm(f["rho"], rho, RHO_CJ)
    plateau = (x > 0.1 * D * t) & (x < 0.4 * D * t)
    plateauError = f["p"][plateau].mean() / (8 / 27 * PCJ) - 1
    lit = np.where(f["burnFraction"] > 0.5)[0]
    front = x[lit].max()
    frontError = (front - D * t) / np.median(f["h"])
    print(f"t = {1e6 * t:.2f} us, {len(x)} particles: L1(p)/P_CJ {l1p:.4f}, L1(u)/u_CJ {l1u:.4f}, "
          f"L1(rho)/rho_CJ {l1rho:.4f}; plateau p {f['p'][plateau].mean() / 1e9:.4f} GPa "
          f"(exact 8.8889: {100 * plateauError:+.2f} %); peak p {f['p'].max() / 1e9:.2f} GPa "
          f"(P_CJ 30: {100 * (f['p'].max() / PCJ - 1):+.1f} %); front {1e3 * front:.3f} mm "
          f"(D t {1e3 * D * t:.3f} mm: {frontError:+.2f} h)")
    checks += [(l1p < LIMITS["L1(p)"], f"t = {1e6 * t:.2f} us: L1(p)/P_CJ {l1p:.4f} (fails beyond {LIMITS['L1(p)']})"),
               (l1u < LIMITS["L1(u)"], f"t = {1e6 * t:.2f} us: L1(u)/u_CJ {l1u:.4f} (fails beyond {LIMITS['L1(u)']})"),
               (l1rho < LIMITS["L1(rho)"],
                f"t = {1e6 * t:.2f} us: L1(rho)/rho_CJ {l1rho:.4f} (fails beyond {LIMITS['L1(rho)']})"),
               (abs(plateauError) < LIMITS["plateau"],
                f"t = {1e6 * t:.2f} us: plateau pressure {100 * plateauError:+.2f} % (fails beyond "
                f"{100 * LIMITS['plateau']:.1f} %)"),
               (abs(frontError) < LIMITS["front"],
                f"t = {1e6 * t:.2f} us: front {frontError:+.2f} h from D t (fails beyond {LIMITS['front']} h)"),
               (abs(f["p"].max() / PCJ - 1) < LIMITS["peak"],
                f"t = {1e6 * t:.2f} us: peak pressure {100 * (f['p'].max() / PCJ - 1):+.1f} % of P_CJ (fails beyond "
                f"{100 * LIMITS['peak']:.1f} %)")]
energy = conservation(case)
dE = energy[-1]["dE/E0"]
checks.append((abs(dE) < LIMITS["energy"], f"total energy dE/E0 = {dE:+.2e} (chemical energy included; fails "
                                            f"beyond {LIMITS['energy']:.1e})"))
sys.exit(0 if "-report" in sys.argv else report(checks))
