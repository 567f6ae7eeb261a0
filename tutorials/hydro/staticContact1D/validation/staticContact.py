#!/usr/bin/python3
"""Static contact discontinuity: pressure blip and velocity noise for each density policy.

For density ratios 10 and 100 and each policy, a copy of the case is set up and run; the last
VTK output gives max|p - p0|/p0 and max|v|/c_dense over particles in [0.3, 0.7].
Fails when the best policy's blip at ratio 100 exceeds 5 % (the issue's target), or when a
policy's result grows past the threshold measured for it (THRESHOLDS below).
"""
import glob
import os
import re
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
policies = ["summation", "continuity", "generalised", "generalisedSwitch", "ownMassSummation"]
forms = ["standard", "interface"]
ratios = [10, 100]
# (blip, noise) measured at t = 0.05 (README.md table); a result more than 20 % (or 1e-3) above
# its measurement is a regression, whichever way the policy behaves
MEASURED = {
    ("summation", "standard", 10): (0.2824, 0.1075),
    ("continuity", "standard", 10): (0.4303, 0.1763),
    ("generalised", "standard", 10): (0.4074, 0.1589),
    ("generalisedSwitch", "standard", 10): (0.4330, 0.1670),
    ("ownMassSummation", "standard", 10): (0.4185, 0.1649),
    ("summation", "interface", 10): (1.4642, 0.0662),
    ("continuity", "interface", 10): (0.0, 0.0),
    ("generalised", "interface", 10): (0.0035, 0.0),
    ("generalisedSwitch", "interface", 10): (0.0044, 0.0020),
    ("ownMassSummation", "interface", 10): (0.0035, 0.0),
    ("summation", "standard", 100): (0.4752, 0.0132),
    ("continuity", "standard", 100): (0.9726, 0.0193),
    ("generalised", "standard", 100): (0.9665, 0.0184),
    ("generalisedSwitch", "standard", 100): (0.9701, 0.0188),
    ("ownMassSummation", "standard", 100): (0.9759, 0.0194),
    ("summation", "interface", 100): (9.6911, 0.0188),
    ("continuity", "interface", 100): (0.0, 0.0),
    ("generalised", "interface", 100): (0.0035, 0.0),
    ("generalisedSwitch", "interface", 100): (0.0039, 0.0003),
    ("ownMassSummation", "interface", 100): (0.0035, 0.0),
}


# |dE/E0| of every variant at t = 0.05 (measured: up to 4.6e-4, the standard form at ratio 100 with
# continuity, generalised and own-mass summation; 2.2e-6 or less otherwise); mass must be exact and
# the momentum zero to round-off (free ends exert no force)
ENERGY_DRIFT = 6e-4


def replace(path, pattern, new):
    with open(path) as f:
        text = f.read()
    text, n = re.subn(pattern, new, text)
    assert n == 1, (path, pattern)
    with open(path, "w") as f:
        f.write(text)


def read_sets(run):
    out = {}
    for s in ("dense", "light"):
        f = sorted(glob.glob(os.path.join(run, "VTK", s, s + "_*.vtp")))[-1]
        r = vtkXMLPolyDataReader()
        r.SetFileName(f)
        r.Update()
        o = r.GetOutput()
        pd = o.GetPointData()
        out[s] = dict(x=vtk_to_numpy(o.GetPoints().GetData())[:, 0], p=vtk_to_numpy(pd.GetArray("p")),
                      v=vtk_to_numpy(pd.GetArray("v"))[:, 0], rho=vtk_to_numpy(pd.GetArray("rho")))
    return out


def totals(run):
    """Mass change, |P| / (M c) and dE/E0 at the last row of the conservation function object."""
    header, rows = None, []
    with open(os.path.join(run, "postProcessing", "totals", "0", "conservation.dat")) as f:
        for line in f:
            if line.startswith("# Time"):
                header = line[1:].split()
            elif not line.startswith("#") and line.strip():
                rows.append(dict(zip(header, (float(w) for w in line.split()))))
    first, last = rows[0], rows[-1]
    return (last["mass"] - first["mass"], abs(last["momentum_x"]) / (last["mass"] * np.sqrt(1.4)), last["dE/E0"])


results, conservation = {}, {}
runs = os.path.join(case, "validation", "runs")
shutil.rmtree(runs, ignore_errors=True)
for ratio in ratios:
  for form in forms:
    for policy in policies:
        run = os.path.join(runs, f"{policy}_{form}_{ratio}")
        shutil.copytree(case, run, ignore=shutil.ignore_patterns("validation", "VTK", "postProcessing", "log.*",
                                                                   "[0-9]*"))
        replace(os.path.join(run, "constant", "sphProperties"), r"density\s+\w+;", f"density          {policy};")
        replace(os.path.join(run, "constant", "sphProperties"), r"pressureGradient\s+\w+;", f"pressureGradient {form};")
        setup = os.path.join(run, "system", "caseSetupDict")
        replace(setup, r"rho         0\.01;.*", f"rho         {1.0 / ratio};")
        replace(setup, r"e           250;.*", f"e           {2.5 * ratio};")
        for app in ("eraCaseSetup", "sphSolve"):
            p = subprocess.run([app, "-case", run], capture_output=True, text=True)
            if p.returncode != 0:
                print(p.stdout[-2000:], p.stderr[-2000:])
                sys.exit(f"{app} failed for {policy}, ratio {ratio}")
        sets = read_sets(run)
        x = np.concatenate([sets[s]["x"] for s in sets])
        p = np.concatenate([sets[s]["p"] for s in sets])
        v = np.concatenate([sets[s]["v"] for s in sets])
        sel = (x > 0.3) & (x < 0.7)
        blip = np.abs(p[sel] - 1.0).max()
        noise = np.abs(v[sel]).max() / np.sqrt(1.4)  # in units of the dense gas' sound speed
        results[(policy, form, ratio)] = (blip, noise)
        conservation[(policy, form, ratio)] = totals(run)

print(f"{'density policy':18s} {'pressureGradient':>16s} {'ratio':>6s} {'max|p-1|':>10s} {'max|v|/c':>10s}"
      f" {'|P|/(M c)':>10s} {'dE/E0':>10s}")
for ratio in ratios:
    for form in forms:
        for policy in policies:
            blip, noise = results[(policy, form, ratio)]
            dm, momentum, energy = conservation[(policy, form, ratio)]
            print(f"{policy:18s} {form:>16s} {ratio:6d} {blip:10.4f} {noise:10.4f} {momentum:10.1e} {energy:10.1e}")

failed = False
best = min(results[(policy, form, 100)][0] for policy in policies for form in forms)
print(f"best blip at ratio 100: {best:.4f} (target < 0.05)")
if best >= 0.05:
    failed = True
for key, (blip0, noise0) in MEASURED.items():
    blip, noise = results[key]
    for name, value, measured in (("blip", blip, blip0), ("noise", noise, noise0)):
        limit = 1.2 * measured + 1e-3
        if value > limit:
            print(f"FAIL {key}: {name} {value:.4f} > {limit:.4f} (measured {measured})")
            failed = True
for key, (dm, momentum, energy) in conservation.items():
    if dm != 0 or momentum > 1e-12 or abs(energy) > ENERGY_DRIFT:
        print(f"FAIL {key}: mass change {dm}, |P|/(M c) {momentum:.1e} (> 1e-12?), dE/E0 {energy:.1e} "
              f"(beyond {ENERGY_DRIFT}?)")
        failed = True
shutil.rmtree(runs, ignore_errors=True)
sys.exit(1 if failed else 0)
