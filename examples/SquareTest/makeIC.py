#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Square test ICs (quasi-2D, in 3D): a dense square [1/4, 3/4]^2 inside a
lighter medium in the box [0,1) x [0,1) x nz a, periodic, at rest and at one
pressure P0.  One cubic lattice of spacing a = 1/n for both (so the particle
masses jump by the density ratio); masses rho a^3 / F (F = 1.0184, the lattice
self-contribution) so that SPH densities start at the nominal ones.
  --case ideal:      ideal gas (MaterialID 0), rho 4 inside 1, P0 = 2.5
  --case planetary:  Tillotson granite (101) at 2680 inside Tillotson water
                     (102) at 998; water u = 1e5 J/kg, granite u solved with
                     eoskit eval so that P_granite = P_water (= P0)
Square particles have IDs >= 1000000 (the check uses them).
Usage: makeIC.py --case ideal|planetary [--n 48] [--nz 6] [--out square.hdf5]"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import eoskit_eval  # noqa: E402
import swift_ic  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("--case", choices=["ideal", "planetary"], required=True)
ap.add_argument("--n", type=int, default=48, help="particles along x and y (multiple of 4)")
ap.add_argument("--nz", type=int, default=6, help="layers in z (>= 6)")
ap.add_argument("--out", default="square.hdf5")
args = ap.parse_args()
n = args.n
a = 1.0 / n
pos = swift_ic.cubic_lattice(0.0, n, n, a, 3)  # n x n x n ...
pos = pos[pos[:, 2] < args.nz * a]            # ... cut to nz layers
inside = ((pos[:, 0] > 0.25) & (pos[:, 0] < 0.75) & (pos[:, 1] > 0.25) & (pos[:, 1] < 0.75))
if args.case == "ideal":
    g = 5.0 / 3.0
    rho_in, rho_out, P0 = 4.0, 1.0, 2.5
    u_in, u_out = P0 / ((g - 1) * rho_in), P0 / ((g - 1) * rho_out)
    mat_in = mat_out = 0
else:
    rho_in, rho_out, mat_in, mat_out = 2680.0, 998.0, 101, 102
    u_out = 1e5
    P0 = float(eoskit_eval.pressure(mat_out, rho_out, u_out)[0])
    u_in = eoskit_eval.bracket_root(lambda u: eoskit_eval.pressure(mat_in, rho_in, u) - P0,
                                    0.0, 1e6, n=100, rounds=4)
    P_in = float(eoskit_eval.pressure(mat_in, rho_in, u_in)[0])
    print("makeIC.py: P_water(998, %.6g) = %.6g Pa; granite u = %.6g J/kg gives %.6g Pa"
          % (u_out, P0, u_in, P_in))
F = swift_ic.lattice_density_factor(3)
m = np.where(inside, rho_in, rho_out) * a ** 3 / F
u = np.where(inside, u_in, u_out)
mat = np.where(inside, mat_in, mat_out)
ids = np.arange(1, len(pos) + 1, dtype=np.int64)
ids[inside] += 1000000
swift_ic.write_ics(args.out, pos, np.zeros_like(pos), m, swift_ic.ETA * a, u, mat,
                   [1.0, 1.0, args.nz * a], 3, periodic=True, ids=ids)
print("makeIC.py: wrote %s: %d particles (%d in the square), P0 = %.6g"
      % (args.out, len(pos), inside.sum(), P0))
