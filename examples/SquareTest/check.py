#!/usr/bin/python3
"""Square test check: the pressure blip and the drift of the square.

P0 is the median pressure of the t = 0 snapshot (_0000, the ICs' SPH state).
Prints max |P - P0| / P0 at t = 0 and at the end, the 99th percentile at the
end, the largest displacement of a square particle (IDs >= 1000000) and the
largest shift of the square's bounding box edges, both in lattice spacings a.
Exits 1 if the final blip exceeds --max-blip or the edge shift --max-drift.
Usage: check.py SNAPSHOT [--max-blip X] [--max-drift A] [--plot PNG]"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import swift_ic  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("snapshot")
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
a = float(np.min(start["SmoothingLengths"]) / swift_ic.ETA)
P0 = float(np.median(P_start))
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
print("SquareTest (MaterialIDs %s), N = %d, t = %.4g: P0 = %.6g; max|P-P0|/P0 = %.3g at "
      "t = 0, %.3g at the end (99th percentile %.3g); square: max displacement %.3g a, "
      "edge shift %.3g a" % (mats, len(x0), end["time"], P0, blip0, blip, p99, disp, shift))
ok = True
if args.max_blip is not None and not blip <= args.max_blip:
    print("FAILED: pressure blip %.3g > %.3g" % (blip, args.max_blip)); ok = False
if args.max_drift is not None and not shift <= args.max_drift:
    print("FAILED: edge shift %.3g a > %.3g a" % (shift, args.max_drift)); ok = False
if args.plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    lay = x1[:, 2] < a  # one layer
    fig, axes = plt.subplots(1, 2, figsize=(11, 5))
    for ax, P, xs, ttl in ((axes[0], P_start, x0, "t = 0"), (axes[1], P_end, x1,
                                                             "t = %.3g" % end["time"])):
        sel = xs[:, 2] < a
        sc = ax.scatter(xs[sel, 0], xs[sel, 1], c=(P[sel] - P0) / P0, s=8, cmap="RdBu_r",
                        vmin=-max(blip, 1e-3), vmax=max(blip, 1e-3))
        ax.plot(xs[sel & sq, 0], xs[sel & sq, 1], "k.", ms=1)
        ax.set_aspect("equal")
        ax.set_title("%s: (P - P0)/P0 (dots: square)" % ttl, fontsize=9)
    fig.colorbar(sc, ax=axes, shrink=0.8)
    fig.suptitle("Square test, MaterialIDs %s: blip %.3g, edge shift %.2g a" % (mats, blip, shift))
    fig.savefig(args.plot, dpi=100)
    print("  wrote %s" % args.plot)
sys.exit(0 if ok else 1)
