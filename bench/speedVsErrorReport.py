#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Tables and plot of the speed-against-error benchmark (bench/speedVsError).

    bench/speedVsErrorReport.py DIR [-readme README.md]

reads DIR/sod.csv (bench/sodConvergence) and DIR/sedov.csv (bench/sedovConvergence) and writes
  DIR/tables.md          markdown: one row per run, convergence orders, the fastest runs to each
                         accuracy (Pareto front of wall time against error)
  DIR/speedVsError.png   error against wall time, log-log, one series per kernel / density
                         policy: Sod L1(rho); Sedov L1(rho), |shock-radius error|, peak deficit
With -readme, the block between "<!-- speedVsError tables begin -->" and "<!-- ... end -->" in
README.md is replaced by DIR/tables.md.

The PNG is drawn with VTK's charts (vtkChartXY in a vtkContextView, rendered off screen and
written by vtkPNGWriter). Debian's VTK needs an X display: without DISPLAY the script runs itself
again under xvfb-run (up to three attempts: Xvfb sometimes refuses the first connection on a
loaded machine, as etc/pvbatch notes).
"""
import csv
import math
import os
import subprocess
import sys

BEGIN, END = "<!-- speedVsError tables begin -->", "<!-- speedVsError tables end -->"


def read(path):
    """Rows of a benchmark CSV (comment lines: the run's provenance) as dicts, numbers as floats."""
    comments, lines = [], []
    with open(path) as f:
        for line in f:
            (comments if line.startswith("#") else lines).append(line)
    rows = []
    for row in csv.DictReader(lines):
        for key, value in row.items():
            try:
                row[key] = float(value)
            except (TypeError, ValueError):
                pass
        rows.append(row)
    return [c[1:].strip() for c in comments], rows


def label(row):
    return f"{row['kernel']} / {row['density']}"


def series(rows):
    """Runs grouped by kernel / density, each sorted by resolution, in order of first appearance."""
    out = {}
    for row in rows:
        if row["status"] == "ok":
            out.setdefault(label(row), []).append(row)
    return {k: sorted(v, key=lambda r: r["n"]) for k, v in out.items()}


def order(points):
    """Least-squares slope p of log(err) = -p log(n) + c: err ~ n^-p ~ dx^p."""
    pts = [(math.log(n), math.log(e)) for n, e in points if e > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    return -sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)


def pareto(rows, key):
    """Runs that no other run beats in both wall time and |error|, fastest first."""
    ok = sorted((r for r in rows if r["status"] == "ok"), key=lambda r: r["wallTime"])
    front, best = [], float("inf")
    for r in ok:
        if abs(r[key]) < best:
            front.append(r)
            best = abs(r[key])
    return front


def g(x, digits=3):
    return "nan" if isinstance(x, str) or x != x else f"{x:.{digits}g}"


def failure(r):
    """'nonFinite at t = 0.139' for a run that did not reach the end time."""
    return f"**{r['status']}** at t = {g(r['time'])}" if not isinstance(r["time"], str) else f"**{r['status']}**"


def shares(r):
    """Per cent of the wall time in the neighbours, density and forces stages: '20/25/50'."""
    return "/".join(f"{100 * r[k] / r['wallTime']:.0f}" for k in ("tNeighbours", "tDensity", "tForces"))


def markdown(sodComments, sod, sedovComments, sedov):
    out = []
    w = out.append
    w("### Sod, t = 0.2 (L1 over x in [0.1, 0.9])")
    w("")
    w("n: particles per unit length in the left state (the tutorial: 900); the tube [-0.5, 1.5] holds"
      " 1.125 n particles. Mps/s: million particle-steps per second (sphSolve's figure: particles x"
      " steps / wall time of the time loop). nbr/dens/forces: per cent of the wall time in the neighbour search, the density"
      " and the forces (the rest: equation of state, integration, output).")
    w("")
    w("| kernel | density | n | particles | steps | wall time (s) | Mps/s | nbr/dens/forces | L1(rho) | L1(v) | L1(p) |"
      " L1(e) |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in sod:
        if r["status"] != "ok":
            w(f"| {r['kernel']} | {r['density']} | {int(r['n'])} | {failure(r)} | | | | | | | | |")
            continue
        w(f"| {r['kernel']} | {r['density']} | {int(r['n'])} | {int(r['particles'])} | {int(r['steps'])} | "
          f"{r['wallTime']:.3g} | {r['MpsPerS']:.3g} | {shares(r)} | {r['L1rho']:.5f} | {r['L1v']:.5f} | {r['L1p']:.5f} | "
          f"{r['L1e']:.5f} |")
    w("")
    w("### Sedov (cylindrical), t = 0.1")
    w("")
    w("n: particles per unit length, dx = 1/n (the tutorial: 200). Shock radius: where the density averaged"
      " over annuli 0.005 wide crosses 3.5, against R = 0.3175; peak: the largest annulus mean, against 6;"
      " L1(rho) against the similarity solution over all particles (exactError).")
    w("")
    w("| kernel | density | n | particles | steps | wall time (s) | Mps/s | nbr/dens/forces | shock radius | error |"
      " peak mean rho | error | L1(rho) |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in sedov:
        if r["status"] != "ok":
            w(f"| {r['kernel']} | {r['density']} | {int(r['n'])} | {failure(r)} | | | | | | | | | |")
            continue
        w(f"| {r['kernel']} | {r['density']} | {int(r['n'])} | {int(r['particles'])} | {int(r['steps'])} | "
          f"{r['wallTime']:.3g} | {r['MpsPerS']:.3g} | {shares(r)} | {r['rShock']:.4f} | {100 * r['rShockErr']:+.2f} % | "
          f"{r['peakMeanRho']:.2f} | {100 * r['peakErr']:+.1f} % | {r['L1rho']:.4f} |")
    w("")
    w("### Convergence orders")
    w("")
    w("Least-squares slope p of log(error) against log(n) (error ~ n^-p ~ dx^p) over each series' runs.")
    w("")
    w("| case | kernel / density | n | order of L1(rho) | order of L1(v) | order of the peak deficit |")
    w("|---|---|---|---|---|---|")
    for k, rs in ((k, rs) for k, rs in series(sod).items() if len(rs) > 1):
        ns = [r["n"] for r in rs]
        w(f"| Sod | {k} | {int(min(ns))}-{int(max(ns))} | {g(order([(r['n'], r['L1rho']) for r in rs]), 2)} | "
          f"{g(order([(r['n'], r['L1v']) for r in rs]), 2)} | |")
    for k, rs in ((k, rs) for k, rs in series(sedov).items() if len(rs) > 1):
        ns = [r["n"] for r in rs]
        w(f"| Sedov | {k} | {int(min(ns))}-{int(max(ns))} | {g(order([(r['n'], r['L1rho']) for r in rs]), 2)} | | "
          f"{g(order([(r['n'], abs(r['peakErr'])) for r in rs]), 2)} |")
    w("")
    w("### Fastest run to each accuracy")
    w("")
    w("The runs that no other run beats in both wall time and error (the Pareto front), fastest first.")
    w("")
    for name, rows, key, what in (("Sod", sod, "L1rho", "L1(rho)"), ("Sedov", sedov, "L1rho", "L1(rho)"),
                                  ("Sedov", sedov, "rShockErr", "shock-radius error")):
        front = pareto(rows, key)
        w(f"- {name}, {what}: " + "; ".join(
            f"{label(r)} n = {int(r['n'])} ({r['wallTime']:.3g} s, "
            f"{(f'{100 * r[key]:+.2f} %' if key == 'rShockErr' else f'{r[key]:.4g}')})" for r in front))
    w("")
    w("Provenance: " + "; ".join(sodComments + sedovComments))
    return "\n".join(out) + "\n"


# One colour per kernel (policy series take their kernel's colour and a dashed line).
COLOURS = {"cubicSpline": (31, 119, 180), "quinticSpline": (214, 39, 40), "wendlandC2": (44, 160, 44),
           "wendlandC4": (148, 103, 189)}
POLICY_COLOURS = {"continuity": (255, 127, 14), "generalised": (140, 86, 75), "ownMassSummation": (23, 190, 207)}


def chart_image(title, xlabel, ylabel, groups, value, size):
    """One log-log chart rendered off screen; returns its vtkImageData."""
    import vtkmodules.vtkRenderingContextOpenGL2  # noqa: F401  (the OpenGL context device)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the render window)
    from vtkmodules.vtkChartsCore import vtkAxis, vtkChart, vtkChartXY, vtkPlotPoints
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkImageData, vtkTable
    from vtkmodules.vtkRenderingContext2D import vtkPen
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    from vtkmodules.vtkViewsContext2D import vtkContextView

    view = vtkContextView()
    view.GetRenderWindow().SetOffScreenRendering(1)
    view.GetRenderWindow().SetSize(*size)
    view.GetRenderer().SetBackground(1, 1, 1)
    chart = vtkChartXY()
    view.GetScene().AddItem(chart)
    chart.SetTitle(title)
    chart.GetTitleProperties().SetFontSize(15)
    chart.GetTitleProperties().BoldOn()
    chart.SetShowLegend(True)
    chart.GetLegend().GetLabelProperties().SetFontSize(11)
    keep = []
    xs, ys = [], []
    for name, rows in groups.items():
        pts = sorted((r["wallTime"], abs(value(r))) for r in rows if value(r) != 0)
        if not pts:
            continue
        table = vtkTable()
        for column in ("wall time", name):
            a = vtkDoubleArray()
            a.SetName(column)
            table.AddColumn(a)
        table.SetNumberOfRows(len(pts))
        for j, (x, y) in enumerate(pts):
            table.SetValue(j, 0, x)
            table.SetValue(j, 1, y)
            xs.append(x)
            ys.append(y)
        keep.append(table)
        kernel, density = name.split(" / ")
        plot = chart.AddPlot(vtkChart.LINE if len(pts) > 1 else vtkChart.POINTS)
        plot.SetInputData(table, 0, 1)
        plot.SetLabel(name)
        colour = COLOURS.get(kernel, (0, 0, 0)) if density == "summation" else POLICY_COLOURS.get(density, (0, 0, 0))
        plot.SetColor(colour[0], colour[1], colour[2], 255)
        plot.SetWidth(2.0)
        plot.SetMarkerStyle(vtkPlotPoints.CIRCLE if density == "summation" else vtkPlotPoints.SQUARE)
        plot.SetMarkerSize(8)
        if density != "summation":
            plot.GetPen().SetLineType(vtkPen.DASH_LINE)
    for axis, text, values in ((vtkAxis.BOTTOM, xlabel, xs), (vtkAxis.LEFT, ylabel, ys)):
        a = chart.GetAxis(axis)
        a.SetTitle(text)
        a.GetTitleProperties().SetFontSize(13)
        a.GetLabelProperties().SetFontSize(11)
        a.SetLogScale(True)
        if not values:
            continue
        # A margin of a tenth of a decade around the data, so no marker sits on the frame.
        # On the error axis the data keep the lower 60 %, so the legend (top right) covers none.
        lo, hi = min(values) / 10 ** 0.1, max(values) * 10 ** 0.1
        if axis == vtkAxis.LEFT:
            hi = lo * (hi / lo) ** (1 / 0.6)
        a.SetBehavior(vtkAxis.FIXED)
        a.SetUnscaledRange(lo, hi)
    view.GetRenderWindow().Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.ReadFrontBufferOff()
    grab.Update()
    image = vtkImageData()
    image.DeepCopy(grab.GetOutput())
    view.GetRenderWindow().Finalize()
    return image


def plot(sod, sedov, path):
    from vtkmodules.vtkFiltersCore import vtkImageAppend
    from vtkmodules.vtkIOImage import vtkPNGWriter

    size = (620, 460)
    sodGroups, sedovGroups = series(sod), series(sedov)
    wall = "wall time (s, one thread)"
    panels = [
        chart_image("Sod t = 0.2: L1(rho) against wall time", wall, "L1(rho)", sodGroups, lambda r: r["L1rho"], size),
        chart_image("Sedov t = 0.1: L1(rho) against wall time", wall, "L1(rho)", sedovGroups, lambda r: r["L1rho"],
                    size),
        chart_image("Sedov: |shock radius / 0.3175 - 1|", wall, "|shock-radius error|", sedovGroups,
                    lambda r: r["rShockErr"], size),
        chart_image("Sedov: peak mean density deficit |peak / 6 - 1|", wall, "|peak deficit|", sedovGroups,
                    lambda r: r["peakErr"], size),
    ]
    # Image rows stack upward (VTK's origin is the lower left): the bottom row first.
    rows = []
    for pair in ((panels[2], panels[3]), (panels[0], panels[1])):
        a = vtkImageAppend()
        a.SetAppendAxis(0)
        for p in pair:
            a.AddInputData(p)
        a.Update()
        rows.append(a.GetOutput())
    stack = vtkImageAppend()
    stack.SetAppendAxis(1)
    for r in rows:
        stack.AddInputData(r)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(stack.GetOutputPort())
    writer.SetCompressionLevel(9)
    writer.Write()


def main(argv):
    args = list(argv)
    readme = None
    if "-readme" in args:
        i = args.index("-readme")
        readme = args[i + 1]
        del args[i:i + 2]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        return 1
    directory = args[0]
    if not os.environ.get("DISPLAY"):
        for attempt in range(3):
            rc = subprocess.call(["xvfb-run", "-a", "-s", "-screen 0 1600x1200x24", sys.executable,
                                  os.path.abspath(__file__)] + argv)
            if rc == 0:
                return 0
            print(f"speedVsErrorReport: attempt {attempt + 1} under xvfb-run failed (status {rc})", file=sys.stderr)
        return 1
    sodComments, sod = read(os.path.join(directory, "sod.csv"))
    sedovComments, sedov = read(os.path.join(directory, "sedov.csv"))
    text = markdown(sodComments, sod, sedovComments, sedov)
    with open(os.path.join(directory, "tables.md"), "w") as f:
        f.write(text)
    png = os.path.join(directory, "speedVsError.png")
    plot(sod, sedov, png)
    if not os.path.getsize(png):
        print(f"speedVsErrorReport: {png} is empty", file=sys.stderr)
        return 1
    if readme:
        with open(readme) as f:
            body = f.read()
        if BEGIN not in body or END not in body:
            print(f"speedVsErrorReport: {readme} has no '{BEGIN}' ... '{END}' block", file=sys.stderr)
            return 1
        head, rest = body.split(BEGIN, 1)
        tail = rest.split(END, 1)[1]
        with open(readme, "w") as f:
            f.write(head + BEGIN + "\n" + text + END + tail)
    print(f"wrote {os.path.join(directory, 'tables.md')} and {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
