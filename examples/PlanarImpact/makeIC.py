#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Planar impact ICs: two slabs of one material colliding at +-v in 3D, in the
box [0, 3L) x w x w (L = 1 m, w = nt a, periodic across): slab 1 in
[L/2, 3L/2) moves at +v, slab 2 in [3L/2, 5L/2) at -v; they collide at
x = 3L/2.  Their outer faces are free surfaces facing L/2 of empty space on
each side (periodic in x too, but the gap only widens); their rarefactions
reach the plateau only after t ~ L / (c0 + D), beyond the run.  Perfect
cubic lattices of spacing a = L / nx, rho0, u0; the masses are rho0 a^3 / F
(F = 1.0184, the Wendland C2 lattice self-contribution) so that the SPH density
starts at rho0 and P(rho0, u0) = P0 (without it granite starts at +330 MPa).
Usage: makeIC.py --mat 101 --rho0 2680 --u0 0 [--v 500] [--nx 160] [--nt 8]"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import swift_ic  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("--mat", type=int, default=101, help="MaterialID (101 granite, 300 iron)")
ap.add_argument("--rho0", type=float, default=2680.0, help="kg/m^3")
ap.add_argument("--u0", type=float, default=0.0, help="J/kg")
ap.add_argument("--v", type=float, default=500.0, help="impact speed of each slab, m/s")
ap.add_argument("--nx", type=int, default=160, help="particles along x per slab")
ap.add_argument("--nt", type=int, default=8, help="particles across (>= 6)")
ap.add_argument("--out", default="planarImpact.hdf5")
args = ap.parse_args()
L = 1.0
a = L / args.nx
s1 = swift_ic.cubic_lattice(0.5 * L, args.nx, args.nt, a, 3)
s2 = swift_ic.cubic_lattice(1.5 * L, args.nx, args.nt, a, 3)
pos = np.vstack([s1, s2])
vel = np.zeros_like(pos)
vel[: len(s1), 0] = args.v
vel[len(s1):, 0] = -args.v
m = args.rho0 * a ** 3 / swift_ic.lattice_density_factor(3)
swift_ic.write_ics(args.out, pos, vel, m, swift_ic.ETA * a, args.u0, args.mat,
                   [3 * L, args.nt * a, args.nt * a], 3, periodic=True)
print("makeIC.py: wrote %s: %d particles of material %d, 2 x %d x %d x %d, +-%g m/s"
      % (args.out, len(pos), args.mat, args.nx, args.nt, args.nt, args.v))
