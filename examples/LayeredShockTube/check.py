#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Layered shock tube check: no NaN (every field finite), mass conserved
(sum of masses per material), total energy (kinetic + internal) conserved to
--max-energy (default 1e-2), and pressure continuity across the iron/water
contact at t_end (reported; a threshold only with --max-jump): the mean
pressure of the 3 particle layers on each side of
the contact (by MaterialID, the contact moves), relative to their mean.  --plot PNG draws rho, P, v_x.
Usage: check.py SNAPSHOT [--max-energy X] [--max-jump X] [--plot PNG]"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import swift_ic  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("snapshot")
ap.add_argument("--max-energy", type=float, default=1e-2)
ap.add_argument("--max-jump", type=float, default=None)
ap.add_argument("--plot")
args = ap.parse_args()
end = swift_ic.read_snapshot(args.snapshot)
start = swift_ic.read_snapshot(args.snapshot[: args.snapshot.rfind("_")] + "_0000.hdf5")
ok = True
finite = all(np.all(np.isfinite(end[k])) for k in
             ("Coordinates", "Velocities", "Densities", "InternalEnergies", "Pressures"))
def energy(s):
    return float(np.sum(s["Masses"] * (0.5 * np.sum(s["Velocities"] ** 2, axis=1)
                                        + s["InternalEnergies"])))
dE = abs(energy(end) - energy(start)) / energy(start)
mats = sorted(set(int(m) for m in start["MaterialIDs"]))
dm = max(abs(end["Masses"][end["MaterialIDs"] == k].sum()
             / start["Masses"][start["MaterialIDs"] == k].sum() - 1.0) for k in mats)
x, mat, P = end["Coordinates"][:, 0], end["MaterialIDs"], end["Pressures"]
a = float(np.min(start["SmoothingLengths"]) / swift_ic.ETA)
# The centre contact: the largest x of material mats[0] below 1.5.
lo = (mat == mats[0]) & (x < 1.5)
xc_lo = x[lo].max()
hi = (mat == mats[1]) & (x < 1.5)
xc_hi = x[hi].min()
near_lo = lo & (x > xc_lo - 3 * a)
near_hi = hi & (x < xc_hi + 3 * a)
P_lo, P_hi = float(np.mean(P[near_lo])), float(np.mean(P[near_hi]))
jump = abs(P_lo - P_hi) / (0.5 * (P_lo + P_hi))
print("LayeredShockTube %s, N = %d, t = %.4g: finite %s, |dM/M| = %.2g, |dE/E| = %.3g; "
      "contact at x = %.4f: P(%d) = %.4g Pa, P(%d) = %.4g Pa, jump %.3g"
      % (mats, len(x), end["time"], finite, dm, dE, 0.5 * (xc_lo + xc_hi), mats[0], P_lo,
         mats[1], P_hi, jump))
if not finite:
    print("FAILED: non-finite values"); ok = False
if dm > 1e-12:
    print("FAILED: mass changed"); ok = False
if not dE <= args.max_energy:
    print("FAILED: |dE/E| = %.3g > %.3g" % (dE, args.max_energy)); ok = False
if args.max_jump is not None and not jump <= args.max_jump:
    print("FAILED: pressure jump %.3g > %.3g across the contact" % (jump, args.max_jump))
    ok = False
if args.plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    # No exact solution is drawn: the hot iron unloads into its table's
    # tension region and the contact opens (README); the t = 0 state is shown.
    x0 = start["Coordinates"][:, 0]
    for ax, q, q0, name in ((axes[0], end["Densities"], start["Densities"], r"$\rho$ (kg m$^{-3}$)"),
                            (axes[1], P / 1e9, start["Pressures"] / 1e9, "P (GPa)"),
                            (axes[2], end["Velocities"][:, 0], start["Velocities"][:, 0],
                             r"$v_x$ (m/s)")):
        o = np.argsort(x0)
        ax.plot(x0[o], q0[o], "-", color="0.6", lw=0.8, label="t = 0")
        for k, col in zip(mats, ("C1", "C0")):
            s = mat == k
            ax.plot(x[s], q[s], ".", ms=2, color=col, label="material %d, t = %.3g s" % (k, end["time"]))
        ax.set_ylabel(name)
    axes[1].axvline(0.5 * (xc_lo + xc_hi), color="0.5", lw=0.8)
    axes[0].legend(fontsize=8)
    axes[2].set_xlabel("x (m)")
    axes[0].set_title("Layered shock tube at t = %.3g s: P jump at contact %.3g, |dE/E| = %.2g"
                      % (end["time"], jump, dE), fontsize=9)
    fig.tight_layout()
    fig.savefig(args.plot, dpi=100)
    print("  wrote %s" % args.plot)
sys.exit(0 if ok else 1)
