#!/usr/bin/python3
"""Snapshots of the run (the paper's Fig. 2): every set's particles coloured by |v| at 10, 20,
30, 40 and 50 us, one PNG made headless (etc/python/eraStudy.py).

    plotSnapshots.py CASE PNG
"""
import sys

from eraStudy import snapshots

snapshots(sys.argv[1], [10e-6, 20e-6, 30e-6, 40e-6, 50e-6], sys.argv[2], "era/jetERA: |v| of every particle")
print(f"wrote {sys.argv[2]}")
