#!/usr/bin/python3
"""A Composition B slab lit at the rigid wall x = 0 (reference-data.md section 3), at each written
time, against the exact plane detonation of its JWL products (etc/python/eraDetonation.py): the
CJ state (D, P_CJ, u_CJ, where the Rayleigh line touches the Hugoniot) and the Taylor wave along
the CJ isentrope down to rest at the wall. Errors as explosives/maderDetonation1D: L1 of p, u,
rho over 0 < x < 0.95 D t (normalised by P_CJ, u_CJ, rho_CJ), the plateau pressure over
0.1 < x/(D t) < 0.4, the peak pressure against P_CJ, the front (F = 1/2) and the total energy.

    checkSlab.py CASE
"""
import os
import sys

import numpy as np

from eraDetonation import COMPOSITION_B, chapman_jouguet, jwl, profile, taylor_wave
from eraValidation import conservation, frames, read_vtp, report

RHO0 = COMPOSITION_B[0]
STATE = jwl(*COMPOSITION_B)
CJ = chapman_jouguet(STATE, RHO0, 8.5e9 / RHO0)
WAVE = taylor_wave(STATE, CJ)
D = 7980.0  # the programmed burn's detonationVelocity (CJ: 7979.85 m/s)
# measured (README.md) at 2.5 us (the larger errors; 5 us: 0.0012, 0.0017, 0.0008, +0.08 %,
# +0.60 h, peak -2.4 %): L1(p)/P_CJ 0.0024, L1(u)/u_CJ 0.0034, L1(rho)/rho_CJ 0.0014, plateau
# +0.15 %, front +0.55 h, the peak -5.5 % of P_CJ (the task's target: 10 %), dE/E0 +4.5e-5 at
# 5 us; limits about 1.2x
LIMITS = {"L1(p)": 0.0029, "L1(u)": 0.0041, "L1(rho)": 0.0017, "plateau": 0.0018, "front": 0.75, "peak": 0.066,
          "energy": 5.4e-5}

case = os.path.abspath(sys.argv[1])
print(f"exact: D {CJ['D']:.2f} m/s, P_CJ {CJ['p'] / 1e9:.4f} GPa, u_CJ {CJ['u']:.1f} m/s, rho_CJ {CJ['rho']:.1f} "
      f"kg/m^3; plateau p {WAVE['p'][-1] / 1e9:.4f} GPa, rho {WAVE['rho'][-1]:.1f} kg/m^3, c {WAVE['c'][-1]:.1f} m/s")
checks = []
for path in frames(case, "charge")[1:]:
    f = read_vtp(path, ["rho", "p", "v", "burnFraction", "h"], sort_by=0)
    t, x = f["t"], f["x"][:, 0]
    u, p, rho = profile(WAVE, CJ, RHO0, x, t)
    dx = np.gradient(x)
    inside = x < 0.95 * D * t
    norm = lambda a, b, scale: np.sum(np.abs(a - b)[inside] * dx[inside]) / np.sum(dx[inside]) / scale
    l1p, l1u, l1rho = norm(f["p"], p, CJ["p"]), norm(f["v"][:, 0], u, CJ["u"]), norm(f["rho"], rho, CJ["rho"])
    plateau = (x > 0.1 * D * t) & (x < 0.4 * D * t)
    plateauError = f["p"][plateau].mean() / WAVE["p"][-1] - 1
    front = x[f["burnFraction"] > 0.5].max()
    frontError = (front - D * t) / np.median(f["h"])
    label = f"t = {1e6 * t:.2f} us"
    print(f"{label}: L1(p)/P_CJ {l1p:.4f}, L1(u)/u_CJ {l1u:.4f}, L1(rho)/rho_CJ {l1rho:.4f}; plateau p "
          f"{f['p'][plateau].mean() / 1e9:.4f} GPa ({100 * plateauError:+.2f} %); peak p {f['p'].max() / 1e9:.2f} GPa "
          f"({100 * (f['p'].max() / CJ['p'] - 1):+.1f} % of P_CJ); front {frontError:+.2f} h from D t")
    checks += [(l1p < LIMITS["L1(p)"], f"{label}: L1(p)/P_CJ {l1p:.4f} (fails beyond {LIMITS['L1(p)']})"),
               (l1u < LIMITS["L1(u)"], f"{label}: L1(u)/u_CJ {l1u:.4f} (fails beyond {LIMITS['L1(u)']})"),
               (l1rho < LIMITS["L1(rho)"], f"{label}: L1(rho)/rho_CJ {l1rho:.4f} (fails beyond {LIMITS['L1(rho)']})"),
               (abs(plateauError) < LIMITS["plateau"],
                f"{label}: plateau pressure {100 * plateauError:+.2f} % (fails beyond {100 * LIMITS['plateau']:.2f} %)"),
               (abs(frontError) < LIMITS["front"], f"{label}: front {frontError:+.2f} h (fails beyond {LIMITS['front']} h)"),
               (abs(f["p"].max() / CJ["p"] - 1) < LIMITS["peak"],
                f"{label}: peak pressure {100 * (f['p'].max() / CJ['p'] - 1):+.1f} % of P_CJ (fails beyond "
                f"{100 * LIMITS['peak']:.1f} %)")]
first, last = conservation(case)
checks.append((abs(last["dE/E0"]) < LIMITS["energy"], f"total energy dE/E0 = {last['dE/E0']:+.2e} (fails beyond "
                                                       f"{LIMITS['energy']:.1e})"))
sys.exit(report(checks))
