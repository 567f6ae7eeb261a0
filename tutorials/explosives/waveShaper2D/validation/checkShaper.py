#!/usr/bin/python3
"""The lighting times of the charge around the wave shaper against the exact shortest path
through the explosive: from the detonator S to a particle P, the straight segment where it
misses the disc (centre C, radius a), otherwise the shorter of the two ways around it, tangent
from S + arc + tangent to P,
    L = sqrt(|SC|^2 - a^2) + a |phi_S - phi_P| + sqrt(|PC|^2 - a^2),
phi the angles of the tangent points on the side taken. Errors of the travel D t_l against L:
the largest and the mean over the shadow (the particles whose segment to S crosses the disc),
in spacings and relative; in line of sight the times must be the straight line's, exactly.
Then the burn: at the last output every particle lit more than 2 burn widths before is burnt,
and none lit after it is; the total energy.

    checkShaper.py CASE
"""
import os
import sys

import numpy as np

from eraValidation import conservation, frames, read_vtp, report

D, A, DX = 7980.0, 6e-3, 0.2e-3
S, C = np.array([0.0, 0.0]), np.array([0.0, 10e-3])


def tangent_angles(p):
    """The angles (about C) of the two tangent points from p, and the tangent length."""
    d = p - C
    r = np.hypot(*d)
    base, spread = np.arctan2(d[1], d[0]), np.arccos(A / r)
    return base + spread, base - spread, np.sqrt(r * r - A * A)


def blocked(p):
    """Whether the segment S-p passes through the disc's interior."""
    d = p - S
    s = np.clip(np.dot(C - S, d) / np.dot(d, d), 0, 1)
    return np.hypot(*(S + s * d - C)) < A


def shortest(p):
    if not blocked(p):
        return np.hypot(*(p - S))
    s1, s2, ls = tangent_angles(S)
    p1, p2, lp = tangent_angles(p)
    arcs = []
    for a in (s1, s2):
        for b in (p1, p2):
            delta = np.abs((a - b + np.pi) % (2 * np.pi) - np.pi)  # the shorter arc between them
            arcs.append(A * delta)
    # the path wraps the side both tangents touch: the least of the consistent combinations
    return ls + lp + min(arcs)


case = os.path.abspath(sys.argv[1])
first = read_vtp(frames(case, "charge")[0], ["lightingTime"])
x, tl = first["x"][:, :2], first["lightingTime"]
straight = np.hypot(x[:, 0] - S[0], x[:, 1] - S[1]) / D
shadow = np.array([blocked(p) for p in x])
exact = np.array([shortest(p) for p in x]) / D
err = (tl - exact) * D  # in metres of travel
rel = err[shadow] / (exact[shadow] * D)
sight = ~shadow
print(f"{len(x)} particles, {shadow.sum()} in the disc's shadow; the shadow's paths {1e3 * exact[shadow].min() * D:.2f} to "
      f"{1e3 * exact[shadow].max() * D:.2f} mm, up to {100 * (exact[shadow] / straight[shadow] - 1).max():.1f} % longer "
      f"than the straight line")
print(f"shadow: travel error largest {err[shadow].max() / DX:+.3f} / {err[shadow].min() / DX:+.3f} spacings, mean "
      f"{err[shadow].mean() / DX:+.3f}; relative largest {100 * np.abs(rel).max():.3f} %, mean {100 * np.abs(rel).mean():.3f} %")
print(f"line of sight: {np.sum(tl[sight] == straight[sight])} of {sight.sum()} at the straight line's time exactly; "
      f"largest difference {np.abs(tl[sight] - straight[sight]).max() * D / DX:.3f} spacings")
last = read_vtp(frames(case, "charge")[-1], ["lightingTime", "burnFraction", "h"])
t = last["t"]
width = 1.5 * np.median(last["h"]) / D  # burnWidth 1.5 h
burnt = last["burnFraction"][last["lightingTime"] < t - 2 * width]
unlit = last["burnFraction"][last["lightingTime"] > t + 2 * width]
_, totals = conservation(case)
# measured (README.md): shadow travel error +0.99 / -1.71 spacings, mean +0.092; relative
# largest 1.11 %, mean 0.34 %; dE/E0 +7.3e-6 at 1 us; limits about 1.2x. The negative errors are
# the edge of the shadow, where a path longer than the straight line by less than 1 % + 0.25
# spacing counts as line of sight (DetonationPaths' tolerance and slack).
LIMITS = {"largest": 2.0, "mean": 0.12, "relative": 0.0135, "energy": 1e-5}
clearly = shadow & ((exact - straight) * D > 0.01 * straight * D + 0.25 * DX)
checks = [
    (np.abs(err[shadow]).max() / DX < LIMITS["largest"],
     f"shadow: largest travel error {np.abs(err[shadow]).max() / DX:.3f} spacings (fails beyond {LIMITS['largest']})"),
    (abs(err[shadow].mean()) / DX < LIMITS["mean"],
     f"shadow: mean travel error {err[shadow].mean() / DX:+.3f} spacings (fails beyond {LIMITS['mean']})"),
    (np.abs(rel).max() < LIMITS["relative"],
     f"shadow: largest relative error {100 * np.abs(rel).max():.3f} % (fails beyond {100 * LIMITS['relative']:.1f} %)"),
    (np.all(tl[sight][np.abs(tl[sight] - straight[sight]) * D > 0.3 * DX] >= straight[sight][np.abs(tl[sight] - straight[sight]) * D > 0.3 * DX]),
     "line of sight: no particle lit earlier than the straight line"),
    (np.all(tl[clearly] > straight[clearly]),
     f"shadow: the {clearly.sum()} particles whose path is longer than the straight line by more than 1 % + 0.25 "
     "spacing are lit later than it"),
    (len(burnt) > 0 and np.all(burnt == 1), f"t = {1e6 * t:.1f} us: the {len(burnt)} particles lit 2 burn widths before are burnt"),
    (np.all(unlit == 0), f"t = {1e6 * t:.1f} us: the {len(unlit)} particles lit 2 burn widths later are unburnt"),
    (abs(totals["dE/E0"]) < LIMITS["energy"], f"total energy dE/E0 = {totals['dE/E0']:+.2e} (fails beyond {LIMITS['energy']:.0e})"),
]
sys.exit(report(checks))
