#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Sod shock tube ICs in 3D: cubic lattices in the periodic box [0, 2] x Ly x Ly,
left spacing a = 1/nx (rho = 1), right spacing 2a (rho = 0.125), equal masses,
interface at x = 1 and its mirror at x = 0/2; Ly = nt a.  The set-up of SWIFT's
reference runs (N = 24,624 at nx = 38, nt = 24).  h and the mass correction
use SPH:resolution_eta of the parameter file (--params).
Usage: makeIC.py [--nx 38] [--nt 24] [--params sodShock.yml] [--out sodShock.hdf5]"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import sod  # noqa: E402
import swift_ic  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("--nx", type=int, default=38, help="left cells along x (even)")
ap.add_argument("--nt", type=int, default=24, help="left cells across (even, >= 12)")
ap.add_argument("--params", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                 "sodShock.yml"),
                help="parameter file whose SPH:resolution_eta the ICs are made for")
ap.add_argument("--out", default="sodShock.hdf5")
ap.add_argument("--jitter", type=float, default=None,
                help="lattice displacement amplitude / a (default 0: perfect lattices; "
                     "0.3: +-0.15 a)")
ap.add_argument("--no-mass-correction", action="store_true",
                help="m = rho a^3 (SPH densities start 0.4 %% high at eta 1.487)")
args = ap.parse_args()
n = sod.make_ic(args.out, args.nx, args.nt, 3, jitter=args.jitter,
                mass_correction=not args.no_mass_correction,
                eta=swift_ic.resolution_eta(args.params))
print("makeIC.py: wrote %s: %d particles (%d x %d x %d left, %d x %d x %d right)"
      % (args.out, n, args.nx, args.nt, args.nt, args.nx // 2, args.nt // 2, args.nt // 2))
