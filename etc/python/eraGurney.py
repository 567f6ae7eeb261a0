"""Gurney's terminal plate velocities (reference-data.md section 4) and the plate-velocity
histories of the explosives tutorials (a `setAverage` function object per plate)."""
import os

import numpy as np

from eraValidation import read_columns


def open_faced(MC):
    """V / sqrt(2E) of a plate M on a charge C with a free back face."""
    return ((1 + (1 + 2 * MC) ** 3) / (6 * (1 + MC)) + MC) ** -0.5


def symmetric(MC_half):
    """V / sqrt(2E) of each plate M of a symmetric sandwich, C_half the charge per plate (the
    half domain with a symmetry plane)."""
    return (MC_half + 1.0 / 3.0) ** -0.5


def asymmetric(MC, NC):
    """(V_M, V_N) / sqrt(2E) of a flyer M and a back plate N on both sides of a charge C (the ERA
    sandwich): A = (1 + 2M/C) / (1 + 2N/C), V_M = [(1 + A^3) / (3 (1 + A)) + (N/C) A^2 + M/C]^(-1/2),
    V_N = A V_M (the other way)."""
    A = (1 + 2 * MC) / (1 + 2 * NC)
    vM = ((1 + A ** 3) / (3 * (1 + A)) + NC * A * A + MC) ** -0.5
    return vM, A * vM


def plate_history(case, name):
    """Time and the mass-averaged x velocity of the setAverage function object `name`."""
    header, rows = read_columns(os.path.join(case, "postProcessing", name, "0", "setAverage.dat"))
    return rows[:, header.index("Time")], rows[:, header.index("v_x")]


def history(tLag, vSph, vLag, every):
    """One line of the SPH and Lagrangian speeds at every `every`-th sample time."""
    return "     t (us) / SPH / Lagrangian (m/s): " + "  ".join(
        f"{1e6 * a:.0f}/{b:.0f}/{c:.0f}" for a, b, c in zip(tLag[::every], vSph[::every], vLag[::every]))


def compare(t, vSph, tLag, vLag, after=2e-6):
    """The SPH history at the Lagrangian sample times: (largest |difference| after `after`
    relative to the final Lagrangian speed, final relative difference, SPH at the samples)."""
    v = np.interp(tLag, t, vSph)
    late = tLag >= after
    return np.max(np.abs(v - vLag)[late]) / abs(vLag[-1]), v[-1] / vLag[-1] - 1, v
