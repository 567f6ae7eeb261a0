#!/usr/bin/python3
"""Check the ballisticCloud results against the exact solution x = x0 + v0 t + g t^2/2.

Run with Debian's python3 (it has vtkmodules from python3-vtk9). Exits non-zero on failure and
prints the error norms it measured.
"""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
g = np.array([0.0, -9.81, 0.0])
v0 = {"disc": np.array([5.0, 5.0, 0.0]), "block": np.array([-3.0, 8.0, 0.0])}
tolerance = 1e-9  # m and m/s; measured errors are ~1e-13 (round-off of 1000 steps)
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def read_set_average(name):
    """Rows of postProcessing/<name>/0/setAverage.dat as a dict column -> array."""
    path = os.path.join(case, "postProcessing", name, "0", "setAverage.dat")
    header = None
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                words = line[1:].split()
                if words and words[0] == "Time":
                    header = words
                continue
            if line.strip():
                rows.append([float(w) for w in line.split()])
    data = np.array(rows)
    return {name: data[:, k] for k, name in enumerate(header)}


# 1. centre of mass and mean velocity of each body
for body in ("disc", "block"):
    data = read_set_average(body + "Average")
    t = data["Time"]
    x = np.stack([data["x_x"], data["x_y"], data["x_z"]], axis=1)
    v = np.stack([data["v_x"], data["v_y"], data["v_z"]], axis=1)
    exact_v = v0[body] + np.outer(t, g)
    exact_x = x[0] + np.outer(t, v0[body]) + 0.5 * np.outer(t * t, g)
    ex = np.abs(x - exact_x).max()
    ev = np.abs(v - exact_v).max()
    check(len(t) >= 100 and abs(t[-1] - 1.0) < 1e-12, f"{body}: {len(t)} samples up to t = {t[-1]}")
    check(ex < tolerance, f"{body}: max centre-of-mass error {ex:.3e} m over {len(t)} samples")
    check(ev < tolerance, f"{body}: max mean-velocity error {ev:.3e} m/s")


# 2. VTK output: the .pvd collection and its .vtp files
pvd = os.path.join(case, "VTK", os.path.basename(case) + ".pvd")
entries = [d.attrib for d in ET.parse(pvd).getroot().iter("DataSet")]
times = sorted({float(e["timestep"]) for e in entries})
check(len(times) == 11 and abs(times[-1] - 1.0) < 1e-12, f"{pvd}: {len(times)} times, last {times[-1]}")

sizes = dict(re.findall(r"(\w+)\s*\{[^{}]*?size\s+(\d+)", open(os.path.join(case, "0", "particles", "particleSets")).read()))


def read_vtp(entry):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(os.path.dirname(pvd), entry["file"]))
    reader.Update()
    return reader.GetOutput()


for body in ("disc", "block"):
    first = [e for e in entries if e["name"] == body and float(e["timestep"]) == times[0]][0]
    last = [e for e in entries if e["name"] == body and float(e["timestep"]) == times[-1]][0]
    p0, p1 = read_vtp(first), read_vtp(last)
    n = int(sizes[body])
    check(p1.GetNumberOfPoints() == n and p1.GetNumberOfVerts() == n,
          f"{body}: {p1.GetNumberOfPoints()} points and {p1.GetNumberOfVerts()} vertex cells (expected {n})")
    names = sorted(p1.GetPointData().GetArrayName(k) for k in range(p1.GetPointData().GetNumberOfArrays()))
    check({"v", "m", "rho", "e", "h", "id"} <= set(names), f"{body}: point arrays {names}")
    time_value = p1.GetFieldData().GetArray("TimeValue")
    check(time_value is not None and abs(time_value.GetValue(0) - 1.0) < 1e-12, f"{body}: TimeValue at the end")
    rho = vtk_to_numpy(p1.GetPointData().GetArray("rho"))
    expected_rho = 8960.0 if body == "disc" else 7830.0
    check(np.allclose(rho, expected_rho), f"{body}: rho in [{rho.min()}, {rho.max()}], expected {expected_rho}")
    m = vtk_to_numpy(p1.GetPointData().GetArray("m"))
    check(m.min() > 0, f"{body}: mass range [{m.min():.4g}, {m.max():.4g}] kg")
    # every particle where the exact solution puts it (particles keep their order: ids match)
    x0 = vtk_to_numpy(p0.GetPoints().GetData())
    x1 = vtk_to_numpy(p1.GetPoints().GetData())
    id0 = vtk_to_numpy(p0.GetPointData().GetArray("id"))
    id1 = vtk_to_numpy(p1.GetPointData().GetArray("id"))
    check(np.array_equal(id0, id1), f"{body}: particle ids unchanged")
    exact = x0 + v0[body] * 1.0 + 0.5 * g * 1.0
    err = np.abs(x1 - exact).max()
    check(err < tolerance, f"{body}: max particle position error at t = 1: {err:.3e} m over {n} particles")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("ballisticCloud: all checks passed")
