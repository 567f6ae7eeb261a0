#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The bad-input catalogue: hostile input given to the utilities as a user would give it, each of
which must stop the utility with a clear error (exit status 1, `<utility>: error: ...` naming
the file or entry and the fault), never a crash, a hang or a silent run.

The inputs: particle field files of the start time (truncated, mis-sized, binary-garbled,
of the wrong class or arch, missing; values out of range: negative density, NaN, h = 0),
dictionaries (missing entries, wrong units, out-of-range values: dx = 0, negative density,
negative deltaT) and the generators of eraCaseSetup (shapedCharge cone angle 0 and 180, liner
thickness 0, eraSandwich h1 = 0). badInputCatalogue.md beside this file lists each input and the
message it gives (the case's path written <case>); the test checks that it is current. After
changing a message, rewrite it with
    ERA_WRITE_BADINPUT_CATALOGUE=1 ctest -R integration.utilities.badInputCatalogue
"""
import os
import re
import shutil
import subprocess
import tempfile
import time
import unittest
from functools import partial

import caseFiles

BIN = os.environ["ERA_BUILD_BIN"]
SOURCE = os.environ["ERA_SOURCE_DIR"]
edit = partial(caseFiles.edit, count=1)  # the first occurrence
CATALOGUE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "badInputCatalogue.md")

SHAPED_CHARGE = """FoamFile { version 2.0; format ascii; class dictionary; object caseSetupDict; }
dimension       2;
geometry        axisymmetric;
dx              2 [mm];
hdx             1.3;
generators
{
    charge
    {
        type        shapedCharge;
        diameter    40 [mm];
        length      50 [mm];
        coneAngle   60;
        liner       { thickness 2 [mm]; material copper; rho 8930 [kg/m^3]; }
        explosive   { material compB; rho 1717 [kg/m^3]; e 4.950495e6 [J/kg]; }
    }
    era
    {
        type        eraSandwich;
        length      60 [mm];
        charge      charge;
        upperPlate  { thickness 2 [mm]; material steel; rho 7830 [kg/m^3]; }
        explosive   { thickness 4 [mm]; material compB; rho 1717 [kg/m^3]; e 4.950495e6 [J/kg]; }
        lowerPlate  { thickness 2 [mm]; material steel; rho 7830 [kg/m^3]; }
    }
}
"""




def truncate(path, fraction):
    with open(path, "rb") as f:
        data = f.read()
    with open(path, "wb") as f:
        f.write(data[: int(len(data) * fraction)])


def binary_body(path):
    """(data, first byte, end byte) of the raw values of a binary field file."""
    with open(path, "rb") as f:
        data = f.read()
    match = re.search(rb"\n(\d+)\n\(", data[data.index(b"}") :])
    first = data.index(b"}") + match.end()
    return data, first, data.rindex(b")")


def garble_body(path):
    """Overwrite the middle eighth of the raw values with 0xff bytes (NaN doubles)."""
    data, first, end = binary_body(path)
    a = first + (end - first) // 2
    b = a + (end - first) // 8
    with open(path, "wb") as f:
        f.write(data[:a] + b"\xff" * (b - a) + data[b:])


def garble_close(path):
    data, _, end = binary_body(path)
    with open(path, "wb") as f:
        f.write(data[:end] + b"\x07\x00" + data[end + 1 :])


def ascii_values(path, change):
    """Apply change(lines, first, count) to the ascii list of a field file."""
    with open(path) as f:
        lines = f.readlines()
    for k in range(1, len(lines)):
        if lines[k].strip() == "(" and lines[k - 1].strip().isdigit():
            change(lines, k + 1, int(lines[k - 1]))
            break
    with open(path, "w") as f:
        f.writelines(lines)


def set_line(index, text):
    def change(lines, first, count):
        lines[first + index] = text + "\n"
    return change


def count_line(delta):
    def change(lines, first, count):
        lines[first - 2] = f"{count + delta}\n"
    return change


# (title, base case, the input as a user would describe it, mutation(case), utility, expected substrings)
# Base cases: "sod"/"sodAscii" = hydro/sodShockTube1D set up (binary / ascii 0 directory), then the
# mutation, then sphSolve; "sodSetup" = the same before eraCaseSetup; "charge" = the shaped charge
# and ERA sandwich above, then eraCaseSetup.
def field(case, body, name):
    return os.path.join(case, "0", "particles", body, name)


def control(case):
    return os.path.join(case, "system", "controlDict")


def setup_dict(case):
    return os.path.join(case, "system", "caseSetupDict")


INPUTS = [
    # particle field files of the start time
    ("Truncated binary field file", "sod", "0/particles/left/x cut to half its bytes",
     lambda c: truncate(field(c, "left", "x"), 0.5), "sphSolve", ["0/particles/left/x", "truncated"]),
    ("Truncated ascii field file", "sodAscii", "0/particles/left/rho cut to 60 % of its bytes",
     lambda c: truncate(field(c, "left", "rho"), 0.6), "sphSolve", ["0/particles/left/rho"]),
    ("Count one short (ascii)", "sodAscii", "0/particles/right/e announces 111 values for a set of 112",
     lambda c: ascii_values(field(c, "right", "e"), count_line(-1)), "sphSolve", ["0/particles/right/e", "111"]),
    ("Count one too many (binary)", "sod", "0/particles/left/e announces 901 values for a set of 900",
     lambda c: edit(field(c, "left", "e"), b"\n900\n(", b"\n901\n("), "sphSolve", ["0/particles/left/e", "901"]),
    ("Binary values garbled", "sod", "the middle eighth of the raw values of 0/particles/left/rho set to 0xff (NaN)",
     lambda c: garble_body(field(c, "left", "rho")), "sphSolve", ["rho", "nan", "set 'left'"]),
    ("Binary list end garbled", "sod", "the ')' after the raw values of 0/particles/left/v replaced by bytes 07 00",
     lambda c: garble_close(field(c, "left", "v")), "sphSolve", ["0/particles/left/v"]),
    ("Header garbled", "sod", "the 'format' keyword of 0/particles/right/h's header replaced by bytes 00 ff",
     lambda c: edit(field(c, "right", "h"), b"format", b"\x00\xff"), "sphSolve", ["0/particles/right/h"]),
    ("Unknown arch", "sod", "arch \"LSB;label=16;scalar=64\" in 0/particles/left/m",
     lambda c: edit(field(c, "left", "m"), b"label=32", b"label=16"), "sphSolve", ["0/particles/left/m", "label=16"]),
    ("Wrong class", "sod", "class scalarField in the vector field file 0/particles/left/v",
     lambda c: edit(field(c, "left", "v"), b"vectorField", b"scalarField"), "sphSolve", ["0/particles/left/v", "scalarField"]),
    ("Missing field file", "sod", "0/particles/left/rho removed",
     lambda c: os.remove(field(c, "left", "rho")), "sphSolve", ["0/particles/left/rho"]),
    ("Missing particleSets", "sod", "0/particles/particleSets removed",
     lambda c: os.remove(os.path.join(c, "0", "particles", "particleSets")), "sphSolve", ["particleSets"]),
    ("Set size disagrees with the files", "sod", "particleSets gives set 'right' 113 particles, its files hold 112",
     lambda c: edit(os.path.join(c, "0", "particles", "particleSets"), "size            112;", "size            113;"),
     "sphSolve", ["right", "113"]),
    ("Negative density in the start time", "sodAscii", "rho of particle 10 of set 'left' set to -1",
     lambda c: ascii_values(field(c, "left", "rho"), set_line(10, "-1")), "sphSolve",
     ["Negative density rho = -1", "particle 10 of set 'left'", "0/particles/left/rho"]),
    ("NaN in the start time", "sodAscii", "v of particle 5 of set 'right' set to (nan 0 0)",
     lambda c: ascii_values(field(c, "right", "v"), set_line(5, "(nan 0 0)")), "sphSolve",
     ["0/particles/right/v"]),
    ("Zero smoothing length in the start time", "sodAscii", "h of particle 0 of set 'right' set to 0",
     lambda c: ascii_values(field(c, "right", "h"), set_line(0, "0")), "sphSolve",
     ["Zero smoothing length h = 0", "particle 0 of set 'right'"]),
    # dictionaries
    ("Missing entry", "sod", "endTime removed from system/controlDict",
     lambda c: edit(control(c), "endTime         0.2;", ""), "sphSolve", ["endTime", "system/controlDict"]),
    ("Wrong unit", "sod", "maxDeltaT 1e-3 [m] in system/controlDict",
     lambda c: edit(control(c), "maxDeltaT       1e-3;", "maxDeltaT       1e-3 [m];"), "sphSolve",
     ["system/controlDict/maxDeltaT", "[m]"]),
    ("Negative deltaT", "sod", "deltaT -1e-5 in system/controlDict",
     lambda c: edit(control(c), "deltaT          1e-5;", "deltaT          -1e-5;"), "sphSolve",
     ["system/controlDict/deltaT"]),
    ("Out-of-range Courant number", "sod", "maxCo 0 in system/controlDict",
     lambda c: edit(control(c), "maxCo           0.3;", "maxCo           0;"), "sphSolve", ["maxCo"]),
    ("Unknown material", "sod", "the material 'gas' renamed 'gass' in constant/materialProperties",
     lambda c: edit(os.path.join(c, "constant", "materialProperties"), "\ngas\n", "\ngass\n"), "sphSolve",
     ["'gas'", "1(gass)"]),
    ("Out-of-range neighbour growth limit", "sod", "neighbourGrowthLimit 0.5 in the hydrodynamics of constant/sphProperties",
     lambda c: edit(os.path.join(c, "constant", "sphProperties"), "eta              1.3;",
                    "eta              1.3;\n        neighbourGrowthLimit 0.5;"), "sphSolve",
     ["neighbourGrowthLimit", "0.5"]),
    ("dx = 0", "sodSetup", "dx 0 for body 'right' in system/caseSetupDict",
     lambda c: edit(setup_dict(c), "dx          0.0088888888889;", "dx          0;"), "eraCaseSetup",
     ["dx", "system/caseSetupDict"]),
    ("Negative density in the set-up", "sodSetup", "rho -1 for body 'right' in system/caseSetupDict",
     lambda c: edit(setup_dict(c), "rho         0.125;", "rho         -1;"), "eraCaseSetup",
     ["rho", "system/caseSetupDict"]),
    ("Wrong unit in the set-up", "sodSetup", "dx 1 [kg] for body 'left' in system/caseSetupDict",
     lambda c: edit(setup_dict(c), "dx          0.0011111111111;", "dx          1 [kg];"), "eraCaseSetup",
     ["system/caseSetupDict/bodies/left/dx", "[kg]"]),
    # generators of eraCaseSetup
    ("Cone angle 0", "charge", "coneAngle 0 in the shapedCharge generator",
     lambda c: edit(setup_dict(c), "coneAngle   60;", "coneAngle   0;"), "eraCaseSetup", ["coneAngle"]),
    ("Cone angle 180", "charge", "coneAngle 180 in the shapedCharge generator",
     lambda c: edit(setup_dict(c), "coneAngle   60;", "coneAngle   180;"), "eraCaseSetup", ["coneAngle"]),
    ("Liner thickness 0", "charge", "liner { thickness 0 [mm]; } in the shapedCharge generator",
     lambda c: edit(setup_dict(c), "liner       { thickness 2 [mm];", "liner       { thickness 0 [mm];"),
     "eraCaseSetup", ["thickness"]),
    ("h1 = 0", "charge", "upperPlate { thickness 0 [mm]; } in the eraSandwich generator",
     lambda c: edit(setup_dict(c), "upperPlate  { thickness 2 [mm];", "upperPlate  { thickness 0 [mm];"),
     "eraCaseSetup", ["thickness"]),
]


def prepare(tmp, base):
    case = os.path.join(tmp, "case")
    if base == "charge":
        shutil.copytree(os.path.join(SOURCE, "tutorials", "basic", "ballisticCloud"), case)
        with open(setup_dict(case), "w") as f:
            f.write(SHAPED_CHARGE)
        return case
    shutil.copytree(os.path.join(SOURCE, "tutorials", "hydro", "sodShockTube1D"), case)
    if base == "sodAscii":
        edit(control(case), "writeFormat     binary;", "writeFormat     ascii;")
        edit(control(case), "writePrecision  10;", "writePrecision  17;")
    if base != "sodSetup":
        subprocess.run([os.path.join(BIN, "eraCaseSetup"), "-case", case], check=True, capture_output=True)
    return case


class BadInputCatalogue(unittest.TestCase):
    def test_base_cases_are_valid(self):
        tmp = tempfile.mkdtemp()
        try:
            case = prepare(tmp, "charge")
            p = subprocess.run([os.path.join(BIN, "eraCaseSetup"), "-case", case], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
        finally:
            shutil.rmtree(tmp)

    def test_every_input_gives_a_clear_error(self):
        entries = []
        start = time.time()
        for title, base, description, mutate, app, expected in INPUTS:
            with self.subTest(title):
                tmp = tempfile.mkdtemp()
                try:
                    case = prepare(tmp, base)
                    mutate(case)
                    p = subprocess.run([os.path.join(BIN, app), "-case", case], capture_output=True, text=True,
                                       errors="replace", timeout=60)
                    message = p.stderr.strip().replace(case, "<case>")
                    print(f"---- {title}: {description}\n{message}\n")
                    entries.append((title, description, app, message))
                    self.assertEqual(p.returncode, 1, f"{title}: exit {p.returncode} (1 expected)\n{p.stderr}")
                    self.assertIn(f"{app}: error: ", p.stderr)
                    for text in expected:
                        self.assertIn(text, message, title)
                finally:
                    shutil.rmtree(tmp)
        print(f"{len(INPUTS)} inputs in {time.time() - start:.1f} s")
        text = catalogue(entries)
        if os.environ.get("ERA_WRITE_BADINPUT_CATALOGUE"):
            with open(CATALOGUE, "w") as f:
                f.write(text)
        with open(CATALOGUE) as f:
            self.assertEqual(f.read(), text, f"{CATALOGUE} is out of date: rewrite it with "
                             "ERA_WRITE_BADINPUT_CATALOGUE=1 (see the top of testBadInputCatalogue.py)")


def catalogue(entries):
    out = ["# Catalogue of bad input to the utilities\n\n",
           "What eraSPH prints for hostile input given as a user gives it (every utility exits with status 1).\n",
           "Generated by `tests/integration/utilities/testBadInputCatalogue.py`, which checks each message;\n",
           "the dictionary syntax errors are catalogued in `tests/unit/core/data/badInput/README.md`.\n"]
    for title, description, app, message in entries:
        out.append(f"\n## {title}\n\nInput: {description}; `{app}`\n\n```\n{message}\n```\n")
    return "".join(out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
