#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Checks a giant-impact run of eoskit sph.
    check.py --ic IC.hdf5 --statistics statistics.txt [--max-energy E]
             [--max-angular-momentum L] SNAPSHOT...
From the statistics file (SWIFT's columns, doc/gravity.md): the largest
|E_tot - E_tot(0)| / |E_tot(0)| (kinetic + internal + potential) and
|L - L(0)| / |L(0)| over the run (L about the centre of mass).  From the snapshots: every position
finite, and the distance d between the centres of mass of the target and
the impactor against R_t + R_i (each body's radius in the ICs): it must
fall below R_t + R_i (the bodies collide).  Prints one line of figures;
exits 1 when a check fails."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import read, target_count  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ic", required=True)
    ap.add_argument("--statistics", required=True)
    ap.add_argument("--max-energy", type=float, default=1e-2)
    ap.add_argument("--max-angular-momentum", type=float, default=1e-2)
    ap.add_argument("snapshots", nargs="+")
    a = ap.parse_args()
    bad = []
    s = np.loadtxt(a.statistics, comments="#", ndmin=2)
    e = np.abs(s[:, 6] - s[0, 6]) / abs(s[0, 6])
    # About the centre of mass (the file's L is about the origin, a box corner
    # ~100 radii away, where any drift of the momentum dominates L).
    L = s[:, 13:16] - np.cross(s[:, 7:10], s[:, 10:13])
    dl = np.linalg.norm(L - L[0], axis=1) / np.linalg.norm(L[0])
    if e.max() > a.max_energy:
        bad.append("|dE/E| = %.3g > %g" % (e.max(), a.max_energy))
    if dl.max() > a.max_angular_momentum:
        bad.append("|dL/L| = %.3g > %g" % (dl.max(), a.max_angular_momentum))

    n_t = target_count(a.ic)
    x, ids, _, m, _ = read(a.ic)
    radii = []
    for body in (ids <= n_t, ids > n_t):
        c = (x[body] * m[body, None]).sum(0) / m[body].sum()
        radii.append(np.linalg.norm(x[body] - c, axis=1).max())
    r_contact = sum(radii)
    d = []
    for path in a.snapshots:
        x, ids, _, m, t = read(path)
        if not np.all(np.isfinite(x)):
            bad.append("%s: non-finite positions" % path)
            continue
        c = [(x[b] * m[b, None]).sum(0) / m[b].sum() for b in (ids <= n_t, ids > n_t)]
        d.append((t, np.linalg.norm(c[1] - c[0]) / r_contact))
    d = np.array(d)
    k = int(np.argmin(d[:, 1]))
    if d[k, 1] >= 1.:
        bad.append("the bodies never touch: min d / (R_t + R_i) = %.3g" % d[k, 1])
    print("GiantImpact: %d particles, %d snapshots to t = %.6g s: max |dE/E| = %.3g, "
          "max |dL/L| = %.3g over %d statistics lines; centres' distance / (R_t + R_i) "
          "= %.3g at t = 0, %.3g at t = %.6g s (R_t = %.4g km, R_i = %.4g km)"
          % (len(ids), len(d), d[-1, 0], e.max(), dl.max(), len(s), d[0, 1], d[k, 1],
             d[k, 0], radii[0] / 1e3, radii[1] / 1e3))
    for b in bad:
        print("FAILED: %s" % b)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
