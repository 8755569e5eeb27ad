#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Layered shock tube ICs (3D, thin periodic tube [0, 2) x w x w, w = 6 a):
hot SESAME iron (300, rho 7850, u 3e5 J/kg, P ~ 4.8 GPa) in [0, 1) against
cold SESAME water (302, rho 1000, u 1e5 J/kg, P ~ 0) in [1, 2): one lattice
of spacing a = 1/n, masses rho a^3 / F.  Contacts at x = 1 and x = 0 = 2
(periodic mirror).  Usage: makeIC.py [--n 64] [--out layered.hdf5]"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import swift_ic  # noqa: E402

LAYERS = [  # x0, x1, MaterialID, rho (kg/m^3), u (J/kg)
    (0.0, 1.0, 300, 7850.0, 3e5),
    (1.0, 2.0, 302, 1000.0, 1e5),
]
ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("--n", type=int, default=64, help="particles per metre along x")
ap.add_argument("--nt", type=int, default=6)
ap.add_argument("--out", default="layered.hdf5")
args = ap.parse_args()
a = 1.0 / args.n
F = swift_ic.lattice_density_factor(3)
parts = []
for x0, x1, mat, rho, u in LAYERS:
    p = swift_ic.cubic_lattice(x0, int(round((x1 - x0) / a)), args.nt, a, 3)
    parts.append((p, np.full(len(p), rho * a ** 3 / F), np.full(len(p), u),
                  np.full(len(p), mat)))
pos = np.vstack([q[0] for q in parts])
m, u, mat = (np.concatenate([q[k] for q in parts]) for k in (1, 2, 3))
swift_ic.write_ics(args.out, pos, np.zeros_like(pos), m, swift_ic.ETA * a, u, mat,
                   [2.0, args.nt * a, args.nt * a], 3, periodic=True)
print("makeIC.py: wrote %s: %d particles, materials %s"
      % (args.out, len(pos), [l[2] for l in LAYERS]))
