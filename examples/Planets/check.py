#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Checks what `eoskit planet` wrote: the profile TSV(s) and the SWIFT IC.
    check.py --profile P.tsv [--profile Q.tsv] [--ic IC.hdf5] [--impact]
Profile: r increasing from 0, enclosed mass increasing to M, P decreasing,
every boundary written twice (P continuous, rho jumping down outwards).
IC: SWIFT's IC names, equal particle masses within each body (IDs 1..N_t
the first body, then the second), and between the bodies within the
rounding of their particle numbers (1 / (2 N) of the smaller body), IDs
1..N, MaterialIDs those of the profiles, total mass = sum of the M's;
--impact: centre of mass at the box centre, total momentum ~0.
Prints one line of figures; exits 1 on a failed check."""
import argparse
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src",
                                "planet"))
from plot_planet import read_profile  # noqa: E402  (the TSV reader of eoskit planet)


def read_body(path):
    """M (from the '# M = ' line) and the columns of a profile TSV."""
    with open(path) as f:
        M = float(next(l for l in f if l.startswith("# M = ")).split()[3])
    return M, read_profile(path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--profile", action="append", required=True)
    ap.add_argument("--ic")
    ap.add_argument("--impact", action="store_true")
    a = ap.parse_args()
    bad = []
    masses, mats = [], set()
    for path in a.profile:
        M, p = read_body(path)
        r, m, P, rho = p["r"], p["m"], p["P"], p["rho"]
        masses.append(M)
        mats |= set(p["mat_id"].astype(int))
        if r[0] != 0 or np.any(np.diff(r) < 0):
            bad.append(f"{path}: r not increasing from 0")
        if np.any(np.diff(m) < 0) or abs(m[-1] / M - 1) > 1e-12:
            bad.append(f"{path}: m not increasing to M")
        if np.any(np.diff(P) > 1e-12 * P[:-1]):
            bad.append(f"{path}: P increases outwards")
        b = np.nonzero(np.diff(r) == 0)[0]
        for i in b:
            if abs(P[i + 1] / P[i] - 1) > 1e-9 or not rho[i] > rho[i + 1]:
                bad.append(f"{path}: boundary at r = {r[i]:.6g} m: P not continuous or rho not "
                           "jumping down")
        print(f"{path}: {len(r)} rows, {len(b)} boundaries, M = {M:.6g} kg, "
              f"P_c = {P[0]:.6g} Pa, rho {rho[0]:.5g} -> {rho[-1]:.5g} kg/m^3")
    if a.ic:
        with h5py.File(a.ic) as f:
            g = f["PartType0"]
            for name in ("Coordinates", "Velocities", "Masses", "SmoothingLength",
                         "InternalEnergy", "ParticleIDs", "MaterialIDs", "Density"):
                if name not in g:
                    bad.append(f"{a.ic}: no PartType0/{name} (SWIFT's IC name)")
            x, v, mp = g["Coordinates"][:], g["Velocities"][:], g["Masses"][:]
            ids, mat = g["ParticleIDs"][:], g["MaterialIDs"][:]
            box = f["Header"].attrs["BoxSize"]
            n = len(mp)
        mp_sorted = mp[np.argsort(ids)]
        n_body = [int(round(M / mp.mean())) for M in masses]
        start = 0
        for k, nb in enumerate(n_body):
            part = mp_sorted[start:start + nb]
            start += nb
            if len(part) and part.max() != part.min():
                bad.append(f"{a.ic}: body {k + 1}: particle masses differ within the body")
        if abs(mp.max() / mp.min() - 1) > 1.0 / (2 * min(n_body)) + 1e-12:
            bad.append(f"{a.ic}: particle masses differ by {mp.max() / mp.min() - 1:.2e} "
                       f"(more than 1 / (2 N) of the smaller body, N = {min(n_body)})")
        if sorted(ids) != list(range(1, n + 1)):
            bad.append(f"{a.ic}: ParticleIDs are not 1..{n}")
        if not set(mat.astype(int)) <= mats:
            bad.append(f"{a.ic}: MaterialIDs {set(mat)} not those of the profiles {mats}")
        if abs(mp.sum() / sum(masses) - 1) > 1e-9:
            bad.append(f"{a.ic}: total mass {mp.sum():.9g}, profiles {sum(masses):.9g}")
        if np.any(x < 0) or np.any(x > box):
            bad.append(f"{a.ic}: particles outside the box")
        com = (mp[:, None] * x).sum(0) / mp.sum()
        mom = np.linalg.norm((mp[:, None] * v).sum(0))
        scale = (mp * np.linalg.norm(v, axis=1)).sum()
        if a.impact:
            if np.linalg.norm(com - box / 2) > 1e-6 * box[0]:
                bad.append(f"{a.ic}: centre of mass {com} not at the box centre")
            if not scale > 0 or mom > 1e-6 * scale:
                bad.append(f"{a.ic}: momentum {mom:.3g} (of {scale:.3g}): not the CoM frame")
        print(f"{a.ic}: {n} particles of {mp.mean():.6g} kg (spread {mp.std() / mp.mean():.1e}),"
              f" MaterialIDs {sorted(set(mat.astype(int)))}, |p| / sum m|v| = "
              f"{mom / scale if scale > 0 else 0:.1e}")
    for b in bad:
        print("FAILED:", b)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
