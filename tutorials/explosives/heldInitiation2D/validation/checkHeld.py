#!/usr/bin/python3
"""Held initiation (reference-data.md section 5): a 2 mm copper rod at `speed` onto bare
Composition B, k = 35 mm^3/us^2. From postProcessing/programmedBurn/0/held.dat: the first
evaluation's v0 and d against the rod's set-up speed and width, and the outcome against
v^2 d >= k; from the last frame: a lit charge burns (the farthest burnt particle against
each particle lit at t_init + r/D from the contact point), an unlit one has no lit particle.

    checkHeld.py CASE SPEED [WIDTH] [-covered]   (m/s, m; the width 2e-3 by default)

With -covered (the sandwich variant: the rod strikes a 2 mm steel cover over the charge) the
evaluation is at the cover, and a lit charge is lit at its particle nearest the contact when the
strike's shock has crossed the cover: the check reads that point and time from the lighting
times (their least) and checks every particle against t_l + r/D from there, the point within one
spacing of the charge's face under the contact and the crossing time against the cover's 2 mm.
"""
import os
import sys

import numpy as np

from eraValidation import frames, read_vtp, report

covered = "-covered" in sys.argv
args = [a for a in sys.argv[1:] if a != "-covered"]
case, speed = os.path.abspath(args[0]), float(args[1])
WIDTH = float(args[2]) if len(args) > 2 else 2e-3
SPACING, COVER = 2e-4, 2e-3
K, D = 35e-9 / 1e-12, 7980.0
rows = np.atleast_2d(np.loadtxt(os.path.join(case, "postProcessing", "programmedBurn", "0", "held.dat")))
t0, xc, yc, v0, d, crit, k, lit = rows[0, [0, 1, 2, 4, 5, 6, 7, 8]]
expected = speed ** 2 * WIDTH >= K
print(f"{len(rows)} evaluation(s); the first at t = {1e9 * t0:.1f} ns, contact ({1e3 * xc:.3f}, {1e3 * yc:.3f}) mm: "
      f"v0 {v0:.1f} m/s (rod {speed:.0f}), d {1e3 * d:.4f} mm (rod {1e3 * WIDTH:g}), v0^2 d {crit * 1e-3:.2f} mm^3/us^2 "
      f"(k {k * 1e-3:.0f}): {'initiated' if lit else 'not initiated'}")
start = read_vtp(frames(case, "charge")[0], ["id"])
f = read_vtp(frames(case, "charge")[-1], ["burnFraction", "lightingTime", "id"])
x0 = start["x"][np.argsort(start["id"])]
order = np.argsort(f["id"])
lighting, burnt = f["lightingTime"][order], f["burnFraction"][order] > 0.5
checks = [(abs(v0 / speed - 1) < 1e-3, f"v0 {v0:.2f} m/s within 0.1 % of the rod's {speed:.0f} m/s (measured: exact)"),
          (abs(d / WIDTH - 1) < 1e-3, f"d {1e3 * d:.4f} mm within 0.1 % of the rod's {1e3 * WIDTH:g} mm (measured: exact)"),
          (bool(lit) == expected, f"{'initiated' if lit else 'not initiated'} on the first evaluation, as v^2 d "
                                  f"{'>=' if expected else '<'} k")]
if expected:
    # each particle lit at t_init + its distance from the contact point / D (the distance from
    # its set-up position: the charge has hardly moved by t_init)
    if covered:
        first = int(np.argmin(lighting))
        tl, xl, yl = lighting[first], x0[first, 0], x0[first, 1]
        crossing = COVER / (tl - t0)
        print(f"     lit at ({1e3 * xl:.3f}, {1e3 * yl:.3f}) mm, t = {1e9 * tl:.1f} ns: {1e9 * (tl - t0):.1f} ns after the "
              f"strike, the cover's 2 mm crossed at {crossing:.0f} m/s")
        checks.append((abs(xl - xc) <= SPACING and -SPACING <= yl <= 0,
                       "lit at the charge's particle under the contact, within one spacing of its face"))
        # measured: 5866 m/s (the shocked cover's sound speed; its c0 is 4568 m/s)
        checks.append((4568 <= crossing <= 7000, f"the cover crossed at {crossing:.0f} m/s, between the steel's c0 "
                                                  "4568 m/s and 7000 m/s"))
    else:
        tl, xl, yl = t0, xc, yc
    predicted = tl + np.hypot(x0[:, 0] - xl, x0[:, 1] - yl) / D
    error = np.max(np.abs(lighting - predicted)) * D
    print(f"     lighting times against t_init + r/D: largest difference {1e6 * error:.3f} um of travel; at t = "
          f"{1e6 * f['t']:.2f} us {burnt.sum()} of {len(burnt)} particles burnt")
    checks.append((error < 0.02e-3, f"lighting times within {1e6 * error:.3f} um of travel of t_init + r/D (fails beyond 20 um)"))
    checks.append((burnt.sum() > 0 and np.all(burnt[predicted < f["t"] - SPACING / D * 2]),
                   "every particle the front has passed by 2 spacings is burnt"))
else:
    checks.append((burnt.sum() == 0 and np.all(lighting >= 1e30), f"no particle lit or burnt ({burnt.sum()})"))
    checks.append((not rows[:, 8].any(), f"no evaluation initiated ({len(rows)} evaluations)"))
sys.exit(report(checks))
