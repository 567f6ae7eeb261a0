#!/usr/bin/python3
"""Spherical Sedov-Taylor blast at t = 0.08 (reference-data.md 1.2: gamma 1.4, alpha 0.851072,
xi0 = 1.0328, E = 1, rho0 = 1; R = xi0 (E t^2/rho0)^(1/5) = 0.3760), from the VTK output:

- shock radius: where the shell-mean radial velocity crosses u2/2, half-way between the gas at
  rest ahead of the shock and the exact post-shock velocity u2 = 2 Rdot/(gamma+1) behind it
  (scanning inward, linear interpolation between shells), against R. The density profile of the
  similarity solution is a spike (6 rho0 at the front, falling steeply inward) that SPH smooths
  over a kernel width; its half-jump level 3.5 is never reached by the shell means at this
  resolution, so the velocity marks the front here: its exact profile is a step that decays
  only gently behind the front, not a spike.
  The radius of the densest shell and the half-maximum of the density spike are printed too.
- peak shell-mean density against the strong-shock limit 6 rho0;
- total energy sum m (v^2/2 + e): relative change between the first (t = 0) and last output;
- mass: the particle count and the total mass unchanged since t = 0 (masses are constant: exact
  to summation rounding), and the lattice mass equal to rho0 L^3 (the octant, L = 0.448).

Shells are dx/2 wide (dx = (m/rho0)^(1/3) from the particle mass; more than 1000 particles in a
shell at the shock). Exits non-zero past the thresholds; the measured values are in README.md
and next to each threshold. All resolutions of the convergence study in README.md (same L and
t) use this script unchanged: `validation/validate` in a copy with another dx.
"""
import glob
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
t_end, E, rho0, gamma, alpha, L = 0.08, 1.0, 1.0, 1.4, 0.851072, 0.448

# Thresholds: measured on the octant at dx = 0.014 (32768 particles, README.md), x1.2 plus a small margin.
max_shock_error = 0.018    # measured +1.47 % (the target is 2 %)
min_peak_density = 3.37    # measured 3.847: deficit 2.153 from 6, x1.2 + 0.05 -> fail below 3.37
max_energy_change = 2.7e-4  # measured -2.18e-4 (x1.2 = 2.62e-4)
max_mass_change = 1e-12    # measured 0 (4e-16 would be one rounding of the sum)
max_lattice_error = 1e-9   # measured 4.4e-16 (6.7e-13 when dx is written with 12 digits)


def read(index):
    """(time, x, fields) of all particle sets at the index-th VTK output."""
    sets = sorted(d for d in os.listdir(os.path.join(case, "VTK")) if os.path.isdir(os.path.join(case, "VTK", d)))
    xs, fields, time_value = [], {}, None
    for body in sets:
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(sorted(glob.glob(os.path.join(case, "VTK", body, body + "_*.vtp")))[index])
        reader.Update()
        out = reader.GetOutput()
        time_value = out.GetFieldData().GetArray("TimeValue").GetValue(0)
        xs.append(vtk_to_numpy(out.GetPoints().GetData()))
        for name in ("m", "rho", "v", "e"):
            fields.setdefault(name, []).append(vtk_to_numpy(out.GetPointData().GetArray(name)))
    return time_value, np.concatenate(xs), {k: np.concatenate(v) for k, v in fields.items()}


def energy(f):
    return np.sum(f["m"] * (0.5 * np.sum(f["v"] ** 2, axis=1) + f["e"]))


t0, _, f0 = read(0)
t, x, f = read(-1)
R = (E * t * t / (alpha * rho0)) ** 0.2
u2 = 2 * (2 * R / (5 * t)) / (gamma + 1)
dx = (f0["m"][0] / rho0) ** (1 / 3)
width = dx / 2

r = np.linalg.norm(x, axis=1)
ur = np.sum(f["v"] * x, axis=1) / np.maximum(r, 1e-300)
shell = np.floor(r / width).astype(int)
count = np.bincount(shell)
centres = (np.arange(len(count)) + 0.5) * width


def shell_mean(q):
    return np.bincount(shell, weights=q) / np.maximum(count, 1)


def crossing(means, level):
    """Outermost radius where the shell means rise above level, scanning inward."""
    k = max(i for i in range(len(means) - 1) if count[i] > 0 and means[i] > level)
    return centres[k] + (means[k] - level) / (means[k] - means[k + 1]) * width


mean_rho, mean_u = shell_mean(f["rho"]), shell_mean(ur)
shock = crossing(mean_u, u2 / 2)
peak = mean_rho.max()
peak_at = centres[mean_rho.argmax()]
half_max = crossing(mean_rho, (rho0 + peak) / 2)
dE = energy(f) / energy(f0) - 1
mass0, mass = np.sum(f0["m"]), np.sum(f["m"])
mass_change = abs(mass / mass0 - 1)
lattice_error = abs(mass0 / (rho0 * L ** 3) - 1)

print(f"t = {t:.4g}: {len(r)} particles, dx = {dx:.5g}, R/dx = {R / dx:.1f}; exact R = {R:.4f}, u2 = {u2:.4f}")
print(f"     density: densest shell at r = {peak_at:.4f} ({100 * (peak_at / R - 1):+.2f} %), leading "
      f"half-maximum at {half_max:.4f} ({100 * (half_max / R - 1):+.2f} %), densest particle {f['rho'].max():.2f}")
checks = [
    (abs(t - t_end) < 1e-9 and t0 == 0, f"outputs at t = {t0} and {t}"),
    (abs(shock / R - 1) < max_shock_error,
     f"shock radius {shock:.4f} (u = u2/2; exact {R:.4f}; error {100 * (shock / R - 1):+.2f} %, fails beyond "
     f"{100 * max_shock_error:.1f} %)"),
    (peak > min_peak_density,
     f"peak shell-mean density {peak:.3f} (exact 6 at the shock; fails below {min_peak_density})"),
    (abs(dE) < max_energy_change,
     f"total energy change {dE:+.3e} (relative, t = 0 to {t:.4g}; fails beyond {max_energy_change:.1e})"),
    (len(f["m"]) == len(f0["m"]) and mass_change < max_mass_change,
     f"mass {mass:.15g}: relative change {mass_change:.1e} since t = 0, {len(f['m'])} particles (fails beyond "
     f"{max_mass_change:.0e} or if a particle is lost)"),
    (lattice_error < max_lattice_error,
     f"initial mass against rho0 L^3 = {rho0 * L ** 3:.6g}: relative error {lattice_error:.1e} (fails beyond "
     f"{max_lattice_error:.0e})"),
]
failed = False
for ok, message in checks:
    print(("ok   " if ok else "FAIL ") + message)
    failed |= not ok
sys.exit(1 if failed else 0)
