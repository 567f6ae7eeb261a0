#!/usr/bin/python3
"""Uniformly moving contact discontinuity: pressure blip, velocity noise, contact position.

The exact solution is the initial state translated by u0 t: p = p0 = 1 and v = u0 = 1
everywhere, density rho_L = 1 left of x0 + u0 t (x0 = 0.5) and rho_R = rho_L/ratio right of it.
For density ratios 10 and 100 and every density policy with both pressureGradient forms, a copy
of the case is set up and run to t = 0.2 (the contact travels 80 particle spacings). Over the
particles in the window |x - (x0 + u0 t)| < 0.2 that moves with the exact contact:

    blip      max |p - p0| / p0                     max over the written times 0.05 ... 0.2
    noise     rms (v - u0) / c_L                    max over the written times
    maxNoise  max |v - u0| / c_L                    max over the written times
              (c_L = sqrt(gamma p0 / rho_L) = 1.18, the dense gas: the start-up pulse leaves
              the window after about 0.15, so the final time alone would miss it)
    xErr      (x_c - (x0 + u0 t)) / dx at t = 0.2, x_c where rho crosses (rho_L + rho_R)/2
              (linear between neighbouring particles; the crossing nearest x0 + u0 t)
    xLag      (x_m - (x0 + u0 t)) / dx at t = 0.2, x_m the mid-point between the last dense and
              the first light particle: where the material interface really is
    width     sum_i V_i |rho_i - rho_step(x_i)| / (rho_l - rho_r) / dx at t = 0.2 (V_i =
              m_i/rho_i), rho_step the jump at x0 + u0 t between the window's own plateaus
              rho_l, rho_r (medians over its outer halves): the length over which the jump is
              smeared or rippled, in spacings (0 when sharp)

and, over all particles between t = 0 and t = 0.2, the conservation of mass (exact, particle by
particle), momentum (|P - P0| / (M c_L)) and total energy sum m (e + v^2/2) (|E - E0| / E0).

Galilean check: each variant also runs at u0 = 0 (the static contact) and the two are compared
particle by particle in the co-moving frame. SPH's pair terms depend on x_ij and v_ij only, so
the difference must be round-off.

If the case itself has been run (./Allrun), its output is evaluated too and checked against the
thresholds of its variant. Fails when a variant's result grows past the threshold measured for
it (MEASURED below), when the best blip at ratio 100 reaches 5 % (the issue's target), when a
mass changes, or when momentum or the Galilean difference leave round-off.
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
policies = ["summation", "continuity", "generalised", "generalisedSwitch", "ownMassSummation"]
forms = ["standard", "interface"]
ratios = [10, 100]
gamma, p0, rhoL, u0, x0, dx = 1.4, 1.0, 1.0, 1.0, 0.5, 0.0025
halfWindow = 0.2
cL = np.sqrt(gamma * p0 / rhoL)

# Measured with this case (README.md table; Release build, one thread):
#   (blip, noise, maxNoise, xErr, xLag, width, dE)
# A result is a regression when it exceeds 1.2 x its measurement plus a small margin (MARGIN;
# xErr and xLag compared in absolute value), whichever way the policy behaves. Where the
# measurement is round-off (noise 1e-13 with continuity or own-mass summation and the interface
# form), the margin is the threshold: 1e-6 c_L, still far below the 1e-2 of the noisy policies.
MEASURED = {
    ("summation", "standard", 10):         (0.2826, 2.70e-02, 1.07e-01, 0.042, 0.344, 0.485, 6.84e-08),
    ("continuity", "standard", 10):        (0.4303, 4.71e-02, 1.76e-01, 0.067, 0.260, 0.309, 1.14e-06),
    ("generalised", "standard", 10):       (0.4074, 4.14e-02, 1.59e-01, -0.049, 0.251, 0.502, 1.28e-06),
    ("generalisedSwitch", "standard", 10): (0.4330, 4.39e-02, 1.67e-01, 0.076, 0.275, 0.318, 1.36e-06),
    ("ownMassSummation", "standard", 10):  (0.4185, 4.23e-02, 1.65e-01, 0.043, 0.275, 0.350, 1.46e-06),
    ("summation", "interface", 10):        (1.4648, 1.55e-02, 6.62e-02, 0.196, 0.340, 0.563, 1.28e-07),
    ("continuity", "interface", 10):       (0.0, 1.12e-13, 4.24e-13, 0.0, 0.0, 0.0, 3.56e-07),
    ("generalised", "interface", 10):      (0.0035, 3.94e-07, 1.59e-06, 0.002, 0.0, 0.0, 9.16e-08),
    ("generalisedSwitch", "interface", 10): (0.0044, 4.92e-04, 1.95e-03, 0.001, 0.003, 0.015, 1.15e-07),
    ("ownMassSummation", "interface", 10): (0.0035, 4.84e-14, 1.83e-13, 0.002, 0.0, 0.0, 8.63e-08),
    ("summation", "standard", 100):        (0.4752, 2.69e-03, 1.32e-02, 0.222, 0.627, 0.415, 7.73e-07),
    ("continuity", "standard", 100):       (0.9726, 3.95e-03, 1.93e-02, 0.066, 0.306, 0.365, 3.32e-04),
    ("generalised", "standard", 100):      (0.9665, 3.69e-03, 1.84e-02, -0.045, 0.282, 0.494, 3.12e-04),
    ("generalisedSwitch", "standard", 100): (0.9701, 3.99e-03, 1.88e-02, 0.097, 0.349, 0.385, 3.39e-04),
    ("ownMassSummation", "standard", 100): (0.9759, 3.98e-03, 1.94e-02, 0.041, 0.249, 0.336, 3.06e-04),
    ("summation", "interface", 100):       (9.6925, 2.96e-03, 1.88e-02, 0.220, 0.435, 0.457, 1.27e-07),
    ("continuity", "interface", 100):      (0.0, 8.37e-13, 2.50e-12, 0.0, 0.0, 0.0, 1.41e-06),
    ("generalised", "interface", 100):     (0.0035, 1.74e-08, 1.03e-07, 0.002, 0.0, 0.0, 2.51e-07),
    ("generalisedSwitch", "interface", 100): (0.0039, 6.53e-05, 3.19e-04, 0.003, 0.004, 0.013, 4.56e-07),
    ("ownMassSummation", "interface", 100):(0.0035, 1.87e-13, 8.26e-13, 0.002, 0.0, 0.0, 2.57e-07),
}
QUANTITIES = ("blip", "noise", "maxNoise", "xErr", "xLag", "width", "dE")
MARGIN = dict(blip=1e-4, noise=1e-6, maxNoise=1e-6, xErr=0.01, xLag=0.01, width=0.01, dE=1e-8)
# Round-off bounds, the same for every variant. Momentum: the pair forces are antisymmetric, the
# measured |dP| is at most 1.1e-14; any non-conservative term would be O(1e-5) or more. Galilean:
# the measured differences are at most 3.7e-10 dx in x, 9.0e-11 c_L in v and 2.2e-10 p0 in p
# (round-off of x + u0 t over 5341 steps); a velocity-dependent term would be O(dt) ~ 1e-5.
MOMENTUM_BOUND = 1e-12
GALILEAN_BOUND = 1e-8


def replace(path, pattern, new, count=1):
    with open(path) as f:
        text = f.read()
    text, n = re.subn(pattern, new, text)
    assert n == count, (path, pattern)
    with open(path, "w") as f:
        f.write(text)


def times(run):
    """{time: {set: vtp file}} from VTK/<case>.pvd."""
    pvd = glob.glob(os.path.join(run, "VTK", "*.pvd"))
    assert len(pvd) == 1, pvd
    blocks = {}
    for ds in ET.parse(pvd[0]).getroot().iter("DataSet"):
        blocks.setdefault(float(ds.get("timestep")), {})[ds.get("name")] = os.path.join(
            os.path.dirname(pvd[0]), ds.get("file"))
    return blocks


def read_time(files):
    """Particles of both sets from their vtp files, ordered by set and id."""
    fields = {k: [] for k in ("x", "v", "m", "rho", "p", "e", "id", "set")}
    for k, name in enumerate(("dense", "light")):
        r = vtkXMLPolyDataReader()
        r.SetFileName(files[name])
        r.Update()
        o = r.GetOutput()
        pd = o.GetPointData()
        fields["x"].append(vtk_to_numpy(o.GetPoints().GetData())[:, 0])
        fields["v"].append(vtk_to_numpy(pd.GetArray("v"))[:, 0])
        for f in ("m", "rho", "p", "e", "id"):
            fields[f].append(vtk_to_numpy(pd.GetArray(f)))
        fields["set"].append(np.full(len(fields["x"][-1]), k))
    s = {f: np.concatenate(a) for f, a in fields.items()}
    order = np.lexsort((s["id"], s["set"]))
    return {f: a[order] for f, a in s.items()}


def analyse(run, ratio, u):
    blocks = times(run)
    ts = sorted(blocks)
    rhoR = rhoL / ratio
    r = dict(t=ts[-1], blip=0.0, noise=0.0, maxNoise=0.0)
    for t in ts[1:]:
        s = read_time(blocks[t])
        sel = np.abs(s["x"] - (x0 + u * t)) < halfWindow
        r["blip"] = max(r["blip"], np.abs(s["p"][sel] - p0).max() / p0)
        r["noise"] = max(r["noise"], np.sqrt(np.mean((s["v"][sel] - u) ** 2)) / cL)
        r["maxNoise"] = max(r["maxNoise"], np.abs(s["v"][sel] - u).max() / cL)
    t = ts[-1]
    xc = x0 + u * t
    sel = np.abs(s["x"] - xc) < halfWindow
    o = np.argsort(s["x"])
    xs, rs = s["x"][o], s["rho"][o]
    mid = 0.5 * (rhoL + rhoR)
    k = np.nonzero((rs[:-1] - mid) * (rs[1:] - mid) <= 0)[0]
    crossings = xs[k] + (mid - rs[k]) * (xs[k + 1] - xs[k]) / (rs[k + 1] - rs[k])
    r["xErr"] = (crossings[np.argmin(np.abs(crossings - xc))] - xc) / dx
    r["xLag"] = (0.5 * (s["x"][s["set"] == 0].max() + s["x"][s["set"] == 1].min()) - xc) / dx
    # the step between the window's own plateaus (medians over its outer halves): a uniform offset
    # (summation on a lattice gives rho 0.35 % high) is in the blip, not in the width
    xr = s["x"] - xc
    left = np.median(s["rho"][(xr > -halfWindow) & (xr < -halfWindow / 2)])
    right = np.median(s["rho"][(xr > halfWindow / 2) & (xr < halfWindow)])
    step = np.where(xr < 0, left, right)
    r["width"] = np.sum((s["m"] / s["rho"] * np.abs(s["rho"] - step))[sel]) / (left - right) / dx
    s0 = read_time(blocks[ts[0]])
    assert np.array_equal(s0["id"], s["id"]) and np.array_equal(s0["set"], s["set"])
    r["massExact"] = bool(np.array_equal(s0["m"], s["m"]))
    r["dP"] = abs(np.sum(s["m"] * s["v"]) - np.sum(s0["m"] * s0["v"])) / (np.sum(s["m"]) * cL)
    E0 = np.sum(s0["m"] * (s0["e"] + 0.5 * s0["v"] ** 2))
    r["dE"] = abs(np.sum(s["m"] * (s["e"] + 0.5 * s["v"] ** 2)) - E0) / E0
    r["final"] = s
    return r


def run_variant(name, policy, form, ratio, u):
    run = os.path.join(runs, name)
    shutil.copytree(case, run, ignore=shutil.ignore_patterns("validation", "VTK", "postProcessing", "log.*",
                                                               "[0-9]*"))
    props = os.path.join(run, "constant", "sphProperties")
    replace(props, r"density\s+\w+;", f"density          {policy};")
    replace(props, r"pressureGradient\s+\w+;", f"pressureGradient {form};")
    setup = os.path.join(run, "system", "caseSetupDict")
    replace(setup, r"rho         0\.01;.*", f"rho         {rhoL / ratio};")
    replace(setup, r"e           250;.*", f"e           {p0 / ((gamma - 1) * rhoL / ratio)};")
    replace(setup, r"v           \(1 0 0\);", f"v           ({u} 0 0);", count=2)
    for app in ("eraCaseSetup", "sphSolve"):
        p = subprocess.run([app, "-case", run], capture_output=True, text=True)
        if p.returncode != 0:
            print(p.stdout[-2000:], p.stderr[-2000:])
            sys.exit(f"{app} failed for {name}")
    return run


def row(label, r):
    return (f"{label} {r['blip']:9.4f} {r['noise']:9.2e} {r['maxNoise']:9.2e} {r['xErr']:8.3f} {r['xLag']:8.3f} "
            f"{r['width']:8.3f} {r['dP']:9.1e} {r['dE']:9.2e} {'exact' if r['massExact'] else 'CHANGED'}")


header = (f"{'max|p-1|':>9s} {'rms dv/c':>9s} {'max dv/c':>9s} {'xErr/dx':>8s} {'xLag/dx':>8s} {'width/dx':>8s} "
          f"{'dP':>9s} {'dE':>9s} mass")
failed = False


def check(key, r):
    global failed
    if not r["massExact"]:
        print(f"FAIL {key}: particle masses changed")
        failed = True
    if r["dP"] > MOMENTUM_BOUND:
        print(f"FAIL {key}: momentum change {r['dP']:.2e} > {MOMENTUM_BOUND:.0e}")
        failed = True
    if key not in MEASURED:
        print(f"FAIL {key}: no measurement to compare with")
        failed = True
        return
    for name, measured in zip(QUANTITIES, MEASURED[key]):
        limit = 1.2 * abs(measured) + MARGIN[name]
        if abs(r[name]) > limit:
            print(f"FAIL {key}: {name} {r[name]:.4g} > {limit:.4g} (measured {measured})")
            failed = True


results = {}
galilean = {}
runs = os.path.join(case, "validation", "runs")
shutil.rmtree(runs, ignore_errors=True)
for ratio in ratios:
    for form in forms:
        for policy in policies:
            name = f"{policy}_{form}_{ratio}"
            moving = analyse(run_variant(name, policy, form, ratio, u0), ratio, u0)
            static = analyse(run_variant(name + "_static", policy, form, ratio, 0.0), ratio, 0.0)
            sm, ss = moving["final"], static["final"]
            galilean[(policy, form, ratio)] = (np.abs(sm["x"] - u0 * moving["t"] - ss["x"]).max() / dx,
                                               np.abs(sm["v"] - u0 - ss["v"]).max() / cL,
                                               np.abs(sm["p"] - ss["p"]).max() / p0)
            results[(policy, form, ratio)] = moving
            shutil.rmtree(os.path.join(runs, name + "_static"))

print(f"moving contact, u0 = {u0}, t = {results[(policies[0], forms[0], ratios[0])]['t']}, "
      f"window |x - (x0 + u0 t)| < {halfWindow}")
print(f"{'density policy':17s} {'pGradient':>9s} {'ratio':>5s} {header}")
for ratio in ratios:
    for form in forms:
        for policy in policies:
            print(row(f"{policy:17s} {form:>9s} {ratio:5d}", results[(policy, form, ratio)]))
print("Galilean check, moving - static in the co-moving frame at t = 0.2 (max over particles):")
print(f"{'density policy':17s} {'pGradient':>9s} {'ratio':>5s} {'x/dx':>9s} {'v/c':>9s} {'p/p0':>9s}")
for key, (gx, gv, gp) in galilean.items():
    print(f"{key[0]:17s} {key[1]:>9s} {key[2]:5d} {gx:9.1e} {gv:9.1e} {gp:9.1e}")
    if max(gx, gv, gp) > GALILEAN_BOUND:
        print(f"FAIL {key}: the moving contact differs from the static one by more than {GALILEAN_BOUND:.0e}")
        failed = True

for key, r in results.items():
    check(key, r)
best = min(results[(policy, form, 100)]["blip"] for policy in policies for form in forms)
print(f"best blip at ratio 100: {best:.4f} (target < 0.05)")
if best >= 0.05:
    failed = True

# The case's own run (./Allrun), checked against its variant's thresholds.
if os.path.isdir(os.path.join(case, "VTK")):
    with open(os.path.join(case, "constant", "sphProperties")) as f:
        props = f.read()
    with open(os.path.join(case, "system", "caseSetupDict")) as f:
        setup = f.read()
    policy = re.search(r"density\s+(\w+);", props).group(1)
    form = re.search(r"pressureGradient\s+(\w+);", props).group(1)
    rhoRight = float(re.findall(r"^\s*rho\s+([0-9.eE+-]+);", setup, re.M)[1])
    key = (policy, form, round(rhoL / rhoRight))
    r = analyse(case, key[2], u0)
    print(f"this case ({policy}, {form}, ratio {key[2]}):")
    print(f"{'':33s} {header}")
    print(row(f"{'':33s}", r))
    check(key, r)

shutil.rmtree(runs, ignore_errors=True)
sys.exit(1 if failed else 0)
