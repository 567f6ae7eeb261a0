#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reliability of sphSolve: exact restart with every physics on, a clean stop on SIGINT, kill -9 in
the middle of a write, and the diagnosis of deliberately unstable runs.

- Restart: the Held-initiated explosive (hydrodynamics, Johnson-Cook strength of the copper jet,
  programmed burn lit by the impact along paths through the charge) run whole, in three parts
  (stopped before the initiation and again in the middle of the burn) and on two threads; the end
  time directory (every field, the time state, the function objects' state) is the same bit for
  bit, and so are the function objects' output (probes, set averages, conservation with its E0,
  an every-other-write sampling, the Held log), each part's in its own start-time folder, and
  the .pvd, which the parts extend.
- A kill -9 while a time directory is being written leaves every earlier one complete and
  readable, and a restart from the newest one works.
- Unstable runs stop with a diagnosis (what, field and value, time, step, set, particle index, id
  and position, last good write) and write the offending step for ParaView
  (VTK/instability.pvd, opened here with VTK's reader): negative density, a particle that lost
  all its neighbours, a neighbour count that exploded, a time step that collapsed.
Each diagnosis is printed, so that the test log shows what a user sees.
"""
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
import unittest
import xml.etree.ElementTree as ET
from functools import partial

import caseFiles
from caseFiles import read_bytes

BIN = os.environ["ERA_BUILD_BIN"]
SOURCE = os.environ["ERA_SOURCE_DIR"]
edit = partial(caseFiles.edit, count=1)  # the first occurrence


def run(app, case, *args, check=0, threads="1"):
    cmd = [os.path.join(BIN, app), "-case", case] + list(args)
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300,
                       env=dict(os.environ, OMP_NUM_THREADS=threads))
    if check is not None and p.returncode != check:
        raise AssertionError(f"{' '.join(cmd)} exited {p.returncode}, expected {check}\n"
                             f"stdout:\n{p.stdout[-3000:]}\nstderr:\n{p.stderr[-3000:]}")
    return p




def set_entry(path, key, value):
    """Set the top-level entry `key` of a dictionary file to `value`."""
    with open(path) as f:
        text = f.read()
    text, n = re.subn(rf"^{key}\s+[^;]*;", f"{key:<15} {value};", text, count=1, flags=re.M)
    assert n == 1, f"no entry {key} in {path}"
    with open(path, "w") as f:
        f.write(text)




def copy_tutorial(tmp, tutorial, name):
    case = os.path.join(tmp, name)
    shutil.copytree(os.path.join(SOURCE, "tutorials", tutorial), case)
    return case


def times(case):
    out = []
    for d in os.listdir(case):
        try:
            out.append((float(d), d))
        except ValueError:
            pass
    return [d for _, d in sorted(out)]


def files_under(root):
    return sorted(os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs)


def rows_by_time(case, function, file):
    """The rows of postProcessing/<function>/<start>/<file> of every start-time folder, by time
    (a restarted run samples its start time again, into its own folder: the same row)."""
    rows = {}
    folder = os.path.join(case, "postProcessing", function)
    for start in os.listdir(folder) if os.path.isdir(folder) else []:
        path = os.path.join(folder, start, file)
        if os.path.isfile(path):
            with open(path) as f:
                for line in f:
                    if line.strip() and not line.startswith("#"):
                        key = line.split()[0]
                        assert rows.get(key, line) == line, f"{function}/{file}: two rows at time {key} differ"
                        rows[key] = line
    return rows


def pvd_entries(case):
    pvd = os.path.join(case, "VTK", os.path.basename(case) + ".pvd")
    return [(d.attrib["timestep"], d.attrib["name"], d.attrib["file"]) for d in ET.parse(pvd).getroot().iter("DataSet")]


class ExactRestartWithAllPhysics(unittest.TestCase):
    """heldInitiation2D to 0.1 us: the jet strikes at 22 ns and lights the charge."""
    fields_compared = ("x", "v", "rho", "e", "h", "p", "S", "epsP", "lightingTime", "burnFraction")

    def prepare(self, tmp, name):
        case = copy_tutorial(tmp, "explosives/heldInitiation2D", name)
        control = os.path.join(case, "system", "controlDict")
        edit(control, "endTime         0.5e-6;", "endTime         0.1e-6;")
        edit(control, "writeInterval   0.25e-6;", "writeInterval   0.01e-6;")
        edit(control, "functions\n{\n", """functions
{
    gauges        { type probes; fields (p v rho); probeLocations ((0 -0.2e-3 0) (1e-3 -1e-3 0));
                    writeControl timeStep; writeInterval 3; }
    jetAverage    { type setAverage; set jet; fields (x v); writeControl runTime; writeInterval 7e-9; }
    everyOther    { type conservation; writeControl writeTime; writeInterval 2; }
""")
        run("eraCaseSetup", case)
        return case

    def test_restart_in_three_parts_and_two_threads_equal_the_whole_run(self):
        tmp = tempfile.mkdtemp()
        try:
            whole, parts, two = (self.prepare(tmp, n) for n in ("whole", "parts", "twoThreads"))
            start = time.time()
            run("sphSolve", whole)
            control = os.path.join(parts, "system", "controlDict")
            for end in ("0.01e-6", "0.05e-6", "0.1e-6"):  # before the initiation, in the burn, the end
                set_entry(control, "endTime", end)
                p = run("sphSolve", parts)
            self.assertIn("starting from time 5e-08", p.stdout)
            run("sphSolve", two, threads="2")
            print(f"heldInitiation2D whole, in three parts and on two threads: {time.time() - start:.1f} s")
            end = os.path.join(whole, "1e-07")
            names = files_under(end)
            for f in self.fields_compared:
                for body in ("jet", "charge"):
                    self.assertIn(os.path.join("particles", body, f), names)
            self.assertIn(os.path.join("uniform", "functionObjects", "functionObjectProperties"), names)
            for other in (parts, two):
                self.assertEqual(files_under(os.path.join(other, "1e-07")), names)
                for f in names:
                    self.assertEqual(read_bytes(os.path.join(end, f)), read_bytes(os.path.join(other, "1e-07", f)),
                                     f"{os.path.basename(other)}: 1e-07/{f} differs from the uninterrupted run")
            # the burn lit and advanced: a restart in the middle of it was tested
            with open(os.path.join(whole, "postProcessing", "programmedBurn", "0", "held.dat")) as f:
                self.assertIn("\t1\n", f.read())
            # function objects: every part in its own start-time folder, together the whole run's rows
            self.assertEqual(sorted(os.listdir(os.path.join(parts, "postProcessing", "gauges"))), ["0", "1e-08", "5e-08"])
            for function, file in (("gauges", "p"), ("gauges", "v"), ("jetAverage", "setAverage.dat"),
                                   ("everyOther", "conservation.dat"), ("totals", "conservation.dat"),
                                   ("programmedBurn", "held.dat")):
                expected = rows_by_time(whole, function, file)
                self.assertGreater(len(expected), 0, f"{function}/{file}")
                for other in (parts, two):
                    self.assertEqual(rows_by_time(other, function, file), expected,
                                     f"{os.path.basename(other)}: {function}/{file} differs from the whole run's")
            # the .pvd extended by each part, not overwritten
            self.assertEqual(len(pvd_entries(whole)), 2 * 11)
            self.assertEqual([e[:2] for e in pvd_entries(parts)], [e[:2] for e in pvd_entries(whole)])
            for _, _, file in pvd_entries(parts):
                self.assertTrue(os.path.isfile(os.path.join(parts, "VTK", file)), file)
        finally:
            shutil.rmtree(tmp)


class Interrupt(unittest.TestCase):
    def test_sigint_finishes_the_step_writes_the_time_and_exits_nonzero(self):
        """Ctrl-C in a terminal (SIGTERM: testUtilities.py): the Sod tube stopped in its time loop."""
        tmp = tempfile.mkdtemp()
        try:
            case = copy_tutorial(tmp, "hydro/sodShockTube1D", "sod")
            control = os.path.join(case, "system", "controlDict")
            set_entry(control, "endTime", "100")
            set_entry(control, "writeInterval", "50")
            run("eraCaseSetup", case)
            code, out, err = caseFiles.stop_by_signal([os.path.join(BIN, "sphSolve"), "-case", case], signal.SIGINT, 60)
            print(f"--- SIGINT (exit {code}) ---\n{err.strip()}\n")
            self.assertEqual(code, 1)
            self.assertIn(f"stopped by signal {int(signal.SIGINT)}", err)
            last = times(case)[-1]
            self.assertNotEqual(last, "0")
            self.assertIn(f"the state is written in {last}", err)
            for body in ("left", "right"):
                self.assertTrue(os.path.isfile(os.path.join(case, last, "particles", body, "rho")))
            self.assertTrue(os.path.isfile(os.path.join(case, last, "uniform", "time")))
            self.assertIn("End", out)
        finally:
            shutil.rmtree(tmp)


class KillDuringWrite(unittest.TestCase):
    def test_kill_9_in_a_write_leaves_the_earlier_times_complete_and_readable(self):
        """waveShaper2D (30000 particles, a write takes ~0.1 s) writing every step: a SIGKILL while
        the third time directory is being written."""
        tmp = tempfile.mkdtemp()
        try:
            case = copy_tutorial(tmp, "explosives/waveShaper2D", "killed")
            control = os.path.join(case, "system", "controlDict")
            edit(control, "writeControl    adjustableRunTime;", "writeControl    timeStep;")
            edit(control, "writeInterval   0.5e-6;", "writeInterval   1;")
            run("eraCaseSetup", case)
            proc = subprocess.Popen([os.path.join(BIN, "sphSolve"), "-case", case], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL)
            deadline = time.time() + 120
            writing = []
            while proc.poll() is None and time.time() < deadline:
                writing = [d for d in os.listdir(case) if d.endswith(".writing")]
                if writing and len(times(case)) >= 3:
                    proc.send_signal(signal.SIGKILL)
                    break
                time.sleep(0.002)
            proc.wait(timeout=60)
            self.assertEqual(proc.returncode, -signal.SIGKILL, "sphSolve was not killed in a write")
            complete = times(case)
            print(f"killed while writing {writing}; complete time directories: {complete}")
            self.assertTrue(os.path.isdir(os.path.join(case, writing[0])), "the interrupted write is not left aside")
            killed = writing[0][1:-len(".writing")]
            self.assertNotIn(killed, complete)
            # every earlier time is whole: the files particleSets names, for every set, and the state
            for t in complete[1:]:
                sets = sorted(d.name for d in os.scandir(os.path.join(case, t, "particles")) if d.is_dir())
                self.assertEqual(sets, ["charge", "shaper"])
                reference = sorted(os.listdir(os.path.join(case, complete[1], "particles", "charge")))
                for s in sets:
                    self.assertEqual(sorted(os.listdir(os.path.join(case, t, "particles", s))), reference)
                self.assertTrue(os.path.isfile(os.path.join(case, t, "uniform", "time")))
            # readable: post-processing reads every field of every time; the .pvd parses
            run("sphPostProcess", case, "-func", "conservation")
            rows = rows_by_time(case, "conservation", "conservation.dat")
            self.assertEqual(sorted(rows, key=float), [r for r in sorted(rows, key=float)])
            self.assertEqual(len(rows), len(complete))
            for _, _, file in pvd_entries(case):
                self.assertTrue(os.path.isfile(os.path.join(case, "VTK", file)), file)
            # and a restart goes on from the newest complete time (one step), removing the unfinished one
            set_entry(control, "endTime", repr(float(complete[-1]) * 1.000001))
            p = run("sphSolve", case)
            self.assertIn(f"starting from time {complete[-1]}", p.stdout)
            self.assertIn(f"Removed {writing[0]}: a time directory that an interrupted run did not finish", p.stdout)
            self.assertFalse([d for d in os.listdir(case) if d.endswith(".writing")])
        finally:
            shutil.rmtree(tmp)


def field_values(path):
    """(lines, first, count) of an ascii field file: the values are lines[first:first + count]."""
    with open(path) as f:
        lines = f.readlines()
    for k in range(1, len(lines)):
        if lines[k].strip() == "(" and lines[k - 1].strip().isdigit():
            return lines, k + 1, int(lines[k - 1])
    raise AssertionError(f"no ascii list in {path}")


def set_value(case, body, field, index, value):
    """Set value `index` (negative: from the end) of an ascii field file of the start time."""
    path = os.path.join(case, "0", "particles", body, field)
    lines, first, count = field_values(path)
    lines[first + (index % count)] = value + "\n"
    with open(path, "w") as f:
        f.writelines(lines)


class Instabilities(unittest.TestCase):
    """Deliberately unstable runs of the Sod tube (1D, 1012 particles)."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.case = copy_tutorial(self.tmp, "hydro/sodShockTube1D", "sod")
        self.control = os.path.join(self.case, "system", "controlDict")
        self.properties = os.path.join(self.case, "constant", "sphProperties")
        edit(self.control, "writeFormat     binary;", "writeFormat     ascii;")
        edit(self.control, "writePrecision  10;", "writePrecision  17;")
        edit(self.control, "endTime         0.2;", "endTime         0.02;")
        edit(self.control, "writeInterval   0.05;", "writeInterval   0.005;")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def diagnose(self, title, *expected):
        start = time.time()
        p = run("sphSolve", self.case, check=1)
        print(f"--- {title} ({time.time() - start:.1f} s, exit {p.returncode}) ---\n{p.stderr.strip()}\n")
        for text in expected + tuple(re.escape(t) for t in ("at time", "(step ", "last good write: ",
                                                             "for ParaView: VTK/instability.pvd")):
            self.assertRegex(p.stderr, text)
        self.check_dump()
        return p.stderr

    def check_dump(self):
        import vtk  # python3-vtk9, a dependency of the build
        pvd = os.path.join(self.case, "VTK", "instability.pvd")
        entries = {d.attrib["name"]: d.attrib["file"] for d in ET.parse(pvd).getroot().iter("DataSet")}
        self.assertEqual(sorted(entries), ["left", "right"])
        sizes = {"left": 900, "right": 112}
        for name, file in entries.items():
            reader = vtk.vtkXMLPolyDataReader()
            reader.SetFileName(os.path.join(self.case, "VTK", file))
            reader.Update()
            data = reader.GetOutput()
            self.assertEqual(data.GetNumberOfPoints(), sizes[name], file)
            for field in ("rho", "v", "p", "h"):
                self.assertIsNotNone(data.GetPointData().GetArray(field), f"{file}: {field}")

    def test_negative_density(self):
        """The continuity density with a fixed step 30 times the stable one."""
        edit(self.properties, "density          summation;", "density          continuity;")
        edit(self.control, "adjustTimeStep  yes;", "adjustTimeStep  no;")
        edit(self.control, "deltaT          1e-5;", "deltaT          1e-2;")
        run("eraCaseSetup", self.case)
        self.diagnose("negative density", r"Negative density rho = -", r"particle \d+ of set '(left|right)' \(id \d+\) at x = \(")

    def test_a_particle_that_loses_all_its_neighbours(self):
        """The last particle of the tube shot outwards at 10^4 times the sound speed."""
        run("eraCaseSetup", self.case)
        set_value(self.case, "right", "v", -1, "(10000 0 0)")
        self.diagnose("a particle loses all its neighbours", "A particle lost all its neighbours: neighbours = 0",
                      r"\(step 1\)", r"particle 111 of set 'right' \(id 1011\) at x = \(3\.", r"it had \d+ at the previous")

    def test_a_neighbour_count_that_explodes(self):
        """One particle 1.5 m away from the tube: alone, its summation density is its own mass's, its
        variable smoothing length grows each step until it reaches everyone."""
        run("eraCaseSetup", self.case)
        set_value(self.case, "right", "x", -1, "(3 0 0)")
        self.diagnose("the neighbour count explodes", r"The neighbour count exploded: neighbours = \d{3,}",
                      r"particle 111 of set 'right' \(id 1011\)", r"more than 20 x the largest count at the start")

    def test_a_collapsing_time_step(self):
        """The right gas 0.2 m away, flying into the left at 300 times its sound speed: at the impact the
        signal speed, and with it the step, jump by a factor of ~1000 (floor: deltaTCollapse 0.01)."""
        edit(self.control, "maxDeltaT       1e-3;", "maxDeltaT       1e-3;\ndeltaTCollapse  0.01;")
        run("eraCaseSetup", self.case)
        for k in range(112):
            path = os.path.join(self.case, "0", "particles", "right", "x")
            lines, first, _ = field_values(path)
            x = float(lines[first + k].strip("()\n").split()[0])
            set_value(self.case, "right", "x", k, f"({x + 0.2!r} 0 0)")
            set_value(self.case, "right", "v", k, "(-300 0 0)")
        self.diagnose("a collapsing time step", r"The time step collapsed to \S+ \(below 0.01 x the first step's",
                      r"hydrodynamics limits dt to \S+ at particle \d+ of set '(left|right)' \(x = \(",
                      r"signal speed = ")


if __name__ == "__main__":
    unittest.main(verbosity=2)
