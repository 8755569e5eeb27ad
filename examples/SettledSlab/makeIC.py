#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Settled slab ICs: material layers stacked along x in pressure equilibrium,
3D, periodic in every direction (box [0, 1) x nt a x nt a, a = 1 / nx, one
cubic lattice; periodic in x too, so the last layer touches the first).
Each layer MAT:RHO:FRACTION fills FRACTION of the box length at density RHO
(kg/m^3); its u is solved with eoskit eval so that P(RHO, u) = P0.  Masses
rho a^3 / F (F = 1.0184, the Wendland C2 lattice self-contribution), so the
SPH densities start at the nominal ones away from the interfaces.  Layer k
has IDs k * 1000000 + 1, ... (../tools/stability.py groups by them).
  --from SNAP: the settling step instead: new ICs from a snapshot with the
  velocities set to zero (positions, h, u, masses, IDs kept), so that each
  settling round removes the kinetic energy the interfaces produced.
Usage: makeIC.py [--layers 100:7800:0.5,101:2680:0.5] [--P0 1e8] [--nx 64]
                 [--nt 8] [--tables DIR] [--out slab.hdf5]
       makeIC.py --from slab_settle_0001.hdf5 --out slab_settled.hdf5"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import eoskit_eval  # noqa: E402
import swift_ic  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__,
                             formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--layers", default="100:7800:0.5,101:2680:0.5",
                help="MAT:RHO:FRACTION,... along x (default: Tillotson granite on iron)")
ap.add_argument("--P0", type=float, default=1e8, help="the common pressure, Pa")
ap.add_argument("--nx", type=int, default=64, help="particles along x")
ap.add_argument("--nt", type=int, default=8, help="particles across (>= 6)")
ap.add_argument("--tables")
ap.add_argument("--from", dest="snapshot", help="settling: restart this snapshot at rest")
ap.add_argument("--out", default="slab.hdf5")
args = ap.parse_args()

if args.snapshot:
    s = swift_ic.read_snapshot(args.snapshot)
    swift_ic.write_ics(args.out, s["Coordinates"], np.zeros_like(s["Coordinates"]),
                       s["Masses"], s["SmoothingLengths"], s["InternalEnergies"],
                       s["MaterialIDs"], s["box"], s["dim"], periodic=True,
                       ids=s["ParticleIDs"])
    v = np.sqrt(np.sum(s["Velocities"] ** 2, axis=1))
    print("makeIC.py: wrote %s from %s (t = %.4g): %d particles at rest (max|v| was %.4g, "
          "kinetic energy removed %.4g J)" % (args.out, args.snapshot, s["time"], len(v),
                                              v.max(), 0.5 * np.sum(s["Masses"] * v * v)))
    sys.exit(0)

layers = []
for spec in args.layers.split(","):
    mat, rho, frac = spec.split(":")
    layers.append((int(mat), float(rho), float(frac)))
nx, nt = args.nx, args.nt
a = 1.0 / nx
if abs(sum(f for _, _, f in layers) - 1.0) > 1e-9:
    sys.exit("makeIC.py: the layer fractions must add up to 1")
pos, m, u, mat, ids = [], [], [], [], []
F = swift_ic.lattice_density_factor(3)
i0 = 0
for k, (mid, rho, frac) in enumerate(layers):
    n = int(round(frac * nx))
    if abs(n - frac * nx) > 1e-6 or n < 2:
        sys.exit("makeIC.py: layer %d: fraction %g x nx %d is not a whole number >= 2"
                 % (k, frac, nx))
    # u such that P(rho, u) = P0: the first root from u = 0 (one eoskit eval per round).
    uk = eoskit_eval.bracket_root(
        lambda x: eoskit_eval.pressure(mid, rho, x, tables=args.tables) - args.P0,
        0.0, 1e7, n=200, rounds=5)
    Pk, ck = [float(q[0]) for q in eoskit_eval.evaluate(mid, rho, uk, tables=args.tables)[:2]]
    print("makeIC.py: layer %d: material %d, rho %.6g, x in [%.4g, %.4g): u = %.6g J/kg, "
          "P = %.6g Pa, c_s = %.5g m/s" % (k, mid, rho, i0 * a, (i0 + n) * a, uk, Pk, ck))
    p = swift_ic.cubic_lattice(i0 * a, n, nt, a, 3)
    pos.append(p)
    m.append(np.full(len(p), rho * a ** 3 / F))
    u.append(np.full(len(p), uk))
    mat.append(np.full(len(p), mid))
    ids.append(k * 1000000 + 1 + np.arange(len(p), dtype=np.int64))
    i0 += n
pos = np.vstack(pos)
swift_ic.write_ics(args.out, pos, np.zeros_like(pos), np.concatenate(m), swift_ic.ETA * a,
                   np.concatenate(u), np.concatenate(mat), [1.0, nt * a, nt * a], 3,
                   periodic=True, ids=np.concatenate(ids))
print("makeIC.py: wrote %s: %d particles in %d layers (%d x %d x %d), P0 = %.6g Pa"
      % (args.out, len(pos), len(layers), nx, nt, nt, args.P0))
