#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""A giant impact in a few frames: the particles of a thin slab about the
orbital plane (|z - z_cm| < SLAB), coloured by body and material (target /
impactor, iron core / granite mantle), seen from +z, in the centre-of-mass
frame, one panel per snapshot.
    plot.py --ic IC.hdf5 --out PNG [--frames K] [--slab R_EARTH] SNAPSHOT...
The bodies are told apart in the ICs, where they are apart: IDs 1..N_t are
the target (eoskit planet writes it first); N_t is where the 2-means split
of the IC positions puts it.  Up to K snapshots are drawn, the first, the
last and evenly spaced ones between.  Prints the frames' times and counts."""
import argparse
import sys

import h5py
import numpy as np

R_EARTH = 6.371e6  # m


def read(path):
    """Positions (m), IDs, MaterialIDs, time (s) of a snapshot or IC (SI via /Units)."""
    with h5py.File(path, "r") as f:
        u = f["Units"].attrs
        L = float(np.ravel(u["Unit length in cgs (U_L)"])[0]) * 1e-2
        T = float(np.ravel(u["Unit time in cgs (U_t)"])[0])
        g = f["PartType0"]
        x = g["Coordinates"][:] * L
        ids = g["ParticleIDs"][:]
        mat = g["MaterialIDs"][:]
        m = g["Masses"][:]
        t = float(np.ravel(f["Header"].attrs["Time"])[0]) * T
    return x, ids, mat, m, t


def target_count(ic):
    """N_t: IDs 1..N_t are the target.  Two-means on the IC positions, seeded
    at the particles of the first and the last ID (the bodies do not touch)."""
    x, ids, _, _, _ = read(ic)
    order = np.argsort(ids)
    x = x[order]
    c = np.array([x[0], x[-1]])
    for _ in range(50):
        lab = np.argmin(((x[:, None, :] - c[None]) ** 2).sum(-1), axis=1)
        new = np.array([x[lab == k].mean(axis=0) for k in (0, 1)])
        if np.allclose(new, c):
            break
        c = new
    n_t = int(np.sum(lab == 0))
    if not np.all(lab[:n_t] == 0) or not np.all(lab[n_t:] == 1):
        sys.exit("plot.py: %s: the target is not IDs 1..N_t (two-means split)" % ic)
    return int(ids[order][n_t - 1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ic", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--slab", type=float, default=0.25, help="half thickness, R_earth")
    ap.add_argument("snapshots", nargs="+")
    a = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    last_target_id = target_count(a.ic)
    snaps = a.snapshots
    k = min(a.frames, len(snaps))
    pick = sorted(set(np.linspace(0, len(snaps) - 1, k).round().astype(int)))
    # (body, material) -> colour: iron grey/orange, granite blue/yellow (SWIFT's
    # planetary examples use one colour per body and material likewise).
    colours = {(0, 100): "#6b6b6b", (0, 101): "#4a86c5", (1, 100): "#c06020",
               (1, 101): "#f0c040"}
    names = {(0, 100): "target iron", (0, 101): "target granite",
             (1, 100): "impactor iron", (1, 101): "impactor granite"}
    fig, axes = plt.subplots(1, len(pick), figsize=(3.3 * len(pick), 3.7), squeeze=False)
    lim = 3.0
    for ax, i in zip(axes[0], pick):
        x, ids, mat, m, t = read(snaps[i])
        cm = (x * m[:, None]).sum(axis=0) / m.sum()
        r = (x - cm) / R_EARTH
        body = (ids > last_target_id).astype(int)
        sel = np.abs(r[:, 2]) < a.slab
        for key, col in colours.items():
            s = sel & (body == key[0]) & (mat == key[1])
            ax.scatter(r[s, 0], r[s, 1], s=3, c=col, lw=0, label=names[key])
        other = sel & ~np.isin(mat, [100, 101])
        if other.any():
            ax.scatter(r[other, 0], r[other, 1], s=3, c="k", lw=0, label="other")
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_title("t = %.0f s" % t)
        ax.set_xlabel("x ($R_\\oplus$)")
        print("frame %s: t = %.6g s, %d particles in |z| < %g R_earth" %
              (snaps[i], t, int(sel.sum()), a.slab))
    axes[0][0].set_ylabel("y ($R_\\oplus$)")
    axes[0][-1].legend(loc="lower right", fontsize=7, markerscale=3, framealpha=0.8)
    fig.suptitle("Giant impact (eoskit sph, %d particles): |z| < %g $R_\\oplus$, "
                 "centre-of-mass frame" % (len(ids), a.slab), fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110, bbox_inches="tight")
    print("plot: %s" % a.out)


if __name__ == "__main__":
    main()
