"""Open the case's .pvd in ParaView (headless, through etc/pvbatch) at t = 0.25 us, halfway
through the burn, check that the programmed burn's fields are there, and render them.

Usage: etc/pvbatch render.py CASE.pvd OUT_PREFIX
Asserts the reader, the time steps, the arrays lightingTime and burnFraction and their ranges
(every charge particle lit at a finite time, burn fractions from 0 to 1 with the front between),
then renders OUT_PREFIX_burnFraction.png and OUT_PREFIX_lightingTime.png.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar, OpenDataFile,
                             Render, SaveScreenshot, Show)

pvd, prefix = sys.argv[1], sys.argv[2]
reader = OpenDataFile(pvd)
assert reader is not None, "ParaView found no reader for " + pvd
assert reader.GetXMLName() == "PVDReader", reader.GetXMLName()
times = list(reader.TimestepValues)
assert len(times) == 3, f"{len(times)} time steps (expected 0, 0.25 and 0.5 us)"
t = times[1]
reader.UpdatePipeline(t)
arrays = [a.GetName() for a in reader.PointData]
for name in ("lightingTime", "burnFraction", "p", "v"):
    assert name in arrays, f"{name} is not among ParaView's point arrays {arrays}"


def leaves(block):
    """The datasets of a (nested) multiblock."""
    if block is None:
        return []
    if block.IsA("vtkMultiBlockDataSet"):
        return [leaf for k in range(block.GetNumberOfBlocks()) for leaf in leaves(block.GetBlock(k))]
    return [block]


# the charge's dataset (part 1 of the collection, nested by the reader): its ranges
parts = leaves(servermanager.Fetch(reader))
assert [d.GetNumberOfPoints() for d in parts] == [250, 1200], [d.GetNumberOfPoints() for d in parts]  # jet, charge
charge = parts[1]
lo, hi = charge.GetPointData().GetArray("burnFraction").GetRange()
tlo, thi = charge.GetPointData().GetArray("lightingTime").GetRange()
burning = sum(0 < charge.GetPointData().GetArray("burnFraction").GetValue(i) < 1 for i in range(1200))
assert lo == 0 and hi == 1 and burning > 0, f"burnFraction {lo}..{hi}, {burning} particles in the front"
assert 0 < tlo < thi < 1e-5, f"lightingTime {tlo}..{thi} s: every charge particle is lit at a finite time"
view = GetActiveViewOrCreate("RenderView")
view.ViewTime = t
display = Show(reader, view)
display.SetRepresentationType("Points")
display.PointSize = 4
for name, title, lut_range in (("burnFraction", "burn fraction F", (0, 1)),
                               ("lightingTime", "lighting time (s)", (tlo, thi))):
    ColorBy(display, ("POINTS", name))
    lut = GetColorTransferFunction(name)
    lut.RescaleTransferFunction(*lut_range)
    display.SetScalarBarVisibility(view, True)
    GetScalarBar(lut, view).Title = title
    view.ResetCamera(False)
    Render(view)
    png = f"{prefix}_{name}.png"
    SaveScreenshot(png, view, ImageResolution=[800, 500])
    assert os.path.getsize(png) > 2000, f"{png} is suspiciously small"
    display.SetScalarBarVisibility(view, False)
print(f"ParaView: {pvd} at t = {t} s: burnFraction {lo:g}..{hi:g} ({burning} particles in the front), lightingTime "
      f"{tlo:.4g}..{thi:.4g} s on the charge's 1200 particles; rendered {prefix}_burnFraction.png, "
      f"{prefix}_lightingTime.png")
