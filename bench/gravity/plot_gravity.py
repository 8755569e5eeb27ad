#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Plots bench/gravity's TSV: time per gravity evaluation against N, with
the N log N and N^2 slopes for reference.
Usage: plot_gravity.py FILE.tsv [FILE2.tsv ...] OUT.png"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for path in sys.argv[1:-1]:
        d = np.genfromtxt(path, names=True, delimiter="\t")
        d = np.atleast_1d(d)
        label = "octree, theta %.2g, %d thread%s" % (
            d["theta"][0], d["threads"][0], "" if d["threads"][0] == 1 else "s")
        ax.loglog(d["N"], d["seconds"], "o-", label=label)
        n0, t0 = d["N"][0], d["seconds"][0]
        n = np.geomspace(d["N"][0], d["N"][-1], 50)
    ax.loglog(n, t0 * n * np.log(n) / (n0 * np.log(n0)), "k--", lw=0.8, label=r"$\propto N \log N$")
    ax.loglog(n, t0 * (n / n0) ** 2, "k:", lw=0.8, label=r"$\propto N^2$ (direct)")
    ax.set_xlabel("number of particles N")
    ax.set_ylabel("time per gravity evaluation [s]")
    ax.set_title("eoskit self-gravity (Plummer sphere)")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[-1], dpi=120)


if __name__ == "__main__":
    main()
