#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Plots a Sod 3D snapshot against the exact solution.
Usage: plotSolution.py [SNAPSHOT] [PNG]"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import sod  # noqa: E402
import swift_ic  # noqa: E402

snap_path = sys.argv[1] if len(sys.argv) > 1 else "sodShock_0001.hdf5"
png = sys.argv[2] if len(sys.argv) > 2 else "SodShock.png"
snap = swift_ic.read_snapshot(snap_path)
sod.plot(snap, png, "Sod shock 3D, N = %d, t = %.3g s" % (len(snap["Masses"]), snap["time"]))
print("plotSolution.py: wrote %s" % png)
