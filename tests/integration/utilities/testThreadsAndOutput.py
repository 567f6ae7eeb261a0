#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Integration tests of the thread choice and of the VTK output's compression, on copies of the
ballisticCloud tutorial (2184 particles; 1114 with dx 7 mm).

- sphSolve's log says how many threads it runs and how a waiting thread waits, and why: one
  thread per 1000 particles at most when OMP_NUM_THREADS is unset, one a core above, the
  count of OMP_NUM_THREADS when set; OMP_WAIT_POLICY=passive unless the environment chooses
  (the utility executes itself again to set it: the process keeps its PID); -help says so.
- the vtk function object's `compression` (lz4, zlib, none) writes files that python3-vtk9's
  vtkXMLPolyDataReader (ParaView's reader) reads back to the same values; a wrong word is an
  error naming the file, line, entry and choices.
"""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

from caseFiles import edit

BIN = os.environ["ERA_BUILD_BIN"]
SOURCE = os.environ["ERA_SOURCE_DIR"]
TUTORIAL = os.path.join(SOURCE, "tutorials", "basic", "ballisticCloud")
CORES = len(os.sched_getaffinity(0))
THREAD_VARIABLES = ("OMP_NUM_THREADS", "OMP_WAIT_POLICY", "GOMP_SPINCOUNT", "ERA_OMP_WAIT_POLICY_DEFAULT")


def environment(**chosen):
    """The test's environment without any thread variable, then `chosen`."""
    env = {k: v for k, v in os.environ.items() if k not in THREAD_VARIABLES}
    env.update(chosen)
    return env


def run(app, case, env, check=0):
    p = subprocess.Popen([os.path.join(BIN, app), "-case", case], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    out, err = p.communicate(timeout=300)
    if check is not None and p.returncode != check:
        raise AssertionError(f"{app} exited {p.returncode}, expected {check}\nstdout:\n{out[-3000:]}\n"
                             f"stderr:\n{err[-3000:]}")
    return p.pid, out, err


def make_case(tmp, name, end="0.01", dx=None):
    """A copy of the tutorial set up (eraCaseSetup) to run to `end`, with a lattice spacing `dx`."""
    case = os.path.join(tmp, name)
    shutil.copytree(TUTORIAL, case)
    edit(os.path.join(case, "system", "controlDict"), "endTime         1;", f"endTime         {end};")
    if dx:
        edit(os.path.join(case, "system", "caseSetupDict"), "dx              5 [mm];", f"dx              {dx};")
    _, out, _ = run("eraCaseSetup", case, environment(OMP_NUM_THREADS="1"))
    return case, int(re.search(r"Total: (\d+) particles", out).group(1))


def threads_line(out):
    lines = [line for line in out.splitlines() if line.startswith("Threads: ")]
    assert len(lines) == 1, out[:3000]
    print(lines[0])
    return lines[0]


class Threads(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.small, cls.smallSize = make_case(cls.tmp, "small", dx="7 [mm]")
        cls.large, cls.largeSize = make_case(cls.tmp, "large")
        assert cls.smallSize < 2000 <= cls.largeSize, (cls.smallSize, cls.largeSize)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_a_small_case_runs_on_one_thread_that_sleeps_when_waiting(self):
        pid, out, _ = run("sphSolve", self.small, environment())
        line = threads_line(out)
        self.assertIn("OMP_WAIT_POLICY=passive, eraSPH's default", line)
        if CORES > 1:
            self.assertTrue(line.startswith(f"Threads: 1 ({self.smallSize} particles, one thread per 1000, of {CORES} "
                                            "cores"), line)
        self.assertIn("OpenMP threads: 1\n", out)
        # the utility executed itself again to set the wait policy: the same process
        self.assertIn(f"PID    : {pid}\n", out)

    def test_a_large_case_runs_on_every_core(self):
        if CORES * 1000 > self.largeSize:
            self.skipTest(f"{CORES} cores: the case is too small to use them all")
        _, out, _ = run("sphSolve", self.large, environment())
        line = threads_line(out)
        self.assertTrue(line.startswith(f"Threads: {CORES} (one a core; OMP_NUM_THREADS sets the count)"), line)
        self.assertIn(f"OpenMP threads: {CORES}\n", out)

    def test_the_environment_decides_when_it_sets_the_variables(self):
        _, out, _ = run("sphSolve", self.small, environment(OMP_NUM_THREADS="2", OMP_WAIT_POLICY="active"))
        self.assertEqual(threads_line(out), "Threads: 2 (OMP_NUM_THREADS=2); waiting as the environment sets it "
                                            "(OMP_WAIT_POLICY=active)")
        self.assertIn("OpenMP threads: 2\n", out)
        _, out, _ = run("sphSolve", self.small, environment(OMP_NUM_THREADS="1", GOMP_SPINCOUNT="1000"))
        self.assertEqual(threads_line(out), "Threads: 1 (OMP_NUM_THREADS=1); waiting as the environment sets it "
                                            "(GOMP_SPINCOUNT=1000)")

    def test_the_other_utilities_report_their_threads(self):
        p = subprocess.run([os.path.join(BIN, "sphPostProcess"), "-case", self.small, "-func", "vtk", "-latestTime"],
                           capture_output=True, text=True, env=environment(OMP_NUM_THREADS="2"), check=True)
        self.assertIn("Threads: 2 (OMP_NUM_THREADS=2); a waiting thread sleeps (OMP_WAIT_POLICY=passive, eraSPH's "
                      "default)", p.stdout)

    def test_help_says_how_the_count_is_chosen_and_set(self):
        p = subprocess.run([os.path.join(BIN, "sphSolve"), "-help"], capture_output=True, text=True, check=True)
        for text in ("OMP_NUM_THREADS", "one per 1000 particles", "OMP_WAIT_POLICY=passive", "GOMP_SPINCOUNT",
                     "'Threads:'"):
            self.assertIn(text, p.stdout)


VTK_FUNCTION = """functions
{
    vtk
    {
        type            vtk;
        compression     %s;
    }
"""


class VtkCompression(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def read_vtp(self, case):
        import vtk  # python3-vtk9, a dependency of the build
        from vtkmodules.util.numpy_support import vtk_to_numpy
        out = {}
        for name in ("disc", "block"):
            directory = os.path.join(case, "VTK", name)
            files = sorted(os.listdir(directory))
            self.assertEqual(len(files), 3, files)  # 0, 0.005, 0.01
            for f in files:
                reader = vtk.vtkXMLPolyDataReader()
                reader.SetFileName(os.path.join(directory, f))
                reader.Update()
                data = reader.GetOutput()
                arrays = {"points": vtk_to_numpy(data.GetPoints().GetData()).copy()}
                for k in range(data.GetPointData().GetNumberOfArrays()):
                    a = data.GetPointData().GetArray(k)
                    arrays[a.GetName()] = vtk_to_numpy(a).copy()
                out[f] = arrays
                with open(os.path.join(directory, f), "rb") as raw:
                    head = raw.read(600).decode("latin-1")
                out[f]["compressor"] = re.search(r'compressor="(\w+)"', head)
        return out

    def test_every_compression_reads_back_the_same_values(self):
        results = {}
        for compression in ("lz4", "zlib", "none"):
            case, _ = make_case(self.tmp, compression)
            control = os.path.join(case, "system", "controlDict")
            edit(control, "writeInterval   0.1;", "writeInterval   0.005;")
            edit(control, "functions\n{\n", VTK_FUNCTION % compression, count=1)
            run("sphSolve", case, environment(OMP_NUM_THREADS="2"))
            results[compression] = self.read_vtp(case)
        expected = {"lz4": "vtkLZ4DataCompressor", "zlib": "vtkZLibDataCompressor", "none": None}
        for compression, files in results.items():
            for f, arrays in files.items():
                found = arrays.pop("compressor")
                self.assertEqual(found.group(1) if found else None, expected[compression], f)
        reference = results["none"]
        for compression in ("lz4", "zlib"):
            self.assertEqual(sorted(results[compression]), sorted(reference))
            for f, arrays in results[compression].items():
                self.assertEqual(sorted(arrays), sorted(reference[f]), f)
                for name, values in arrays.items():
                    self.assertTrue((values == reference[f][name]).all(), f"{compression} {f} {name}")
        self.assertIn("rho", reference[sorted(reference)[0]])

    def test_a_wrong_compression_names_file_line_entry_and_choices(self):
        case, _ = make_case(self.tmp, "bad")
        control = os.path.join(case, "system", "controlDict")
        edit(control, "functions\n{\n", VTK_FUNCTION % "lz5", count=1)
        with open(control) as f:
            line = next(n for n, text in enumerate(f, 1) if "compression" in text)
        _, _, err = run("sphSolve", case, environment(OMP_NUM_THREADS="1"), check=1)
        print(err)
        for text in ("lz5", "lz4", "zlib", "none", "system/controlDict/functions/vtk/compression", f"line {line}"):
            self.assertIn(text, err)
        self.assertFalse(os.path.exists(os.path.join(case, "VTK")))


if __name__ == "__main__":
    unittest.main(verbosity=2)
