#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Shock radius and peak density of a cylindrical Sedov run, measured as the tutorial's check does
(tutorials/hydro/sedov2D/validation/checkSedov.py): from the last VTK output, the density averaged
over annuli of width 0.005 (the same width at every resolution, so the measurement does not change
with the particle spacing), the radius where that mean crosses 3.5 (half-way between rho0 = 1 and
the strong-shock 6) scanning inward, and the largest mean.

    bench/sedovShock.py CASE      prints "time shockRadius peakMeanDensity"
"""
import glob
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

case = os.path.abspath(sys.argv[1])
xs, rhos, time_value = [], [], None
for body in ("hot", "ambient"):
    reader = vtkXMLPolyDataReader()
    files = glob.glob(os.path.join(case, "VTK", body, body + "_*.vtp"))
    reader.SetFileName(max(files, key=lambda f: int(f.rsplit("_", 1)[1][:-4])))
    reader.Update()
    out = reader.GetOutput()
    time_value = out.GetFieldData().GetArray("TimeValue").GetValue(0)
    xs.append(vtk_to_numpy(out.GetPoints().GetData()))
    rhos.append(vtk_to_numpy(out.GetPointData().GetArray("rho")))
x, rho = np.concatenate(xs), np.concatenate(rhos)
r = np.hypot(x[:, 0], x[:, 1])
width = 0.005
edges = np.arange(0, 0.45, width)
means = np.array([rho[(r >= a) & (r < a + width)].mean() if ((r >= a) & (r < a + width)).any() else 0.0
                  for a in edges])
centres = edges + width / 2
k = max(i for i in range(len(means)) if means[i] > 3.5)
shock = centres[k] + (means[k] - 3.5) / (means[k] - means[k + 1]) * width
print(f"{time_value:.10g} {shock:.6f} {means.max():.6f}")
