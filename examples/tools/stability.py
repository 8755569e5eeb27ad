#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Hydro stability of a static scene: a time series over its snapshots.

For scenes that should stay at rest (SquareTest, SettledSlab).  Components are
the particle groups ID // 1000000 (the IC makers number each material body
from k * 1000000).  P0 is the median pressure of the first snapshot (the ICs'
SPH state, as SquareTest/check.py).  Interface particles are those with a
particle of another component within their kernel support at t = 0; the rest
is the bulk.  Per snapshot it prints:
  E drift   (E - E0) / |E0|, E = sum m (v^2 / 2 + u); the summary also gives the
            drift from the first output at >= 1 t_cross to the end (after the
            start-up transient)
  max|v|    and max|v| / c_min (c_min: smallest sound speed of the components
            at their t = 0 median state, from eoskit eval)
  edge      largest shift of a component's bounding-box edge (unwrapped
            positions; axes a component spans are skipped), in spacings a
  disp      largest particle displacement, in a
  per component: noise = std(P) / mean(P); iface = max |P - P0| / P0 over its
            interface particles; bulk = the same over its bulk particles.
Every snapshot must have finite fields (the driver stops on a NaN itself).
Exits 1 if a threshold given is exceeded at any output time.
Usage: stability.py SNAPSHOT_0000.hdf5 [...more] [--cross C:L] [--tables DIR]
       [--tsv FILE] [--plot PNG] [--max-energy X] [--max-noise X] [--max-edge A]
       [--max-mach X] [--title TEXT]"""
import argparse
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import eoskit_eval  # noqa: E402
import swift_ic  # noqa: E402

COMPONENT = 1000000


def min_image(d, box, periodic):
    if periodic:
        d = d - box * np.round(d / box)
    return d


def interface_mask(x, comp, H, box, periodic, chunk=256):
    """True where another component lies within H_i (brute force in chunks)."""
    n = len(x)
    out = np.zeros(n, dtype=bool)
    for s in range(0, n, chunk):
        e = min(n, s + chunk)
        d = min_image(x[None, :, :] - x[s:e, None, :], box, periodic)
        r2 = np.einsum("ijk,ijk->ij", d, d)
        other = comp[None, :] != comp[s:e, None]
        out[s:e] = np.any(other & (r2 < (H[s:e, None] ** 2)), axis=1)
    return out


def analyse(paths, cross=None, tables=None):
    snaps = [swift_ic.read_snapshot(p) for p in paths]
    s0 = snaps[0]
    o0 = np.argsort(s0["ParticleIDs"])
    ids = s0["ParticleIDs"][o0]
    comp = ids // COMPONENT
    comps = sorted(set(int(c) for c in comp))
    x0 = s0["Coordinates"][o0]
    box = s0["box"]
    periodic = True
    dim = s0["dim"]
    a = float(np.prod(box[:dim]) / len(ids)) ** (1.0 / dim)  # one lattice: its spacing
    H = s0["SmoothingLengths"][o0] * swift_ic.WENDLAND_GAMMA[dim]
    iface = interface_mask(x0, comp, H, box[:3], periodic)
    mats = s0["MaterialIDs"][o0]
    P0 = float(np.median(s0["Pressures"]))
    # Reference sound speeds: each component's median t = 0 state.
    cm, cr, cu = [], [], []
    for c in comps:
        sel = comp == c
        cm.append(int(np.median(mats[sel])))
        cr.append(float(np.median(s0["Densities"][o0][sel])))
        cu.append(float(np.median(s0["InternalEnergies"][o0][sel])))
    c_ref = eoskit_eval.evaluate(cm, cr, cu, tables=tables)[1]
    t_cross = None
    if cross:
        k, L = cross.split(":")
        t_cross = float(L) / float(c_ref[comps.index(int(k))])
    m = s0["Masses"][o0]

    def energy(s, o):
        v = s["Velocities"][o]
        return float(np.sum(s["Masses"][o] * (0.5 * np.sum(v * v, axis=1) +
                                              s["InternalEnergies"][o])))

    E0 = energy(s0, o0)
    # Edges tracked: per component and axis, unless it spans the axis.
    spans = {}
    for c in comps:
        sel = comp == c
        spans[c] = [np.ptp(x0[sel, d]) > box[d] - 2.5 * a for d in range(dim)]
    rows = []
    for s, path in zip(snaps, paths):
        o = np.argsort(s["ParticleIDs"])
        if not np.array_equal(s["ParticleIDs"][o], ids):
            raise RuntimeError("%s: not the particles of %s" % (path, paths[0]))
        for name in ("Coordinates", "Velocities", "Densities", "Pressures",
                     "InternalEnergies", "SmoothingLengths"):
            if not np.all(np.isfinite(s[name])):
                raise RuntimeError("%s: non-finite %s" % (path, name))
        x = s["Coordinates"][o]
        v = s["Velocities"][o]
        P = s["Pressures"][o]
        dx = min_image(x - x0, box[:3], periodic)
        xu = x0 + dx
        edge = 0.0
        for c in comps:
            sel = comp == c
            for d in range(dim):
                if spans[c][d]:
                    continue
                edge = max(edge, abs(xu[sel, d].min() - x0[sel, d].min()),
                           abs(xu[sel, d].max() - x0[sel, d].max()))
        speed = np.sqrt(np.sum(v * v, axis=1))
        row = {"time": s["time"], "t_cross": s["time"] / t_cross if t_cross else np.nan,
               "E_drift": (energy(s, o) - E0) / abs(E0),
               "max_v": float(speed.max()), "mach": float(speed.max() / np.min(c_ref)),
               "edge_a": edge / a,
               "disp_a": float(np.max(np.sqrt(np.sum(dx[:, :dim] ** 2, axis=1)))) / a}
        for c in comps:
            sel = comp == c
            row["noise_%d" % c] = float(np.std(P[sel]) / np.mean(P[sel]))
            fi, fb = sel & iface, sel & ~iface
            row["iface_%d" % c] = float(np.max(np.abs(P[fi] - P0)) / P0) if fi.any() else 0.0
            row["bulk_%d" % c] = float(np.max(np.abs(P[fb] - P0)) / P0) if fb.any() else 0.0
        rows.append(row)
    info = {"comps": comps, "mats": cm, "c_ref": [float(c) for c in c_ref], "P0": P0,
            "t_cross": t_cross, "a": a, "N": len(ids), "n_iface": int(iface.sum()),
            "m": float(np.sum(m))}
    return rows, info


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("snapshots", nargs="+",
                    help="the snapshots, or the first one (_0000: the rest are globbed)")
    ap.add_argument("--cross", help="C:L: time unit t_cross = L / c_ref of component C")
    ap.add_argument("--tables")
    ap.add_argument("--tsv")
    ap.add_argument("--plot")
    ap.add_argument("--title", default="")
    ap.add_argument("--names", help="comma-separated names of the components (for the plot)")
    ap.add_argument("--max-energy", type=float, help="fail if |E drift| exceeds this")
    ap.add_argument("--max-noise", type=float, help="fail if a component's noise exceeds this")
    ap.add_argument("--max-edge", type=float, help="fail if the edge shift exceeds this (a)")
    ap.add_argument("--max-mach", type=float, help="fail if max|v| / c_min exceeds this")
    args = ap.parse_args()
    paths = args.snapshots
    if len(paths) == 1 and paths[0].endswith("_0000.hdf5"):
        paths = sorted(glob.glob(paths[0][: -len("0000.hdf5")] + "[0-9][0-9][0-9][0-9].hdf5"))
    rows, info = analyse(paths, args.cross, args.tables)
    comps = info["comps"]
    print("Stability %s: N = %d (%d at interfaces), a = %.4g, P0 = %.6g, components %s "
          "(MaterialIDs %s, c_ref %s)%s"
          % (args.title, info["N"], info["n_iface"], info["a"], info["P0"], comps, info["mats"],
             ", ".join("%.4g" % c for c in info["c_ref"]),
             ", t_cross = %.4g" % info["t_cross"] if info["t_cross"] else ""))
    cols = ["time", "t_cross", "E_drift", "max_v", "mach", "edge_a", "disp_a"]
    for c in comps:
        cols += ["noise_%d" % c, "iface_%d" % c, "bulk_%d" % c]
    print("  " + "  ".join("%10s" % c for c in cols))
    for r in rows:
        print("  " + "  ".join("%10.4g" % r[c] for c in cols))
    last = rows[-1]
    worst = {k: max(abs(r[k]) for r in rows) for k in cols[2:]}
    # Drift after the start-up transient: from the first output at >= 1 t_cross.
    late = [r for r in rows if r["t_cross"] >= 1.0 - 1e-9]
    late_drift = late[-1]["E_drift"] - late[0]["E_drift"] if len(late) >= 2 else float("nan")
    print("Stability %s: to t = %.4g (%.3g t_cross): |E drift| max %.3g (end %.3g; %.3g after "
          "1 t_cross), max|v| %.3g "
          "(Mach %.3g), edge shift max %.3g a, noise at the end %s, interface blip at the end "
          "%s (max over time %s), no NaN in %d snapshots"
          % (args.title, last["time"], last["t_cross"], worst["E_drift"], last["E_drift"],
             late_drift,
             worst["max_v"], worst["mach"], worst["edge_a"],
             "/".join("%.3g" % last["noise_%d" % c] for c in comps),
             "/".join("%.3g" % last["iface_%d" % c] for c in comps),
             "/".join("%.3g" % worst["iface_%d" % c] for c in comps), len(rows)))
    if args.tsv:
        with open(args.tsv, "w") as f:
            f.write("\t".join(cols) + "\n")
            for r in rows:
                f.write("\t".join("%.6g" % r[c] for c in cols) + "\n")
    ok = True
    for key, lim, what in (("E_drift", args.max_energy, "|E drift|"),
                           ("edge_a", args.max_edge, "edge shift (a)"),
                           ("mach", args.max_mach, "max|v| / c_min")):
        if lim is not None and not worst[key] <= lim:
            print("FAILED: %s %.3g > %.3g" % (what, worst[key], lim))
            ok = False
    if args.max_noise is not None:
        for c in comps:
            if not worst["noise_%d" % c] <= args.max_noise:
                print("FAILED: noise of component %d %.3g > %.3g"
                      % (c, worst["noise_%d" % c], args.max_noise))
                ok = False
    if args.plot:
        plot(rows, info, args.plot, args.title, args.names.split(",") if args.names else None)
    return 0 if ok else 1


def plot(rows, info, png, title, names=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    comps = info["comps"]
    use_cross = info["t_cross"] is not None
    t = np.array([r["t_cross" if use_cross else "time"] for r in rows])
    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    floor = 1e-7  # log axes: zeros (t = 0) drawn at the floor

    def col(key):
        return np.maximum([abs(r[key]) for r in rows], floor)

    for i, c in enumerate(comps):
        name = names[i] if names and i < len(names) else "component %d" % c
        lab = "%s (mat %d)" % (name, info["mats"][i])
        ax[0, 0].plot(t, [r["noise_%d" % c] for r in rows], "o-", ms=3, label=lab)
        ax[0, 1].plot(t, col("iface_%d" % c), "o-", ms=3, label=lab + " interface")
        ax[0, 1].plot(t, col("bulk_%d" % c), "s--", ms=3, color="C%d" % i, alpha=0.6,
                      label=lab + " bulk")
    ax[0, 0].set_ylabel("pressure noise std(P) / mean(P)")
    ax[0, 1].set_ylabel("max |P - P0| / P0")
    ax[0, 1].set_yscale("log")
    ax[1, 0].plot(t, col("E_drift"), "o-", ms=3)
    ax[1, 0].set_ylabel("|E - E0| / |E0|")
    ax[1, 0].set_yscale("log")
    ax[1, 1].plot(t, [r["edge_a"] for r in rows], "o-", ms=3, label="edge shift (a)")
    ax[1, 1].plot(t, [r["mach"] for r in rows], "s-", ms=3, label="max|v| / c_min")
    ax[1, 1].set_ylabel("edge shift (lattice spacings a)  /  Mach number")
    for a_ in ax.ravel():
        a_.grid(alpha=0.3)
    for a_ in (ax[0, 0], ax[0, 1], ax[1, 1]):
        a_.legend(fontsize=7)
    for a_ in ax[1]:
        a_.set_xlabel("t / t_cross (t_cross = %.3g s)" % info["t_cross"] if use_cross else "t (s)")
    fig.suptitle("%s: N = %d, P0 = %.4g Pa" % (title, info["N"], info["P0"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)
    print("  wrote %s" % png)


if __name__ == "__main__":
    sys.exit(main())
