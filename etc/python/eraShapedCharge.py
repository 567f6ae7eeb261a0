"""Jet velocity estimates of a conical shaped charge (reference-data.md section 6): the
Pugh-Eichelberger-Rostoker (PER) unsteady theory with each liner element's collapse velocity V0
from the open-faced Gurney sandwich (section 4) of its local M/C.

For the cone of the `shapedCharge` generator (outer surface from the apex on the axis at
z_a = L1 - R / tan(alpha) to the base circle r = R on the front face z = L1, half-angle alpha =
theta / 2), an element at the fraction s of the slant has M = rho_liner h and the explosive
C = rho_e t_e along the outward normal, t_e the distance to the charge's side r = R or to its
rear face z = 0, whichever is nearer. Then, with U = D / cos(alpha) (axial detonation),
    V0 = sqrt(2E) / sqrt(((1 + 2 M/C)^3 + 1) / (6 (1 + M/C)) + M/C),
    sin(delta) = V0 / (2 U),  beta = alpha + 2 delta,
    V_j = V0 / sin(beta / 2) cos(alpha + delta - beta / 2).
The 1D Gurney V0 is an upper bound (the liner does not reach it before it collapses), and the
apex elements, which form the tip, are the least steady: a sanity band, not a reference."""
import numpy as np


def per_jet_velocity(s, diameter, length, thickness, cone_angle, rho_liner, rho_explosive, detonation_velocity,
                     gurney_velocity):
    """V_j (and V0, M/C) of the liner element at slant fraction s (array, apex 0 to base 1)."""
    R = diameter / 2
    alpha = np.radians(cone_angle / 2)
    apex = length - R / np.tan(alpha)
    s = np.asarray(s, dtype=float)
    zc, rc = apex + s * R / np.tan(alpha), s * R
    t_e = np.minimum((R - rc) / np.cos(alpha), zc / np.sin(alpha))
    mc = rho_liner * thickness / (rho_explosive * t_e)
    v0 = gurney_velocity / np.sqrt(((1 + 2 * mc) ** 3 + 1) / (6 * (1 + mc)) + mc)
    delta = np.arcsin(v0 / (2 * detonation_velocity / np.cos(alpha)))
    beta = alpha + 2 * delta
    return v0 / np.sin(beta / 2) * np.cos(alpha + delta - beta / 2), v0, mc


def per_tip_band(diameter, length, thickness, cone_angle, rho_liner, rho_explosive, detonation_velocity,
                 gurney_velocity, apex_share=0.3):
    """The PER jet velocities of the elements of the first `apex_share` of the slant (those
    that make the jet's head): (lowest, highest)."""
    vj, _, _ = per_jet_velocity(np.linspace(0.02, apex_share, 50), diameter, length, thickness, cone_angle,
                                rho_liner, rho_explosive, detonation_velocity, gurney_velocity)
    return vj.min(), vj.max()
