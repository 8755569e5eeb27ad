#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""eoskit planet: plot a profile TSV (density, pressure, temperature against
radius, layer boundaries marked).  Run by `eoskit planet`; also by hand:
    plot_planet.py PROFILE.tsv OUT.png [--title NAME]
Exit status 3 when matplotlib is missing (eoskit names the package)."""
import argparse
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    print(f"plot_planet.py: {e}", file=sys.stderr)
    sys.exit(3)

R_EARTH = 6.371e6  # m


def read_profile(path):
    """The TSV of eoskit planet: '#' comments, a header row, then numbers."""
    with open(path) as f:
        lines = [l for l in f if l.strip() and not l.startswith("#")]
    names = lines[0].split()
    data = np.loadtxt(lines[1:], ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("profile")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    d = read_profile(a.profile)
    r = d["r"]
    if r.max() > 0.05 * R_EARTH:
        x, xlabel = r / R_EARTH, r"radius $r$ [$R_\oplus$ = 6371 km]"
    else:
        x, xlabel = r / 1e3, r"radius $r$ [km]"
    layer_rows = np.nonzero(np.diff(d["mat_id"]) != 0)[0]
    # a boundary has two rows at the same r: a change of material or a repeated radius
    rep = np.nonzero(np.diff(r) == 0)[0]
    bounds = sorted(set(x[i] for i in np.concatenate([layer_rows, rep]) if 0 < r[i] < r.max()))
    fig, ax = plt.subplots(3, 1, figsize=(6.4, 8.0), sharex=True)
    panels = [
        ("rho", r"density $\rho$ [kg m$^{-3}$]", False),
        ("P", r"pressure $P$ [Pa]", True),
        ("T", r"temperature $T$ [K]", False),
    ]
    for axis, (key, label, log) in zip(ax, panels):
        axis.plot(x, d[key], color="C0", lw=1.5)
        if log and np.all(d[key] > 0):
            axis.set_yscale("log")
        axis.set_ylabel(label)
        for b in bounds:
            axis.axvline(b, color="0.5", ls="--", lw=0.8)
        axis.grid(alpha=0.3)
    ax[0].set_xlim(0, x.max())
    ax[-1].set_xlabel(xlabel)
    mats = []
    for m in d["mat_id"].astype(int):
        if not mats or mats[-1] != m:
            mats.append(m)
    ax[0].set_title((a.title + ": " if a.title else "") + "layers (MaterialIDs) "
                    + ", ".join(str(m) for m in mats) + "; dashed: boundaries")
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
