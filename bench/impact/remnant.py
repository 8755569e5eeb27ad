#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The largest gravitationally bound remnant of a giant-impact snapshot.

    remnant.py SNAPSHOT.hdf5 [...]      (SWIFT's or eoskit's snapshot layout)

Prints, per snapshot: time, bound mass (Earth masses), its share of the total
mass, and the mass fraction of every MaterialID in the remnant.

Method (the same for every code, so runs compare on one definition): start
from the particle of lowest specific potential (SWIFT's and eoskit's
`Potentials`; the densest particle without them) and the particles within
R_START of it; then repeat until the set no longer changes: M, x_cm, v_cm of
the set; particle i is bound when 1/2 |v_i - v_cm|^2 < G M / |x_i - x_cm|
(point-mass potential of the remnant, e.g. Marcus et al. 2009).  Units come
from the file's /Units group (cgs factors), so internal units of any choice
compare.
"""
import argparse
import sys

import h5py
import numpy as np

G_SI = 6.67430e-11      # CODATA 2018
M_EARTH = 5.9724e24     # kg
R_EARTH = 6.371e6       # m


def unit(f, name):
    """One base unit of the snapshot in SI, from SWIFT's cgs attributes."""
    cgs = float(np.ravel(f["Units"].attrs[name])[0])
    return {"Unit mass in cgs (U_M)": 1e-3,
            "Unit length in cgs (U_L)": 1e-2,
            "Unit time in cgs (U_t)": 1.0}[name] * cgs


def read(path):
    with h5py.File(path, "r") as f:
        if "PartType0" not in f:
            sys.exit(f"remnant.py: {path}: no PartType0 group (not a snapshot)")
        p = f["PartType0"]
        for key in ("Coordinates", "Velocities", "Masses", "MaterialIDs"):
            if key not in p:
                sys.exit(f"remnant.py: {path}: PartType0/{key} is missing")
        m_u = unit(f, "Unit mass in cgs (U_M)")
        l_u = unit(f, "Unit length in cgs (U_L)")
        t_u = unit(f, "Unit time in cgs (U_t)")
        snap = {
            "x": p["Coordinates"][...].astype(np.float64) * l_u,
            "v": p["Velocities"][...].astype(np.float64) * (l_u / t_u),
            "m": p["Masses"][...].astype(np.float64) * m_u,
            "mat": p["MaterialIDs"][...].astype(np.int64),
            "time": float(np.ravel(f["Header"].attrs["Time"])[0]) * t_u,
        }
        if "Potentials" in p:
            snap["phi"] = p["Potentials"][...].astype(np.float64)
        else:  # snapshots name it Densities, ICs Density
            name = "Densities" if "Densities" in p else "Density"
            if name not in p:
                sys.exit(f"remnant.py: {path}: neither PartType0/Potentials nor Densities")
            snap["rho"] = p[name][...].astype(np.float64)
    return snap


def bound_remnant(s, r_start=0.5 * R_EARTH, max_iter=200):
    """Indices of the largest bound remnant (the iteration in the docstring)."""
    x, v, m = s["x"], s["v"], s["m"]
    seed = int(np.argmin(s["phi"])) if "phi" in s else int(np.argmax(s["rho"]))
    members = np.linalg.norm(x - x[seed], axis=1) < r_start
    for _ in range(max_iter):
        mass = m[members].sum()
        x_cm = (m[members, None] * x[members]).sum(axis=0) / mass
        v_cm = (m[members, None] * v[members]).sum(axis=0) / mass
        r = np.maximum(np.linalg.norm(x - x_cm, axis=1), 1.0)
        kinetic = 0.5 * np.sum((v - v_cm) ** 2, axis=1)
        new = kinetic < G_SI * mass / r
        if np.array_equal(new, members):
            return members
        members = new
        if not members.any():
            return members
    sys.exit(f"remnant.py: the bound set did not converge in {max_iter} iterations")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("snapshots", nargs="+")
    args = ap.parse_args()
    print(f"{'snapshot':40s} {'t [s]':>9s} {'M_bound [M_E]':>13s} {'share':>7s}  material fractions")
    for path in args.snapshots:
        s = read(path)
        b = bound_remnant(s)
        mb = s["m"][b].sum()
        fr = "  ".join(f"{mat}: {s['m'][b & (s['mat'] == mat)].sum() / mb:.4f}"
                       for mat in np.unique(s["mat"])) if mb > 0 else "-"
        print(f"{path[-40:]:40s} {s['time']:9.1f} {mb / M_EARTH:13.5f} "
              f"{mb / s['m'].sum():7.4f}  {fr}")


if __name__ == "__main__":
    main()
