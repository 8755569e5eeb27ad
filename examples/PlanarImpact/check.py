#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Planar impact check: the Rankine-Hugoniot state from the SAME EoS (eoskit
eval) against the plateau of the snapshot.

The plateau: particles between 0.3 D t and 0.8 D t from the contact
(x = half the box), D = Us - up the lab-frame shock speed from the RH
solution, i.e. away from the wall-heating layer at the contact and from the
smeared shock front.  Prints the mean plateau density and pressure, their
relative errors, and exits 1 if the density or pressure error exceeds
--max-error (default 0.05).  With --plot PNG also draws the profiles.
Usage: check.py SNAPSHOT [--tables DIR] [--max-error 0.05] [--plot PNG]"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import hugoniot  # noqa: E402
import swift_ic  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("snapshot")
ap.add_argument("--ics", help="the ICs (rho0, u0, v from them; default: the snapshot's "
                "t = 0 sibling _0000.hdf5)")
ap.add_argument("--rho0", type=float, help="upstream density (default: from the ICs' "
                "masses and spacing, i.e. the nominal density)")
ap.add_argument("--tables")
ap.add_argument("--max-error", type=float, default=0.05)
ap.add_argument("--plot")
args = ap.parse_args()

snap = swift_ic.read_snapshot(args.snapshot)
ics_path = args.ics or args.snapshot[: args.snapshot.rfind("_")] + "_0000.hdf5"
ics = swift_ic.read_snapshot(ics_path)
mat = int(ics["MaterialIDs"][0])
u0 = float(np.median(ics["InternalEnergies"]))
v = float(np.max(ics["Velocities"][:, 0]))
xc = 0.5 * snap["box"][0]  # the contact
if args.rho0:
    rho0 = args.rho0
else:  # the SPH density of the ICs' bulk (snapshot 0 holds it)
    rho0 = float(np.median(ics["Densities"]))
rh = hugoniot.shocked_state(mat, rho0, u0, v, tables=args.tables)
t = snap["time"]
x = snap["Coordinates"][:, 0]
d = np.abs(x - xc)  # distance to the contact
sel = (d > 0.3 * rh["D"] * t) & (d < 0.8 * rh["D"] * t)
rho_p = float(np.mean(snap["Densities"][sel]))
P_p = float(np.mean(snap["Pressures"][sel]))
e_rho = rho_p / rh["rho1"] - 1.0
e_P = P_p / rh["P1"] - 1.0
print("PlanarImpact material %d, +-%g m/s, N = %d, t = %.4g s: rho0 = %.6g, u0 = %.6g, "
      "P0 = %.4g Pa" % (mat, v, len(x), t, rho0, u0, rh["P0"]))
print("  Rankine-Hugoniot (eoskit eval): rho1 = %.6g kg/m^3, P1 = %.6g Pa, u1 = %.6g J/kg, "
      "Us = %.6g m/s" % (rh["rho1"], rh["P1"], rh["u1"], rh["Us"]))
print("  plateau (%d particles, %.2f-%.2f mm from the contact): rho = %.6g (%+.2f %%), "
      "P = %.6g (%+.2f %%)" % (sel.sum(), 1e3 * 0.3 * rh["D"] * t, 1e3 * 0.8 * rh["D"] * t,
                              rho_p, 100 * e_rho, P_p, 100 * e_P))
ok = abs(e_rho) <= args.max_error and abs(e_P) <= args.max_error and sel.sum() > 0

if args.plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for ax, q, ref, name in ((axes[0], snap["Densities"], rh["rho1"], r"density (kg m$^{-3}$)"),
                             (axes[1], snap["Pressures"] / 1e9, rh["P1"] / 1e9,
                              "pressure (GPa)")):
        ax.plot(x, q, ".", ms=1.5, alpha=0.5, label="eoskit sph")
        ax.axhline(ref, color="C3", lw=1, label="Rankine-Hugoniot (same EoS)")
        for s in (-1, 1):
            ax.axvspan(xc + s * 0.3 * rh["D"] * t, xc + s * 0.8 * rh["D"] * t,
                       color="0.9", zorder=-1)
        ax.set_ylabel(name)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[1].set_xlabel("x (m)")
    axes[0].set_title("Planar impact, material %d at $\\pm$%g m/s, t = %.3g s: plateau "
                      "%+.2f %% in rho, %+.2f %% in P (shaded: plateau region)"
                      % (mat, v, t, 100 * e_rho, 100 * e_P), fontsize=9)
    fig.tight_layout()
    fig.savefig(args.plot, dpi=110)
    print("  wrote %s" % args.plot)
if not ok:
    print("FAILED: |error| > %g" % args.max_error)
sys.exit(0 if ok else 1)
