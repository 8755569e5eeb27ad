#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Square test check: pressure equilibrium, the pressure blip and the drift of
the square.

P0 is the median pressure of the t = 0 snapshot (_0000, the ICs' SPH state).
The two components are the square (IDs >= 1000000) and the medium around it;
a component's bulk is its particles with no particle of the other component
within their kernel support at t = 0 (as tools/stability.py), the rest is the
interface.  Prints, at the end:
  per component: the median |P - P0| / P0 over its bulk (pressure error) and
    the fraction of its particles at P <= 1e-3 P0 (the tension floor: a
    solid in tension gets P = 0);
  max |P - P0| / P0 at t = 0 and at the end, and its 99th percentile;
  the largest displacement of a square particle and the largest shift of the
    square's bounding-box edges, in lattice spacings a.
Exits 1 if a figure exceeds its threshold: --max-pressure-error (each
component's bulk), --max-floor (each component), --max-blip, --max-drift.
Usage: check.py SNAPSHOT [--max-pressure-error X] [--max-floor F]
       [--max-blip X] [--max-drift A] [--plot PNG]"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import stability  # noqa: E402
import swift_ic  # noqa: E402

FLOOR = 1e-3  # P <= FLOOR * P0: at the tension floor

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("snapshot")
ap.add_argument("--max-pressure-error", type=float, default=None,
                help="largest median |P - P0| / P0 of a component's bulk")
ap.add_argument("--max-floor", type=float, default=None,
                help="largest fraction of a component's particles at P <= 1e-3 P0")
ap.add_argument("--max-blip", type=float, default=None)
ap.add_argument("--max-drift", type=float, default=None)
ap.add_argument("--plot")
args = ap.parse_args()
end = swift_ic.read_snapshot(args.snapshot)
start = swift_ic.read_snapshot(args.snapshot[: args.snapshot.rfind("_")] + "_0000.hdf5")
o0, o1 = np.argsort(start["ParticleIDs"]), np.argsort(end["ParticleIDs"])
x0, x1 = start["Coordinates"][o0], end["Coordinates"][o1]
P_start, P_end = start["Pressures"][o0], end["Pressures"][o1]
sq = start["ParticleIDs"][o0] >= 1000000
a = float(np.prod(start["box"][:3]) / len(x0)) ** (1.0 / 3.0)  # one lattice: its spacing
P0 = float(np.median(P_start))
H = start["SmoothingLengths"][o0] * swift_ic.WENDLAND_GAMMA[3]
iface = stability.interface_mask(x0, sq.astype(int), H, start["box"][:3], True)
blip0 = float(np.max(np.abs(P_start - P0)) / P0)
blip = float(np.max(np.abs(P_end - P0)) / P0)
p99 = float(np.percentile(np.abs(P_end - P0) / P0, 99))
dx = x1 - x0
dx -= end["box"] * np.round(dx / end["box"])  # periodic
disp = float(np.max(np.linalg.norm(dx[sq][:, :2], axis=1)) / a)
edges0 = np.array([x0[sq, 0].min(), x0[sq, 0].max(), x0[sq, 1].min(), x0[sq, 1].max()])
edges1 = np.array([x1[sq, 0].min(), x1[sq, 0].max(), x1[sq, 1].min(), x1[sq, 1].max()])
shift = float(np.max(np.abs(edges1 - edges0)) / a)
mats = sorted(set(int(m) for m in start["MaterialIDs"]))
ok = True
print("SquareTest (MaterialIDs %s), N = %d, t = %.4g: P0 = %.6g; max|P-P0|/P0 = %.3g at "
      "t = 0, %.3g at the end (99th percentile %.3g); square: max displacement %.3g a, "
      "edge shift %.3g a" % (mats, len(x0), end["time"], P0, blip0, blip, p99, disp, shift))
for name, comp in (("square", sq), ("medium", ~sq)):
    bulk = comp & ~iface
    err = float(np.median(np.abs(P_end[bulk] - P0)) / P0)
    floor = float(np.mean(P_end[comp] <= FLOOR * P0))
    mat = int(np.median(start["MaterialIDs"][o0][comp]))
    print("SquareTest pressure, %s (material %d): bulk median |P-P0|/P0 = %.3g (%d particles), "
          "mean P/P0 = %.3g; at P <= %g P0: %.3g of %d" % (
              name, mat, err, bulk.sum(), float(np.mean(P_end[comp]) / P0), FLOOR, floor,
              comp.sum()))
    if args.max_pressure_error is not None and not err <= args.max_pressure_error:
        print("FAILED: %s: bulk pressure error %.3g > %.3g" % (name, err, args.max_pressure_error))
        ok = False
    if args.max_floor is not None and not floor <= args.max_floor:
        print("FAILED: %s: %.3g of the particles at the tension floor > %.3g"
              % (name, floor, args.max_floor))
        ok = False
if args.max_blip is not None and not blip <= args.max_blip:
    print("FAILED: pressure blip %.3g > %.3g" % (blip, args.max_blip)); ok = False
if args.max_drift is not None and not shift <= args.max_drift:
    print("FAILED: edge shift %.3g a > %.3g a" % (shift, args.max_drift)); ok = False
if args.plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import SymLogNorm
    # Colour: (P - P0) / P0 on a symmetric log scale, linear within +-1 %, up
    # to the largest value of both times, so that both the interface outliers
    # and the percent-level bulk noise show.
    lim = max(blip0, blip, 2e-2)
    norm = SymLogNorm(linthresh=1e-2, linscale=0.5, vmin=-lim, vmax=lim, base=10)
    fig = plt.figure(figsize=(11, 9.5))
    gs = fig.add_gridspec(2, 2, height_ratios=[1.25, 1], hspace=0.3)
    square = np.array([[0.25, 0.25], [0.75, 0.25], [0.75, 0.75], [0.25, 0.75], [0.25, 0.25]])
    maps = []
    for k, (P, xs, ttl) in enumerate(((P_start, x0, "t = 0 s"),
                                      (P_end, x1, "t = %.3g s" % end["time"]))):
        ax = fig.add_subplot(gs[0, k])
        sel = x0[:, 2] < a  # one layer
        sc = ax.scatter(xs[sel, 0], xs[sel, 1], c=(P[sel] - P0) / P0, s=5, cmap="RdBu_r",
                        norm=norm)
        ax.plot(square[:, 0], square[:, 1], "k--", lw=0.8, label="square at t = 0 (exact: static)")
        ax.set_aspect("equal")
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title("%s: (P - P0) / P0, one layer in z" % ttl, fontsize=9)
        maps.append(ax)
    maps[1].legend(loc="lower right", fontsize=7)
    cb = fig.colorbar(sc, ax=maps, shrink=0.85, extend="both")
    cb.set_label("(P - P0) / P0   (P0 = %.4g Pa; linear within $\\pm$0.01)" % P0)
    # The row of particles through the middle of the square, against the
    # exact solution P = P0.
    ax = fig.add_subplot(gs[1, :])
    rows = (np.abs(x0[:, 1] - 0.5) <= 0.5 * a * 1.01) & (x0[:, 2] < a)
    for comp, col, lab in ((~sq, "C0", "medium"), (sq, "C3", "square")):
        s = rows & comp
        ax.plot(x0[s, 0], (P_start[s] - P0) / P0, "o", ms=3, mfc="none", color=col, alpha=0.5,
                label="%s, t = 0 s" % lab)
        ax.plot(x1[s, 0], (P_end[s] - P0) / P0, ".", ms=4, color=col,
                label="%s, t = %.3g s" % (lab, end["time"]))
    ax.axhline(0.0, color="k", lw=1, label="exact: P = P0")
    ax.set_yscale("symlog", linthresh=1e-2, linscale=0.5)
    ax.set_ylim(-lim * 1.5, lim * 1.5)
    ax.set_xlim(0, 1)
    ax.set_xlabel("x (m)  (particles whose y is within a/2 of 0.5 m at t = 0)")
    ax.set_ylabel("(P - P0) / P0  (linear within $\\pm$0.01)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=5, loc="lower center", bbox_to_anchor=(0.5, 1.0))
    fig.suptitle("Square test, MaterialIDs %s, N = %d: max |P - P0|/P0 %.3g at the end, "
                 "edge shift %.2g a (a = %.3g m)" % (mats, len(x0), blip, shift, a), fontsize=10)
    fig.savefig(args.plot, dpi=100, bbox_inches="tight")
    print("  wrote %s" % args.plot)
sys.exit(0 if ok else 1)
