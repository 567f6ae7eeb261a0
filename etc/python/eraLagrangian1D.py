"""A one-dimensional Lagrangian finite-difference hydrocode (von Neumann & Richtmyer 1950: a
staggered grid, nodal velocities, cell-centred density, energy and pressure) for layered slabs of
Mie-Gruneisen metal and JWL explosive, lit by the same programmed burn as eraSPH's
(src/physics/ProgrammedBurn.cpp: F = min(1, (t - t_l) D / (burnWidth h)), p = F p_JWL). An
independent reference for the SPH plate velocities of the Gurney tutorials, where Gurney's
formula is only the terminal estimate (reference-data.md section 4: "compare the SPH plate
velocity against a 1-D Lagrangian hydro run").

Per step: nodal forces from the jump of p + q, u += dt f / m_node, x += dt u, the new cell
volumes, and e -= (p_mean + q) dV with p_mean the mean of p before and after (a predictor with
the old energy): second order and conservative to the time step. The artificial viscosity is
q = rho (c_q^2 du^2 - c_l c du) in compression. The outer faces are free (p = 0 beyond), or the
left one a rigid wall.
"""
import numpy as np

import eraDetonation


def mie_gruneisen(rho0, c0, s, gamma0):
    """p(rho, e) of src/materials/MieGruneisen.cpp (the Hugoniot capped at eta = 0.9/s)."""
    def pressure(rho, e):
        k0 = rho0 * c0 * c0
        eta = np.minimum(1 - rho0 / rho, 0.9 / s)
        d = 1 - s * eta
        pH = k0 * eta / (d * d)
        eH = pH * eta / (2 * rho0)
        return np.where(rho > rho0, pH + gamma0 * rho0 * (e - eH), k0 * (rho / rho0 - 1) + gamma0 * rho0 * e)
    return pressure


def jwl(rho0, A, B, R1, R2, omega):
    """p(rho, e) of src/materials/JonesWilkinsLee.cpp (eraDetonation.jwl without the sound speed)."""
    state = eraDetonation.jwl(rho0, A, B, R1, R2, omega)
    return lambda rho, e: state(rho, e)[0]


class Layer:
    """A slab `thickness` thick in `cells` cells at rho0 and e0 with its pressure(rho, e), a sound
    speed scale for the time step, and, for an explosive, its detonation velocity."""
    def __init__(self, thickness, cells, rho0, pressure, soundSpeed, e0=0.0, detonationVelocity=None):
        self.thickness, self.cells, self.rho0, self.pressure = thickness, cells, rho0, pressure
        self.soundSpeed, self.e0, self.detonationVelocity = soundSpeed, e0, detonationVelocity


def steel4340(thickness, cells):
    """A plate of the library's etc/materials/steel4340 (Mie-Gruneisen; no strength)."""
    return Layer(thickness, cells, 7830, mie_gruneisen(7830, 4568, 1.49, 2.17), 4568)


def composition_b(thickness, cells):
    """A charge of the library's etc/materials/compositionB at e = E0/rho0, D = 7980 m/s."""
    return Layer(thickness, cells, 1717, jwl(*eraDetonation.COMPOSITION_B), 5000, e0=8.5e9 / 1717,
                 detonationVelocity=7980)


def run(layers, start, detonatorAt, tEnd, sampleTimes, burnWidth=1.5 * 1.3, cq=2.0, cl=1.0, courant=0.3,
        leftWall=False):
    """Layers from left to right, the first starting at x = `start`; a plane detonator at
    x = `detonatorAt` at t = 0 (burnWidth in cells: eraSPH's burnWidth 1.5 times h = 1.3 dx);
    `leftWall`: the left face is a rigid wall (a symmetry plane) instead of free.
    Returns, at each sample time, t and the mass-averaged velocity of each inert layer."""
    x, m, e, cref, D, which = [start], [], [], [], [], []
    for k, layer in enumerate(layers):
        dx = layer.thickness / layer.cells
        x += list(x[-1] + dx * np.arange(1, layer.cells + 1))
        m += [layer.rho0 * dx] * layer.cells
        e += [layer.e0] * layer.cells
        cref += [layer.soundSpeed] * layer.cells
        D += [layer.detonationVelocity or 0.0] * layer.cells
        which += [k] * layer.cells
    x, m, e, cref, D, which = map(np.array, (x, m, e, cref, D, which))
    explosive = D > 0
    dx0 = x[1:] - x[:-1]
    centre = 0.5 * (x[1:] + x[:-1])
    lighting = np.abs(centre - detonatorAt) / np.where(explosive, D, 1)
    u = np.zeros(len(x))
    mNode = np.zeros(len(x))
    mNode[:-1] += m / 2
    mNode[1:] += m / 2
    fraction = np.zeros(len(m))
    inert = [k for k, layer in enumerate(layers) if not layer.detonationVelocity]

    def pressure(rho, e, t):
        p = np.empty_like(rho)
        for k, layer in enumerate(layers):
            p[which == k] = layer.pressure(rho[which == k], e[which == k])
        burnt = np.where(explosive, np.maximum(fraction, np.clip((t - lighting) * D / (burnWidth * dx0), 0, 1)), 0)
        return p * np.where(explosive, burnt, 1.0), burnt

    rho = m / dx0
    t = 0.0
    p, fraction = pressure(rho, e, t)
    samples, nextSample = [], 0
    while nextSample < len(sampleTimes):
        c = np.sqrt(np.maximum(cref ** 2, np.abs(p) / rho))
        du = u[1:] - u[:-1]
        dt = min(courant * np.min((x[1:] - x[:-1]) / (c + 4 * np.abs(du))), sampleTimes[nextSample] - t) \
            if sampleTimes[nextSample] > t else 0.0
        if dt > 0:
            q = np.where(du < 0, rho * (cq * du * du - cl * c * du), 0.0)
            sigma = p + q
            force = np.zeros(len(x))
            force[1:-1] = sigma[:-1] - sigma[1:]
            force[0], force[-1] = -sigma[0], sigma[-1]
            u = u + dt * force / mNode
            if leftWall:
                u[0] = 0.0
            x = x + dt * u
            volume = 1 / rho
            rho = m / (x[1:] - x[:-1])
            dV = 1 / rho - volume
            predicted, _ = pressure(rho, e - (p + q) * dV, t + dt)
            e = e - (0.5 * (p + predicted) + q) * dV
            t += dt
            p, fraction = pressure(rho, e, t)
        if t >= sampleTimes[nextSample]:
            cellVelocity = 0.5 * (u[:-1] + u[1:])
            samples.append([t] + [np.sum((m * cellVelocity)[which == k]) / np.sum(m[which == k]) for k in inert])
            nextSample += 1
    return np.array(samples)
