#!/usr/bin/python3
"""OFHC copper Taylor bar in r-z (reference-data.md 2.3): L0 = 32.4 mm, R0 = 3.2 mm, 227 m/s onto
a rigid frictionless wall, t = 80 us. Its reference is not verified (reference-data.md quotes
L_f = 21.4-21.7 mm and R_f = 7.0 mm for a bilinear-plasticity version as UNVERIFIED; this case
uses Johnson-Cook), so the final length and diameter are reported, beside the 3D tutorial's
(solids/taylorBarCopper3D at 0.4 mm), and not checked; the run's integrity and conservation are.
The readings are etc/python/eraTaylor.py's.

    checkTaylor.py CASE            checks, exits non-zero past a threshold
    checkTaylor.py CASE -values    one CSV line, no checks
"""
import sys

from eraTaylor import main

sys.exit(main("rz", {
    "L0": 32.4e-3, "R0": 3.2e-3, "tEnd": 80e-6,
    "Troom": 24.85, "Cp": 383.0,  # C (298 K), J/kg/K: etc/materials/copperOFHC
    "reference": {"L": 21.55e-3, "D": 14.0e-3, "epsP": None, "source": "UNVERIFIED bilinear",
                  "other": {"L": 19.66e-3, "D": 13.42e-3, "epsP": 2.17, "source": "taylorBarCopper3D"}},
    "limits": None,  # reported only: the reference is not verified
    "energyLimit": 5e-5,  # measured -3.67e-5 (README.md: +6.41e-4 without the density blend)
}))
