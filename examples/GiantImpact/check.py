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
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import read, target_count  # noqa: E402


def statistics_columns(path):
    """Columns of a statistics file by their header names, eoskit's or SWIFT's
    (which numbers them differently): '# (k) Name'."""
    want = {"kinetic": "total kinetic energy", "internal": "total internal (thermal) energy",
            "potential": "total potential energy", "centre": "centre of mass",
            "momentum": "momentum", "angular": "angular momentum"}
    col = {}
    for line in open(path):
        m = re.match(r"#\s*\((\d+)\)\s*(.*)", line)
        if not m:
            continue
        k, name = int(m.group(1)), m.group(2).lower().replace("comoving ", "")
        for key, text in want.items():
            first = "x coordinate" in name or key in ("kinetic", "internal", "potential")
            if key not in col and name.startswith(text) and first:
                col[key] = k
    missing = [k for k in want if k not in col]
    if missing:
        sys.exit("check.py: %s: no column for %s in its header" % (path, ", ".join(missing)))
    return col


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
    col = statistics_columns(a.statistics)
    E = s[:, col["kinetic"]] + s[:, col["internal"]] + s[:, col["potential"]]
    e = np.abs(E - E[0]) / abs(E[0])
    # About the centre of mass (the file's L is about the origin, a box corner
    # ~100 radii away, where any drift of the momentum dominates L).
    L = s[:, col["angular"]:col["angular"] + 3] - np.cross(
        s[:, col["centre"]:col["centre"] + 3], s[:, col["momentum"]:col["momentum"] + 3])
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
