#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Sod shock tube ICs in 1D: lattices in the periodic box [0, 2], left spacing
a = 1/nx (rho = 1), right spacing 8a (rho = 0.125), equal masses, interface at
x = 1 and its mirror at x = 0/2.  Usage: makeIC.py [--nx 800] [--out sodShock.hdf5]"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import sod  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("--nx", type=int, default=800, help="left particles (a multiple of 8)")
ap.add_argument("--out", default="sodShock.hdf5")
ap.add_argument("--no-mass-correction", action="store_true",
                help="m = rho a (SPH densities start ~1.7 %% high)")
args = ap.parse_args()
n = sod.make_ic(args.out, args.nx, 0, 1, mass_correction=not args.no_mass_correction)
print("makeIC.py: wrote %s: %d particles (%d left, %d right)"
      % (args.out, n, args.nx, args.nx // 8))
