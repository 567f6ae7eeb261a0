#!/usr/bin/python3
"""The open-faced sandwich (reference-data.md section 4): the plate's mass-averaged velocity
(postProcessing/plateVelocity) against
  - an independent 1D Lagrangian finite-difference run of the same slabs, equations of state and
    programmed burn (etc/python/eraLagrangian1D.py, 100 + 400 cells: twice the SPH resolution),
    over the whole history: the largest difference from 2 us on, and the difference at the end;
  - the Gurney formula V = sqrt(2E) [(1 + (1 + 2M/C)^3) / (6 (1 + M/C)) + M/C]^(-1/2) with
    sqrt(2E) = 2.70 km/s for Composition B and M/C = 1.14: 1356 m/s (Uintah's regression value).
    Gurney's gas has a linear velocity profile and a finite useful energy; the planar products go
    on pushing the plate, so the SPH and Lagrangian velocities pass Gurney's at about 3 us and go
    on rising slowly (reported against it at the end, and checked with a measured limit).
Total energy (the chemical energy included): checked.

    checkGurney.py CASE [-strength]   (-strength: the Johnson-Cook plate of validation/validate:
                                       reported against the same references)
"""
import os
import sys

import numpy as np

from eraGurney import compare, history, open_faced, plate_history
from eraLagrangian1D import composition_b, run, steel4340
from eraValidation import conservation, report

strength = "-strength" in sys.argv
case = os.path.abspath([a for a in sys.argv[1:] if not a.startswith("-")][0])

# Gurney (reference-data.md section 4)
GURNEY = 2700 * open_faced(7830 * 1e-3 / (1717 * 4e-3))

t, v = plate_history(case, "plateVelocity")
v = -v

samples = np.arange(0, t[-1] * (1 + 1e-12), 0.5e-6)
lagrangian = run([steel4340(1e-3, 100), composition_b(4e-3, 400)],
                 start=-1e-3, detonatorAt=4e-3, tEnd=t[-1], sampleTimes=samples)
vLag = -lagrangian[:, 1]
worst, end, vSph = compare(t, v, samples, vLag)
gurney = vSph[-1] / GURNEY - 1
crossing = samples[np.argmax(vSph >= GURNEY)]
print(f"plate velocity at t = {1e6 * t[-1]:.1f} us: {vSph[-1]:.1f} m/s; Lagrangian 1D {vLag[-1]:.1f} m/s "
      f"({100 * end:+.2f} %); Gurney {GURNEY:.1f} m/s ({100 * gurney:+.2f} %), reached at {1e6 * crossing:.2f} us")
print(history(samples, vSph, vLag, 4))
if strength:
    sys.exit(0)
# measured (README.md): the largest difference from 2 us on is the final one, -0.93 % (-0.25 % at
# twice the resolution), Gurney +5.44 % at 20 us, dE/E0 +7.4e-5 (the time integration of the
# burn's pressure ramp); limits about 1.2x
first, last = conservation(case)
checks = [
    (worst < 0.011, f"largest |v_SPH - v_Lagrangian| from 2 us on: {100 * worst:.2f} % of the final velocity "
                    "(fails beyond 1.1 %)"),
    (abs(end) < 0.011, f"final velocity {100 * end:+.2f} % from the Lagrangian run (fails beyond 1.1 %)"),
    (abs(gurney) < 0.065, f"final velocity {100 * gurney:+.2f} % from Gurney's 1356 m/s (fails beyond 6.5 %)"),
    (abs(last["dE/E0"]) < 9e-5, f"total energy dE/E0 = {last['dE/E0']:+.2e} (fails beyond 9e-5)"),
]
sys.exit(report(checks))
