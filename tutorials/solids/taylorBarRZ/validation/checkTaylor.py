#!/usr/bin/python3
"""Taylor bar of the DynELA benchmark in r-z (reference-data.md 2.3): a 42CrMo4 bar, L0 = 32.4 mm,
R0 = 3.2 mm, at 287 m/s onto a rigid frictionless wall, compared at t = 80 us with DynELA's final
length and diameter (Abaqus's in brackets); the peak equivalent plastic strain is reported. The
readings are etc/python/eraTaylor.py's.

    checkTaylor.py CASE            checks, exits non-zero past a threshold
    checkTaylor.py CASE -values    one CSV line, no checks (bench/taylorConvergence):
                                   L, D (surface), L, D (centres), epsP max, dE/E0, t
"""
import sys

from eraTaylor import main

sys.exit(main("rz", {
    "L0": 32.4e-3, "R0": 3.2e-3, "tEnd": 80e-6,
    "Troom": 20.0, "Cp": 460.0 / 0.9,  # C, J/kg/K: the case's heatCapacity (Taylor-Quinney 0.9)
    # reference-data.md 2.3 (pantale/DynELA-v.-4.0: Documentation/Samples-Impacts.tex)
    "reference": {"L": 26.52e-3, "D": 11.15e-3, "epsP": 1.78, "source": "DynELA",
                  "other": {"L": 26.56e-3, "D": 11.16e-3, "epsP": 1.81, "source": "Abaqus"}},
    "target": 0.03,  # the target for L_f and D_f
    # measured (README.md), density hybridSummation: L +0.02 %, D -0.68 % (the reading moves by
    # whole particles, s/2 = 0.25 %), dE/E0 +3.5e-5 (continuity: +0.05 %, -2.81 %, -2.2e-5)
    "limits": {"L": 0.005, "D": 0.01, "energy": 4.5e-5},
}))
