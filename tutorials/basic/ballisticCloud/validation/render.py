"""Open the case's .pvd in ParaView (headless, through etc/pvbatch) and render the last time.

Usage: etc/pvbatch render.py CASE.pvd OUT.png
Asserts the reader, the time steps, the particle count and the arrays before rendering.
"""
import os
import re
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetScalarBar, GetColorTransferFunction, OpenDataFile,
                             Render, SaveScreenshot, Show)

pvd, png = sys.argv[1], sys.argv[2]
reader = OpenDataFile(pvd)
assert reader is not None, "ParaView found no reader for " + pvd
assert reader.GetXMLName() == "PVDReader", reader.GetXMLName()
times = list(reader.TimestepValues)
assert len(times) > 1, f"only {len(times)} time steps"
reader.UpdatePipeline(times[-1])
points = reader.GetDataInformation().GetNumberOfPoints()
# the particle count of the case, from the initial particleSets dictionary
case = os.path.dirname(os.path.dirname(os.path.abspath(pvd)))
with open(os.path.join(case, "0", "particles", "particleSets")) as f:
    expected = sum(int(n) for n in re.findall(r"size\s+(\d+)\s*;", f.read()))
assert points == expected, f"ParaView reads {points} points at the last time, the case has {expected}"
arrays = [a.GetName() for a in reader.PointData]
assert "v" in arrays and "rho" in arrays, arrays
view = GetActiveViewOrCreate("RenderView")
view.ViewTime = times[-1]
display = Show(reader, view)
display.SetRepresentationType("Points")
display.PointSize = 3
ColorBy(display, ("POINTS", "v", "Magnitude"))
display.RescaleTransferFunctionToDataRange(True)
display.SetScalarBarVisibility(view, True)
GetScalarBar(GetColorTransferFunction("v"), view).Title = "|v| (m/s)"
Render(view)
view.ResetCamera(False)
Render(view)
SaveScreenshot(png, view, ImageResolution=[800, 500])
assert os.path.getsize(png) > 2000, f"{png} is suspiciously small"
print(f"ParaView: {pvd} has {len(times)} times and {points} points at t = {times[-1]}; rendered {png}")
