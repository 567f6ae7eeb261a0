#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Integration tests of the three utilities on copies of the ballisticCloud tutorial.

Command-line handling, bad input (message, file, line, entry, exit status), unused-keyword
warnings and -strict, refusal to overwrite results, diagnosis of a blown-up run, a clean stop on
SIGTERM, and a restart that reproduces the uninterrupted run bit for bit.
Each message checked here is also printed, so the test log shows what a user sees.
"""
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest
import xml.etree.ElementTree as ET

from caseFiles import edit, read_bytes, stop_by_signal

BIN = os.environ["ERA_BUILD_BIN"]
SOURCE = os.environ["ERA_SOURCE_DIR"]
TUTORIAL = os.path.join(SOURCE, "tutorials", "basic", "ballisticCloud")


def run(app, *args, case=None, check=None):
    cmd = [os.path.join(BIN, app)] + list(args)
    if case:
        cmd += ["-case", case]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if check is not None and p.returncode != check:
        raise AssertionError(f"{' '.join(cmd)} exited {p.returncode}, expected {check}\n"
                             f"stdout:\n{p.stdout[-3000:]}\nstderr:\n{p.stderr[-3000:]}")
    return p






def line_of(path, needle):
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if needle in line:
                return n
    raise AssertionError(needle)


class Case:
    def __init__(self, tmp, name="cloud"):
        self.root = os.path.join(tmp, name)
        shutil.copytree(TUTORIAL, self.root)
        self.controlDict = os.path.join(self.root, "system", "controlDict")

    def setup(self):
        return run("eraCaseSetup", case=self.root, check=0)

    def times(self):
        out = []
        for d in os.listdir(self.root):
            try:
                out.append((float(d), d))
            except ValueError:
                pass
        return [d for _, d in sorted(out)]


def show(title, p):
    print(f"--- {title} (exit {p.returncode}) ---\n{p.stderr.strip()}\n")


class CommandLine(unittest.TestCase):
    def test_unknown_option_prints_usage_and_fails(self):
        for app in ("eraCaseSetup", "sphSolve", "sphPostProcess"):
            p = run(app, "-badopt")
            show(f"{app} -badopt", p)
            self.assertEqual(p.returncode, 1)
            self.assertIn("-badopt", p.stderr)
            self.assertIn("Usage: " + app, p.stderr)

    def test_help_and_list(self):
        for app in ("eraCaseSetup", "sphSolve", "sphPostProcess"):
            p = run(app, "-help", check=0)
            self.assertIn("-case", p.stdout)
            self.assertNotIn("--case", p.stdout)
        p = run("sphSolve", "-list", check=0)
        for family in ("functionObject", "integrator", "package"):
            self.assertIn(family, p.stdout)
        self.assertIn("gravity", run("sphSolve", "-list", "package", check=0).stdout)
        self.assertIn("box", run("eraCaseSetup", "-list", "geometry", check=0).stdout)
        p = run("sphSolve", "-list", "nonsense")
        show("sphSolve -list nonsense", p)
        self.assertEqual(p.returncode, 1)
        self.assertIn("functionObject", p.stderr)

    def test_missing_case(self):
        for app in ("eraCaseSetup", "sphSolve", "sphPostProcess"):
            p = run(app, case="/nonexistent/case")
            show(f"{app} -case /nonexistent/case", p)
            self.assertEqual(p.returncode, 1)
            self.assertIn("/nonexistent/case", p.stderr)


class BadInput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.case = Case(self.tmp)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_wrong_word_names_entry_line_and_choices(self):
        edit(self.case.controlDict, "writeControl    adjustableRunTime;", "writeControl    bogus;")
        self.case.setup()
        p = run("sphSolve", case=self.case.root)
        show("writeControl bogus", p)
        self.assertEqual(p.returncode, 1)
        self.assertIn("bogus is not in enumeration", p.stderr)
        self.assertIn("adjustableRunTime", p.stderr)
        self.assertIn("system/controlDict/writeControl", p.stderr)
        self.assertIn(f"at line {line_of(self.case.controlDict, 'writeControl')}", p.stderr)
        self.assertEqual(self.case.times(), ["0"])  # nothing written

    def test_wrong_token_type(self):
        edit(self.case.controlDict, "endTime         1;", "endTime         abc;")
        self.case.setup()
        p = run("sphSolve", case=self.case.root)
        show("endTime abc", p)
        self.assertEqual(p.returncode, 1)
        self.assertIn("system/controlDict/endTime", p.stderr)
        self.assertIn("abc", p.stderr)

    def test_wrong_unit(self):
        path = os.path.join(self.case.root, "system", "caseSetupDict")
        edit(path, "dx              5 [mm];", "dx              5 [kg];")
        p = run("eraCaseSetup", case=self.case.root)
        show("dx 5 [kg]", p)
        self.assertEqual(p.returncode, 1)
        self.assertIn("system/caseSetupDict/dx", p.stderr)
        self.assertIn(f"at line {line_of(path, 'dx  ')}", p.stderr)

    def test_unknown_geometry_lists_types(self):
        path = os.path.join(self.case.root, "system", "caseSetupDict")
        edit(path, "type sphere;", "type sphear;")
        p = run("eraCaseSetup", case=self.case.root)
        show("geometry type sphear", p)
        self.assertEqual(p.returncode, 1)
        self.assertIn("sphere", p.stderr)
        self.assertIn("box", p.stderr)
        self.assertIn("bodies/disc/geometry", p.stderr)

    def test_unused_keyword_warns_with_suggestion_and_strict_fails(self):
        edit(self.case.controlDict, "writeFormat     binary;", "writeFormatt    binary;")
        self.case.setup()
        p = run("sphSolve", case=self.case.root, check=0)
        show("writeFormatt (warning)", p)
        self.assertIn("writeFormatt", p.stderr)
        self.assertIn("did you mean 'writeFormat'", p.stderr)
        shutil.rmtree(os.path.join(self.case.root, "VTK"))
        for t in self.case.times()[1:]:
            shutil.rmtree(os.path.join(self.case.root, t))
        p = run("sphSolve", "-strict", case=self.case.root)
        show("writeFormatt -strict", p)
        self.assertEqual(p.returncode, 1)
        self.assertEqual(self.case.times(), ["0"])

    def test_case_setup_refuses_to_overwrite_results(self):
        self.case.setup()
        run("sphSolve", case=self.case.root, check=0)
        p = run("eraCaseSetup", case=self.case.root)
        show("eraCaseSetup over results", p)
        self.assertEqual(p.returncode, 1)
        self.assertIn("-force", p.stderr)
        self.assertIn("1", self.case.times())
        run("eraCaseSetup", "-force", case=self.case.root, check=0)

    def test_post_process_unknown_function_lists_choices(self):
        self.case.setup()
        p = run("sphPostProcess", "-func", "prbes", case=self.case.root)
        show("sphPostProcess -func prbes", p)
        self.assertEqual(p.returncode, 1)
        self.assertIn("probes", p.stderr)
        self.assertIn("gauges", p.stderr)

    def test_blow_up_is_diagnosed(self):
        edit(os.path.join(self.case.root, "constant", "sphProperties"), "(0 -9.81 0)", "(0 1e308 0)")
        edit(self.case.controlDict, "deltaT          1e-3;", "deltaT          10;")
        edit(self.case.controlDict, "maxDeltaT       1e-3;", "maxDeltaT       10;")
        edit(self.case.controlDict, "endTime         1;", "endTime         100;")
        self.case.setup()
        p = run("sphSolve", case=self.case.root)
        show("blow-up", p)
        self.assertEqual(p.returncode, 1)
        self.assertRegex(p.stderr, r"Non-finite (v|x)")
        self.assertIn("of set 'disc'", p.stderr)
        self.assertIn("last good write", p.stderr)


class RunControl(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_sigterm_writes_a_complete_time_and_exits_nonzero(self):
        case = Case(self.tmp)
        edit(case.controlDict, "endTime         1;", "endTime         1000;")
        edit(case.controlDict, "writeInterval   0.1;", "writeInterval   500;")
        edit(case.controlDict, "deltaT          1e-3;", "deltaT          1e-4;")
        case.setup()
        code, out, err = stop_by_signal([os.path.join(BIN, "sphSolve"), "-case", case.root], signal.SIGTERM, 120)
        print(f"--- SIGTERM (exit {code}) ---\n{err.strip()}\n")
        self.assertEqual(code, 1)
        self.assertIn("stopped by signal", err)
        times = case.times()
        self.assertGreater(len(times), 1)
        last = os.path.join(case.root, times[-1])
        self.assertTrue(os.path.isfile(os.path.join(last, "uniform", "time")))
        self.assertTrue(os.path.isfile(os.path.join(last, "particles", "disc", "x")))
        self.assertFalse([d for d in os.listdir(case.root) if d.endswith(".writing")])
        self.assertIn("End", out)

    def test_restart_reproduces_the_uninterrupted_run_exactly(self):
        whole = Case(self.tmp, "whole")
        whole.setup()
        run("sphSolve", case=whole.root, check=0)

        parts = Case(self.tmp, "parts")
        parts.setup()
        edit(parts.controlDict, "endTime         1;", "endTime         0.5;")
        run("sphSolve", case=parts.root, check=0)
        edit(parts.controlDict, "endTime         0.5;", "endTime         1;")
        p = run("sphSolve", case=parts.root, check=0)
        self.assertIn("starting from time 0.5", p.stdout)

        for field in ("x", "v", "dvdt"):
            for body in ("disc", "block"):
                a = read_bytes(os.path.join(whole.root, "1", "particles", body, field))
                b = read_bytes(os.path.join(parts.root, "1", "particles", body, field))
                self.assertEqual(a, b, f"{body}/{field} differs after restart")
        # the .pvd is extended, not overwritten; probes continue in a new start-time folder
        entries = [d.attrib for d in ET.parse(os.path.join(parts.root, "VTK", "parts.pvd")).getroot().iter("DataSet")]
        self.assertEqual(len({e["timestep"] for e in entries}), 11)
        self.assertTrue(os.path.isdir(os.path.join(parts.root, "postProcessing", "gauges", "0.5")))
        self.assertTrue(os.path.isdir(os.path.join(parts.root, "postProcessing", "gauges", "0")))

    def test_post_process_on_stored_times(self):
        case = Case(self.tmp)
        case.setup()
        run("sphSolve", "-noFunctionObjects", case=case.root, check=0)
        self.assertFalse(os.path.exists(os.path.join(case.root, "postProcessing")))
        run("sphPostProcess", "-func", "discAverage", "-time", "0.5:1", case=case.root, check=0)
        with open(os.path.join(case.root, "postProcessing", "discAverage", "0.5", "setAverage.dat")) as f:
            rows = [line for line in f if not line.startswith("#")]
        self.assertEqual(len(rows), 6)
        p = run("sphPostProcess", "-func", "vtk", "-latestTime", case=case.root, check=0)
        self.assertIn("Time = 1", p.stdout)
        # output that exists already is kept unless -overwrite is given
        p = run("sphPostProcess", "-func", "discAverage", "-time", "0.5:1", case=case.root)
        show("sphPostProcess over existing output", p)
        self.assertEqual(p.returncode, 1)
        self.assertIn("-overwrite", p.stderr)
        run("sphPostProcess", "-func", "discAverage", "-time", "0.5:1", "-overwrite", case=case.root, check=0)


class RunControlOptions(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.case = Case(self.tmp)
        self.case.setup()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_time_option_restarts_from_a_chosen_time_and_purge_write_keeps_the_newest(self):
        edit(self.case.controlDict, "endTime         1;", "endTime         0.5;")
        run("sphSolve", case=self.case.root, check=0)
        edit(self.case.controlDict, "endTime         0.5;", "endTime         1;")
        edit(self.case.controlDict, "purgeWrite      0;", "purgeWrite      2;")
        p = run("sphSolve", "-time", "0.2", case=self.case.root, check=0)
        self.assertIn("starting from time 0.2", p.stdout)
        # written by this run: 0.3 ... 1, of which the two newest are kept; earlier ones untouched
        self.assertEqual(self.case.times(), ["0", "0.1", "0.2", "0.9", "1"])
        p = run("sphSolve", "-time", "0.33", case=self.case.root)
        show("sphSolve -time 0.33", p)
        self.assertEqual(p.returncode, 1)
        self.assertIn("-time 0.33 (command line)", p.stderr)

    def test_stop_at_write_now_edited_into_a_running_case(self):
        edit(self.case.controlDict, "endTime         1;", "endTime         1000;")
        edit(self.case.controlDict, "deltaT          1e-3;", "deltaT          1e-4;")
        edit(self.case.controlDict, "writeInterval   0.1;", "writeInterval   500;")
        proc = subprocess.Popen([os.path.join(BIN, "sphSolve"), "-case", self.case.root], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        time.sleep(2)
        edit(self.case.controlDict, "stopAt          endTime;", "stopAt          writeNow;")
        future = time.time() + 5
        os.utime(self.case.controlDict, (future, future))  # a later mtime even on coarse clocks
        out, err = proc.communicate(timeout=120)
        self.assertEqual(proc.returncode, 0, err)
        self.assertIn("Re-read system/controlDict", out)
        times = self.case.times()
        self.assertEqual(len(times), 2)
        self.assertTrue(os.path.isfile(os.path.join(self.case.root, times[-1], "uniform", "time")))


class Hydrodynamics(unittest.TestCase):
    def test_predictor_corrector_solves_sod_as_well_as_the_leapfrog(self):
        tmp = tempfile.mkdtemp()
        try:
            case = os.path.join(tmp, "sod")
            shutil.copytree(os.path.join(SOURCE, "tutorials", "hydro", "sodShockTube1D"), case)
            edit(os.path.join(case, "system", "sphSchemes"), "integrator      leapfrog;",
                 "integrator      predictorCorrector;")
            run("eraCaseSetup", case=case, check=0)
            run("sphSolve", case=case, check=0)
            with open(os.path.join(case, "postProcessing", "sodError", "0", "exactError.dat")) as f:
                rows = [line.split() for line in f if line.strip() and not line.startswith("#")]
            l1 = float(rows[-1][1])
            print(f"predictorCorrector Sod L1(rho) at t = {rows[-1][0]}: {l1:.5f} (measured 0.00373)")
            self.assertLess(l1, 0.0041)
        finally:
            shutil.rmtree(tmp)

    def test_restart_is_exact_with_hydrodynamics_and_resorting(self):
        for integrator in ("leapfrog", "predictorCorrector"):
            with self.subTest(integrator=integrator):
                self.check_restart(integrator)

    def check_restart(self, integrator):
        tmp = tempfile.mkdtemp()
        try:
            cases = {}
            for name in ("whole", "parts"):
                case = os.path.join(tmp, name)
                shutil.copytree(os.path.join(SOURCE, "tutorials", "hydro", "sodShockTube1D"), case)
                edit(os.path.join(case, "system", "controlDict"), "endTime         0.2;", "endTime         0.1;")
                edit(os.path.join(case, "constant", "sphProperties"), "eta              1.3;",
                     "eta              1.3;\n        resortInterval   7;")
                edit(os.path.join(case, "system", "sphSchemes"), "integrator      leapfrog;",
                     f"integrator      {integrator};")
                run("eraCaseSetup", case=case, check=0)
                cases[name] = case
            run("sphSolve", case=cases["whole"], check=0)
            control = os.path.join(cases["parts"], "system", "controlDict")
            edit(control, "endTime         0.1;", "endTime         0.05;")
            run("sphSolve", case=cases["parts"], check=0)
            edit(control, "endTime         0.05;", "endTime         0.1;")
            run("sphSolve", case=cases["parts"], check=0)
            for body in ("left", "right"):
                for field in ("x", "v", "rho", "e", "h", "p", "id"):
                    a = read_bytes(os.path.join(cases["whole"], "0.1", "particles", body, field))
                    b = read_bytes(os.path.join(cases["parts"], "0.1", "particles", body, field))
                    self.assertEqual(a, b, f"{integrator}: {body}/{field} differs after a restart")
        finally:
            shutil.rmtree(tmp)

    def test_one_and_two_threads_give_the_same_result_bit_for_bit(self):
        tmp = tempfile.mkdtemp()
        try:
            results = []
            for threads in ("1", "2"):
                case = os.path.join(tmp, "sod" + threads)
                shutil.copytree(os.path.join(SOURCE, "tutorials", "hydro", "sodShockTube1D"), case)
                edit(os.path.join(case, "system", "controlDict"), "endTime         0.2;", "endTime         0.05;")
                env = dict(os.environ, OMP_NUM_THREADS=threads)
                for app in ("eraCaseSetup", "sphSolve"):
                    subprocess.run([os.path.join(BIN, app), "-case", case, "-noFunctionObjects"][: 3 if app ==
                                   "eraCaseSetup" else 4], env=env, check=True, capture_output=True)
                results.append({(body, field): read_bytes(os.path.join(case, "0.05", "particles", body, field))
                                for body in ("left", "right") for field in ("x", "v", "rho", "e", "p")})
            for key in results[0]:
                self.assertEqual(results[0][key], results[1][key], f"{key} differs between 1 and 2 threads")
        finally:
            shutil.rmtree(tmp)

    def check_parts_and_threads(self, cases, end, half, endName, body, fields):
        """Run cases["whole"] to `end`, cases["parts"] to `half` and then on to `end` (a restart),
        cases["twoThreads"] to `end` on 2 threads; the `fields` of `body` at time `endName` must
        equal the whole 1-thread run's bit for bit."""
        run("sphSolve", case=cases["whole"], check=0)
        control = os.path.join(cases["parts"], "system", "controlDict")
        edit(control, f"endTime         {end};", f"endTime         {half};")
        run("sphSolve", case=cases["parts"], check=0)
        edit(control, f"endTime         {half};", f"endTime         {end};")
        run("sphSolve", case=cases["parts"], check=0)
        subprocess.run([os.path.join(BIN, "sphSolve"), "-case", cases["twoThreads"]], check=True,
                       capture_output=True, env=dict(os.environ, OMP_NUM_THREADS="2"))
        for other in ("parts", "twoThreads"):
            for field in fields:
                a = read_bytes(os.path.join(cases["whole"], endName, "particles", body, field))
                b = read_bytes(os.path.join(cases[other], endName, "particles", body, field))
                self.assertEqual(a, b, f"{other}: {body}/{field} differs from the uninterrupted 1-thread run")

    def test_solid_restart_and_threads_are_exact(self):
        """The elastic-plastic piston (deviatoric stress, plastic strain, wall ghosts): a run in two
        parts equals the whole run bit for bit, and 2 threads equal 1."""
        tmp = tempfile.mkdtemp()
        try:
            cases = {}
            for name in ("whole", "parts", "twoThreads"):
                case = os.path.join(tmp, name)
                shutil.copytree(os.path.join(SOURCE, "tutorials", "solids", "elasticPlasticPiston1D"), case)
                control = os.path.join(case, "system", "controlDict")
                edit(control, "endTime         3e-6;", "endTime         1e-6;")
                edit(control, "writeInterval   1e-6;", "writeInterval   5e-7;")
                run("eraCaseSetup", case=case, check=0)
                cases[name] = case
            self.check_parts_and_threads(cases, "1e-6", "5e-7", "1e-06", "bar",
                                         ("x", "v", "rho", "e", "S", "epsP", "p"))
        finally:
            shutil.rmtree(tmp)

    def test_total_lagrangian_restart_and_threads_are_exact(self):
        """The oscillating plate in the total Lagrangian formulation (reference neighbours, F, the
        fields xRef and rhoRef, hourglass control): a run in two parts equals the whole run bit for
        bit, and 2 threads equal 1."""
        tmp = tempfile.mkdtemp()
        try:
            cases = {}
            for name in ("whole", "parts", "twoThreads"):
                case = os.path.join(tmp, name)
                shutil.copytree(os.path.join(SOURCE, "tutorials", "solids", "oscillatingPlate"), case)
                properties = os.path.join(case, "constant", "sphProperties")
                with open(properties) as f:  # as the tutorial's Allrun makes run.totalLagrangian
                    lines = [line for line in f if line.split()[:1] not in (["density"], ["velocityGradient"])]
                with open(properties, "w") as f:
                    f.writelines("        formulation totalLagrangian;\n" if line.split()[:1] == ["stressDivergence"]
                                 else line for line in lines)
                materials = os.path.join(case, "constant", "materialProperties")
                with open(materials) as f:
                    lines = [line for line in f if line.split()[:1] != ["artificialStress"]]
                with open(materials, "w") as f:
                    f.writelines(lines)
                control = os.path.join(case, "system", "controlDict")
                edit(control, "endTime         0.3;", "endTime         2e-3;")
                edit(control, "writeInterval   0.01;", "writeInterval   1e-3;")
                run("eraCaseSetup", case=case, check=0)
                cases[name] = case
            self.check_parts_and_threads(cases, "2e-3", "1e-3", "0.002", "plate",
                                         ("x", "v", "rho", "e", "S", "p", "xRef", "rhoRef"))
        finally:
            shutil.rmtree(tmp)


if __name__ == "__main__":
    unittest.main(verbosity=2)
