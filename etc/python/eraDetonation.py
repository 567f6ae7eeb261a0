"""The plane CJ detonation from a rigid wall for any products' equation of state (the
generalisation of the Mader problem, reference-data.md 1.5 and 3): the CJ state, where the
Rayleigh line touches the products' Hugoniot from (rho0, p = 0, e = q), and the Taylor wave
behind it along the CJ isentrope, where the C- invariant u - int c drho / rho is that of the CJ
point and x / t = u + c, down to rest (u = 0) at the wall's plateau."""
import numpy as np

# JWL constants (rho0, A, B, R1, R2, omega) of the library's etc/materials/compositionB
COMPOSITION_B = (1717.0, 524.2e9, 7.678e9, 4.2, 1.1, 0.34)

# the unreacted JWL (rho0, A, B, R1, R2, omega) of etc/materials/compositionB's `unreacted` entry
UNREACTED_COMPOSITION_B = (1717.0, 78000e9, -5.031e9, 11.3, 1.13, 0.8915663)


def jwl(rho0, A, B, R1, R2, omega):
    """p(rho, e) and c(rho, e) of src/materials/JonesWilkinsLee.cpp."""
    def state(rho, e):
        V = rho0 / rho
        x1, x2 = np.exp(-R1 * V), np.exp(-R2 * V)
        f = A * (1 - omega / (R1 * V)) * x1 + B * (1 - omega / (R2 * V)) * x2
        df = A * x1 * (omega / (R1 * V * V) + omega / V - R1) + B * x2 * (omega / (R2 * V * V) + omega / V - R2)
        p = f + omega * rho * e
        return p, np.sqrt(np.maximum(-(V / rho) * df + omega * e + omega * p / rho, 0))
    return state


def chapman_jouguet(state, rho0, q):
    """rho, p, u, c, e at the CJ point, and D: the least D^2 = p / (rho0 (1 - V)) on the
    Hugoniot (p solved by fixed-point iteration at each V, vectorised), on a grid refined three
    times about its least value."""
    def hugoniot(V):
        rho, p = rho0 / V, state(rho0 / V, q)[0]
        for _ in range(60):  # contracts by about omega (1 - V) / (2 V) per pass
            p = state(rho, q + 0.5 * p * (1 - V) / rho0)[0]
        return p
    lo, hi = 0.5, 0.95
    for _ in range(4):
        V = np.linspace(lo, hi, 401)
        k = int(np.argmin(hugoniot(V) / (rho0 * (1 - V))))
        lo, hi = V[max(k - 2, 0)], V[min(k + 2, len(V) - 1)]
    Vcj = V[k]
    p = float(hugoniot(np.array([Vcj]))[0])
    D = np.sqrt(p / (rho0 * (1 - Vcj)))
    e = q + 0.5 * p * (1 - Vcj) / rho0
    return {"rho": rho0 / Vcj, "p": p, "u": D * (1 - Vcj), "c": D * Vcj, "e": e, "D": D}


def isentrope(state, rho, e0):
    """e, p, c along the isentrope through (rho[0], e0) at the densities rho (RK4 for
    de/drho = p / rho^2), and the Riemann integral I(rho) = int_rho^rho[0] c / rho' drho'
    (trapezoidal): the velocity gained by expanding from rho[0] to rho in a simple wave."""
    e = np.empty(len(rho))
    e[0] = e0
    dedr = lambda r, en: state(r, en)[0] / r ** 2
    for k in range(len(rho) - 1):
        r, h = rho[k], rho[k + 1] - rho[k]
        k1 = dedr(r, e[k]); k2 = dedr(r + h / 2, e[k] + h / 2 * k1)
        k3 = dedr(r + h / 2, e[k] + h / 2 * k2); k4 = dedr(r + h, e[k] + h * k3)
        e[k + 1] = e[k] + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    p, c = state(rho, e)
    integrand = c / rho
    riemann = np.concatenate([[0.0], -np.cumsum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(rho))])
    return e, p, c, riemann


def taylor_wave(state, cj, steps=20000):
    """The CJ isentrope from the CJ point down to u = 0: arrays rho, p, u, c, e with u falling
    from u_CJ to 0 (u = u_CJ - int_rho^rho_CJ c / rho')."""
    rho = np.linspace(cj["rho"], 0.5 * cj["rho"], steps)
    e, p, c, riemann = isentrope(state, rho, cj["e"])
    u = cj["u"] - riemann
    rest = int(np.argmax(u <= 0))  # the first point at or past u = 0: end the wave exactly at u = 0
    w = u[rest - 1] / (u[rest - 1] - u[rest])
    wave = {k: v[:rest + 1].copy() for k, v in {"rho": rho, "p": p, "u": u, "c": c, "e": e}.items()}
    for k in wave:
        wave[k][-1] = wave[k][-2] + w * (wave[k][-1] - wave[k][-2])
    return wave


def profile(wave, cj, rho0, x, t):
    """u, p, rho at positions x at time t (the detonation lit at x = 0, t = 0, at a rigid wall)."""
    s = wave["u"] + wave["c"]  # x / t along the fan, increasing from the plateau to the front
    plateau = {k: wave[k][-1] for k in ("u", "p", "rho")}
    order = np.argsort(s)
    xi = x / t
    ahead = xi > cj["D"]
    out = []
    for key, unburnt in (("u", 0.0), ("p", 0.0), ("rho", rho0)):
        inside = np.interp(xi, s[order], wave[key][order], left=plateau[key], right=wave[key][0])
        out.append(np.where(ahead, unburnt, inside))
    return out


def hugoniot(pressure, rho0, e0, p0, rho):
    """p, e, u and the shock speed behind a shock from (rho0, e0, p0) at rest to the densities
    rho > rho0, for an equation of state p = a(rho) + b(rho) e linear in e (JWL, Mie-Gruneisen,
    gamma law): e = e0 + (p + p0)(1/rho0 - 1/rho)/2 solved exactly at each rho."""
    a = pressure(rho, 0.0)
    b = pressure(rho, 1.0) - a
    dv = 1 / rho0 - 1 / rho
    p = (a + b * (e0 + 0.5 * p0 * dv)) / (1 - 0.5 * b * dv)
    u = np.sqrt(np.maximum((p - p0) * dv, 0))
    return p, e0 + 0.5 * (p + p0) * dv, u, rho * u / (rho - rho0)


def zero_pressure_energy(pressure, rho0):
    """e at which p(rho0, e) = 0, for p linear in e: the state at rest of an unreacted explosive."""
    a = pressure(rho0, 0.0)
    return -a / (pressure(rho0, 1.0) - a)
