#!/usr/bin/python3
"""The symmetric Gurney sandwich as a half domain (reference-data.md section 4): the plate's
mass-averaged velocity (postProcessing/plateVelocity) against the 1D Lagrangian run of the same
slabs with the same rigid mid-plane (etc/python/eraLagrangian1D.py, twice the SPH resolution)
over the whole history, and against Gurney's (M/C_half + 1/3)^(-1/2) sqrt(2E) with
M/C_half = 2.565 and sqrt(2E) = 2.70 km/s: 1586 m/s (Uintah's regression value) at the end.

    checkSymmetric.py CASE
"""
import os
import sys

import numpy as np

from eraGurney import compare, history, plate_history, symmetric
from eraLagrangian1D import composition_b, run, steel4340
from eraValidation import conservation, report

case = os.path.abspath(sys.argv[1])
GURNEY = 2700 * symmetric(7830 * 2.2498e-3 / (1717 * 4e-3))
t, v = plate_history(case, "plateVelocity")
samples = np.arange(0, t[-1] * (1 + 1e-12), 0.5e-6)
lagrangian = run([composition_b(4e-3, 400), steel4340(2.2498e-3, 225)],
                 start=0.0, detonatorAt=0.0, tEnd=t[-1], sampleTimes=samples, leftWall=True)
worst, end, vSph = compare(t, v, samples, lagrangian[:, 1])
gurney = vSph[-1] / GURNEY - 1
print(f"plate velocity at t = {1e6 * t[-1]:.1f} us: {vSph[-1]:.1f} m/s; Lagrangian 1D {lagrangian[-1, 1]:.1f} m/s "
      f"({100 * end:+.2f} %); Gurney {GURNEY:.1f} m/s ({100 * gurney:+.2f} %)")
print(history(samples, vSph, lagrangian[:, 1], 8))
# measured (README.md): the largest difference from 2 us on 0.64 %, Gurney +0.20 %, dE/E0 +7.5e-5;
# limits 1.2x (Gurney: 0.5 points above)
first, last = conservation(case)
checks = [(worst < 0.0077, f"largest |v_SPH - v_Lagrangian| from 2 us on {100 * worst:.2f} % (fails beyond 0.77 %)"),
          (abs(gurney) < 0.007, f"final velocity {100 * gurney:+.2f} % from Gurney's 1586 m/s (fails beyond 0.70 %)"),
          (abs(last["dE/E0"]) < 9e-5, f"total energy dE/E0 = {last['dE/E0']:+.2e} (fails beyond 9e-5)")]
sys.exit(report(checks))
