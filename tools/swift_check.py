#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Helpers of eoskit's SWIFT integration check (tools/swift-check.sh).

  compare A.hdf5 B.hdf5 [--require-identical]
      Gas fields of two SWIFT snapshots, particles matched by ParticleIDs:
      per field, bit-identical or the largest difference (absolute, relative
      to the field's largest magnitude, and elementwise relative).
  log RUN.log
      From a SWIFT log: the number of steps, the wall-clock time of the run,
      the seconds between the last line before eos_init (the unit system and
      constants) and the first after it, and eoskit's own "ready in" time.
  interface SNAPSHOT.hdf5
      Square test: pressure relative to the median at the interface (gas
      particles with a particle of another material within 1.5 mean
      spacings) and in the bulk: mean and largest |P / P_med - 1|.
"""
import argparse
import re
import sys

import numpy as np

FIELDS = ["Coordinates", "Velocities", "Densities", "InternalEnergies", "Pressures",
          "SmoothingLengths", "Entropies"]


def load(path):
    import h5py
    out = {}
    with h5py.File(path, "r") as f:
        g = f["PartType0"]
        ids = g["ParticleIDs"][...]
        order = np.argsort(ids)
        out["ids"] = ids[order]
        for name in FIELDS + ["MaterialIDs"]:
            if name in g:
                out[name] = g[name][...][order]
        out["box"] = np.ravel(f["Header"].attrs["BoxSize"]).astype(float)
        out["time"] = float(np.ravel(f["Header"].attrs["Time"])[0])
    return out


def compare(args):
    a, b = load(args.a), load(args.b)
    if not np.array_equal(a["ids"], b["ids"]):
        print("  the snapshots hold different particles")
        return 1
    every = True
    for name in FIELDS:
        if name not in a or name not in b:
            continue
        x, y = a[name].astype(np.float64), b[name].astype(np.float64)
        if np.array_equal(a[name], b[name]):
            print("  %-17s bit-identical" % name)
            continue
        every = False
        d = np.abs(x - y)
        if name == "Coordinates":  # periodic: across the box edge is close
            d = np.minimum(d, np.abs(a["box"] - d))
        scale = np.max(np.abs(y)) or 1.0
        with np.errstate(divide="ignore", invalid="ignore"):
            rel = np.where(np.abs(y) > 0, d / np.abs(y), np.where(d > 0, np.inf, 0.0))
        same = np.mean(np.all((a[name] == b[name]).reshape(len(x), -1), axis=1))
        print("  %-17s %5.1f %% of particles identical; max |diff| %.3e (%.2e of the largest "
              "value), max elementwise relative %.2e"
              % (name, 100 * same, np.max(d), np.max(d) / scale, np.max(rel)))
    if every:
        print("  every field bit-identical (%d particles)" % len(a["ids"]))
    return 1 if (args.require_identical and not every) else 0


def log(args):
    stamp = re.compile(r"^(?:\[\d+\] )?\[(\d+\.\d+)\] (\S+):")
    times, names, lines = [], [], []
    steps = 0
    ready = None
    with open(args.log, errors="replace") as f:
        for line in f:
            m = stamp.match(line)
            if m:
                times.append(float(m.group(1)))
                names.append(m.group(2))
                lines.append(line)
                r = re.search(r"eoskit \S+: \d+ planetary material\(s\) ready in ([0-9.]+) s", line)
                if r:
                    ready = float(r.group(1))
            elif re.match(r"^\s+\d+\s+\S+\s+\S+\s+\S+\s+\S+\s+\d+\s+\d+\s+\d+", line):
                steps = max(steps, int(line.split()[0]))
    gap = None
    # eos_init runs right after the constants are printed (swift.c).
    last = [i for i, n in enumerate(names) if n == "phys_const_print"]
    if last and last[-1] + 1 < len(times):
        gap = times[last[-1] + 1] - times[last[-1]]
    wall = times[-1] if times else None
    print("steps=%d wall=%s eos_gap=%s eoskit_ready=%s" % (
        steps, "%.1f" % wall if wall is not None else "?",
        "%.1f" % gap if gap is not None else "?", "%.3f" % ready if ready is not None else "-"))
    return 0


def interface(args):
    from scipy.spatial import cKDTree
    s = load(args.snapshot)
    x, mat, P = s["Coordinates"], s["MaterialIDs"], s["Pressures"].astype(np.float64)
    n = len(x)
    spacing = (np.prod(s["box"]) / n) ** (1.0 / 3.0)
    tree = cKDTree(x % s["box"], boxsize=s["box"])
    pairs = tree.query_pairs(1.5 * spacing, output_type="ndarray")
    near = np.zeros(n, dtype=bool)
    other = mat[pairs[:, 0]] != mat[pairs[:, 1]]
    near[pairs[other, 0]] = True
    near[pairs[other, 1]] = True
    med = np.median(P)
    dev = np.abs(P / med - 1.0)
    print("P_med=%.6g interface: %d particles, mean %.4f, max %.4f; bulk: mean %.4f, max %.4f"
          % (med, near.sum(), dev[near].mean() if near.any() else 0.0,
             dev[near].max() if near.any() else 0.0, dev[~near].mean(), dev[~near].max()))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("compare")
    c.add_argument("a")
    c.add_argument("b")
    c.add_argument("--require-identical", action="store_true")
    c.set_defaults(fn=compare)
    g = sub.add_parser("log")
    g.add_argument("log")
    g.set_defaults(fn=log)
    i = sub.add_parser("interface")
    i.add_argument("snapshot")
    i.set_defaults(fn=interface)
    args = ap.parse_args()
    return args.fn(args)


if __name__ == "__main__":
    sys.exit(main())
