#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Toro's left blast (test 3: (rho, u, p) = (1, 0, 1000) | (1, 0, 0.01), gamma 1.4) in the Sod
tutorial's tube with free ends, run to t = 0.012 with the default neighbour-list skin and growth
limit: the left end expands into vacuum and its h grows about 200 times (to 0.28) while the
undisturbed gas keeps its h. A neighbour list whose skin followed the largest h of the scene
listed 161 neighbours at an undisturbed particle at t = 0.0048 and the neighbour watch stopped the
run; the list's skin is now the pair's own (NeighbourList.hpp).

Checks, against the thresholds below (measured for this case plus about 10 %):
- the run reaches t = 0.012 (sphSolve exits 0, the last samples are at 0.012);
- the star region against the exact Riemann solution (the exactError function objects, whose
  header gives p* and u*): L1 of p and v over the left star state x in [0.40, 0.70] and the right
  one in [0.745, 0.775], relative to p* and u*, and of rho;
- the free end did expand (largest h above 0.2), and the list at the last search holds less than
  1.6 times the pairs within the support (issue 21's target);
- mass exact, momentum zero to round-off, energy drift small.
Usage: checkLeftBlast.py (with ERA_BUILD_BIN set, as ctest does)."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
BIN = os.environ["ERA_BUILD_BIN"]
END = 0.012
# measured: left star L1(p)/p* 9.47e-5, L1(v)/u* 4.58e-4, L1(rho) 1.855e-4;
#           right star L1(p)/p* 9.20e-5, L1(v)/u* 5.26e-4, L1(rho) 5.67e-3
STAR = {"leftStar": {"p": 1.05e-4, "v": 5.0e-4, "rho": 2.05e-4},
        "rightStar": {"p": 1.02e-4, "v": 5.8e-4, "rho": 6.2e-3}}
H_EXPANDED = 0.2        # measured largest h 0.279 (0.0014 at the start)
LIST_RATIO = 1.6        # measured 8.15 listed for 6.19 within the support (1.32)
ENERGY_DRIFT = 5.3e-6   # measured dE/E0 4.76e-6
MOMENTUM = 1e-13        # measured |P_x| 1.8e-14 (of a momentum scale M c = 75)


def last_row(path):
    header, last, first = None, None, None
    with open(path) as f:
        for line in f:
            if line.startswith("# Time"):
                header = line[1:].split()
            elif not line.startswith("#") and line.strip():
                last = dict(zip(header, (float(w) for w in line.split())))
                first = first or last
    return first, last


def field_values(path):
    text = open(path).read()
    return [float(w) for w in text[text.index("(") + 1:text.rindex(")")].split()]


def main():
    work = tempfile.mkdtemp(prefix="eraLeftBlast.")
    case = os.path.join(work, "leftBlastFreeEnds")
    failed = False

    def check(ok, text):
        nonlocal failed
        failed |= not ok
        print(f"{'ok  ' if ok else 'FAIL'} {text}")

    try:
        shutil.copytree(os.path.join(HERE, "case"), case)
        env = dict(os.environ, OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
        subprocess.run([os.path.join(BIN, "eraCaseSetup"), "-case", case], check=True, env=env,
                       stdout=subprocess.DEVNULL)
        start = time.time()
        p = subprocess.run([os.path.join(BIN, "sphSolve"), "-case", case], capture_output=True, text=True, env=env)
        print(f"sphSolve: exit {p.returncode}, {time.time() - start:.1f} s")
        check(p.returncode == 0, "sphSolve finished" + ("" if p.returncode == 0 else ":\n" + p.stderr[-2000:]))
        if p.returncode != 0:
            return 1

        for name, limits in STAR.items():
            path = os.path.join(case, "postProcessing", name, "0", "exactError.dat")
            star = re.search(r"p\* (\S+) u\* (\S+)", open(path).readline())
            pStar, uStar = float(star.group(1)), float(star.group(2))
            _, row = last_row(path)
            check(abs(row["Time"] - END) < 1e-12, f"{name}: last sample at t = {row['Time']}")
            scale = {"p": pStar, "v": uStar, "rho": 1}
            for field, limit in limits.items():
                error = row[f"L1({field})"] / scale[field]
                relative = "" if field == "rho" else f" / {'u' if field == 'v' else field}* {scale[field]:.6g}"
                check(error < limit, f"{name}: L1({field}){relative} = {error:.3e} (threshold {limit:.2e}) "
                                     f"over {int(row['count'])} particles")

        hMax = max(field_values(os.path.join(case, f"{END:g}", "particles", "left", "h")))
        check(hMax > H_EXPANDED, f"the free end expanded: largest h {hMax:.3f} (must exceed {H_EXPANDED})")
        summary = re.search(r"Neighbours: mean (\S+) within the support \((\S+) in the list", p.stdout)
        ratio = float(summary.group(2)) / float(summary.group(1))
        check(ratio < LIST_RATIO, f"the list holds {summary.group(2)} neighbours for {summary.group(1)} within the "
                                  f"support: {ratio:.3f} times (threshold {LIST_RATIO})")

        first, last = last_row(os.path.join(case, "postProcessing", "totals", "0", "conservation.dat"))
        check(last["mass"] == first["mass"], f"mass {last['mass']!r} (initially {first['mass']!r}, exact)")
        check(abs(last["dE/E0"]) < ENERGY_DRIFT, f"|dE/E0| = {abs(last['dE/E0']):.2e} (threshold {ENERGY_DRIFT:.1e})")
        check(abs(last["momentum_x"]) < MOMENTUM, f"|P_x| = {abs(last['momentum_x']):.1e} (threshold {MOMENTUM:.0e})")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
