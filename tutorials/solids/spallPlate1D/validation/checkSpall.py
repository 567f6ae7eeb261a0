#!/usr/bin/python3
"""Copper flyer (2 mm, 200 m/s) onto a copper target (4 mm) with the pressure cut-off.

Spalling target (spallPressure 1 GPa): the release waves from the two rear faces meet at the
flyer's thickness from the target's rear face, x0 = 4 - 2 = 2 mm in the target's initial
coordinates (the wave kinematics of a symmetric impact). Checked: the failed particles (damage 1,
located by their initial positions through `id`) are centred there and lie in a narrow band (their spread); the
scab behind them flies off (its mass-averaged velocity is reported); mass and momentum are exact
and the total energy is conserved (failure removes tension, not energy).
Strong target (spallPressure 5 GPa, above the largest tension): nothing fails, and the largest
tension reached is reported. Exits non-zero past the thresholds (measured values in comments).
"""
import os
import sys

import numpy as np
from eraValidation import conservation, frames, read_vtp, report

spalling, strong = (os.path.abspath(a) for a in sys.argv[1:3])
dx, spallPlane = 1e-5, 2e-3


def target(case):
    out = []
    for path in frames(case, "target"):
        d = read_vtp(path, ("id", "damage", "v", "m", "p"))
        d["x"], d["v"] = d["x"][:, 0], d["v"][:, 0]
        out.append(d)
    return out


checks = []
history = target(spalling)
start, end = history[0], history[-1]
initial = dict(zip(start["id"], start["x"]))
x0 = np.array([initial[i] for i in end["id"]])
failed = x0[end["damage"] >= 1]
centre = failed.mean() if failed.size else float("nan")
checks.append((failed.size > 0, f"spallPressure 1 GPa: {failed.size} particles failed"))
# measured: centre 1.9960 mm (-0.4 dx), band 1.835 to 2.165 mm, and after a change that only
# reordered round-off in the pair loop 1.9800 mm (-2.0 dx), band 1.795 to 2.165 mm: failure is a
# threshold event, and which particles at the band's edges cross it follows the round-off
checks.append((abs(centre - spallPlane) < 2.5 * dx,
               f"spall plane (centre of the failed band) at x0 = {1e3 * centre:.4f} mm, "
               f"predicted {1e3 * spallPlane:.1f} mm (fails beyond 2.5 dx = 0.025 mm)"))
band = (failed.min(), failed.max()) if failed.size else (np.nan, np.nan)
# The band's width as the spread (standard deviation) of the failed particles' initial positions:
# its edges are single particles crossing the threshold by round-off (1.835, 1.795, then 1.745 mm
# after the pair loop computed each pair once, with two particles at 1.745-1.755 mm detached from
# the band 1.835-2.165 mm), its spread is not. Limit: the spread of a band filling 1.75 to 2.25 mm,
# 0.5 mm / sqrt(12) = 0.144 mm. Measured 0.098 mm (band 1.835-2.165) and 0.108 mm (the last).
spread = failed.std() if failed.size else np.nan
checks.append((spread < 0.5e-3 / np.sqrt(12),
               f"failed band x0 = {1e3 * band[0]:.3f} to {1e3 * band[1]:.3f} mm, spread {1e3 * spread:.3f} mm "
               f"(fails beyond 0.144 mm, a band filling 1.75 to 2.25 mm)"))
scab = x0 > band[1]
scabVelocity = (end["m"][scab] * end["v"][scab]).sum() / end["m"][scab].sum()
# measured 184.2 m/s (ideal acoustic spall: 200 m/s; the tension before failure slows it)
checks.append((170 < scabVelocity < 200, f"scab velocity {scabVelocity:.1f} m/s (fails outside 170 to 200 m/s)"))
first, last = conservation(spalling)
checks.append((last["mass"] == first["mass"], f"mass {last['mass']!r} (exact)"))
checks.append((abs(last["momentum_x"] / first["momentum_x"] - 1) < 1e-12,
               f"momentum {last['momentum_x']!r} (initially {first['momentum_x']!r}, round-off)"))
# measured -3.72e-6 and -2.72e-6 (the two runs above)
checks.append((abs(last["dE/E0"]) < 5e-6, f"energy change dE/E0 = {last['dE/E0']:+.2e} (fails beyond 5e-6)"))

strongFrames = target(strong)
strongFailed = sum(int((f["damage"] >= 1).sum()) for f in strongFrames)
tension = -min(f["p"].min() for f in strongFrames)
checks.append((strongFailed == 0, f"spallPressure 5 GPa: {strongFailed} particles failed (largest tension sampled "
                                  f"{tension / 1e9:.2f} GPa)"))
sys.exit(report(checks))
