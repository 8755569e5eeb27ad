#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The rho-T phase diagram of a SWIFT snapshot, with eoskit's Python module.

    phase_diagram.py SNAPSHOT.hdf5 [-o phase_diagram.png] [--params FILE]
                     [--tables DIR] [--table ID=FILE ...] [--values VALUES.npz]

Reads PartType0/Densities, InternalEnergies and MaterialIDs with h5py (the
IC names Density and InternalEnergy too) and the file's /Units, computes the
temperature T and the specific entropy s of every particle with
eoskit.temperature() and eoskit.entropy(), and draws log rho against log T,
one colour per material, over the outline of each material's table in the
rho-T plane: the edges of its (rho, u) table range (its domain where it has
no table), mapped through T(rho, u), or with --table ID=FILE the (rho, T)
grid of a SESAME-style table file, read with eoskit.read_table().  Prints each material's ranges; with
--values, saves rho, u, T, s and mat_id (SI) to an .npz.  A particle whose T
or s is not finite is an error naming it (exit status 1).

Needs the planetary build of eoskit installed (or on PYTHONPATH), NumPy,
h5py and matplotlib (Debian: python3-numpy python3-h5py python3-matplotlib).
--params is the run's parameter file (EoS: custom materials or table files);
--tables the folder of the tables.  See doc/python.md.
"""
import argparse
import sys

import numpy as np

OUTLINE_POINTS = 200


def read_gas(path):
    """(rho, u, mat_id) in SI from a SWIFT snapshot or IC file."""
    import h5py
    with h5py.File(path, "r") as f:
        if "PartType0" not in f:
            sys.exit("%s: no PartType0 group (expected a SWIFT snapshot)" % path)
        g = f["PartType0"]

        def field(*names):
            for n in names:
                if n in g:
                    return g[n][...]
            sys.exit("%s: no PartType0/%s (expected a SWIFT snapshot)" % (path, names[0]))
        rho = field("Densities", "Density").astype(np.float64)
        u = field("InternalEnergies", "InternalEnergy").astype(np.float64)
        mat = field("MaterialIDs").astype(np.int32)
        # /Units in cgs (absent: SI, eoskit's default).
        a = f["Units"].attrs if "Units" in f else {}
        U_M = float(np.ravel(a.get("Unit mass in cgs (U_M)", [1e3]))[0])
        U_L = float(np.ravel(a.get("Unit length in cgs (U_L)", [1e2]))[0])
        U_t = float(np.ravel(a.get("Unit time in cgs (U_t)", [1.]))[0])
    # g/cm^3 -> kg/m^3: x 1e3; (cm/s)^2 -> (m/s)^2: x 1e-4.
    return rho * U_M / U_L ** 3 * 1e3, u * (U_L / U_t) ** 2 * 1e-4, mat


def table_outline(eoskit, path):
    """The (rho, T) outline (SI) of a table file's own grid: the rectangle of
    its positive rho and T axis entries (SESAME-style; the rho = 0, T = 0
    placeholders are not grid points eoskit uses), or for HM80 the edges of
    its (rho, u) grid through eoskit's T(rho, u) is what outline() draws."""
    t = eoskit.read_table(path)
    if t.format != "SESAME":
        return None
    r = t.rho[t.rho > 0]
    T = t.T[t.T > 0]
    return (np.array([r[0], r[-1], r[-1], r[0], r[0]]),
            np.array([T[0], T[0], T[-1], T[-1], T[0]]), "table file")


def outline(eoskit, mat_id):
    """The (rho, T) outline (SI) of the material's table: the boundary of its
    (rho, u) table range (its domain without a table), through T(rho, u)."""
    d = eoskit.material_domain(mat_id)
    r0, r1 = d["table_rho"] or d["rho"]
    u0, u1 = d["table_u"] or d["u"]
    kind = "table" if d["table_rho"] and d["table_u"] else "domain"
    r = np.geomspace(r0, r1, OUTLINE_POINTS)
    e = np.geomspace(u0, u1, OUTLINE_POINTS)
    rho = np.concatenate([r, np.full_like(e, r1), r[::-1], np.full_like(e, r0)])
    u = np.concatenate([np.full_like(r, u0), e, np.full_like(r, u1), e[::-1]])
    f_rho = eoskit.internal_to_si("density")
    T = eoskit.temperature(rho, u, mat_id) * eoskit.internal_to_si("temperature")
    ok = np.isfinite(T) & (T > 0)
    return rho[ok] * f_rho, T[ok], kind


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("snapshot")
    ap.add_argument("-o", "--output", default="phase_diagram.png")
    ap.add_argument("--params", help="the run's parameter file (EoS: section)")
    ap.add_argument("--tables", help="the folder of the EoS tables")
    ap.add_argument("--values", help="save rho, u, T, s, mat_id (SI) to this .npz")
    ap.add_argument("--table", action="append", default=[], metavar="ID=FILE",
                    help="draw the (rho, T) grid of this SESAME-style table file as the "
                         "outline of MaterialID ID (repeatable)")
    ap.add_argument("--title", default=None)
    a = ap.parse_args(argv)

    import eoskit
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not eoskit.PLANETARY:
        sys.exit("phase_diagram.py: needs the planetary build of eoskit (MaterialIDs); this "
                 "one is %s" % eoskit.info()["equation_of_state"])
    tables = {}
    for spec in a.table:
        mid, sep, path = spec.partition("=")
        if not sep or not mid.strip().isdigit():
            sys.exit("phase_diagram.py: --table %r (expected ID=FILE, e.g. 300=SESAME_iron_2140.txt)"
                     % spec)
        tables[int(mid)] = path
    rho, u, mat = read_gas(a.snapshot)
    ids = sorted(set(mat.tolist()))
    try:
        eoskit.init(params=a.params, tables=a.tables, materials=ids)
    except eoskit.Error as e:
        sys.exit("phase_diagram.py: %s" % e)
    # SI -> the internal units of the parameter file, and back.
    f_rho, f_u = eoskit.internal_to_si("density"), eoskit.internal_to_si("specific_energy")
    f_T, f_s = eoskit.internal_to_si("temperature"), eoskit.internal_to_si("specific_entropy")
    T = eoskit.temperature(rho / f_rho, u / f_u, mat) * f_T
    s = eoskit.entropy(rho / f_rho, u / f_u, mat) * f_s
    bad = np.flatnonzero(~(np.isfinite(T) & np.isfinite(s)))
    if bad.size:
        i = bad[0]
        sys.exit("%s: particle %d (MaterialID %d, rho = %g kg/m^3, u = %g J/kg): T = %g K, "
                 "s = %g J/K/kg (%d particles without a finite T or s)"
                 % (a.snapshot, i, mat[i], rho[i], u[i], T[i], s[i], bad.size))

    names = {m.id: m.name for m in eoskit.materials()}
    fig, ax = plt.subplots(figsize=(7, 5.5))
    for k, m in enumerate(ids):
        colour = "C%d" % (k % 10)
        sel = mat == m
        # T = 0 (u at or below the cold curve, e.g. SPH densities mixed at a
        # layer boundary) has no place on log axes: counted, not drawn.
        drawn = sel & (T > 0)
        try:
            o = table_outline(eoskit, tables[m]) if m in tables else None
        except eoskit.Error as e:
            sys.exit("phase_diagram.py: --table %d=%s: %s" % (m, tables[m], e))
        ro, To, kind = o or outline(eoskit, m)
        ax.plot(ro, To, "-", color=colour, lw=1, alpha=0.6,
                label="%d %s: %s outline" % (m, names.get(m, ""), kind))
        ax.scatter(rho[drawn], T[drawn], s=2, color=colour,
                   label="%d: %d particles" % (m, drawn.sum()))
        print("MaterialID %d (%s): %d particles, rho %.4g-%.4g kg/m^3, T %.4g-%.4g K, "
              "s %.4g-%.4g J/K/kg; %d with T = 0 (not drawn)"
              % (m, names.get(m, "?"), sel.sum(), rho[sel].min(), rho[sel].max(),
                 T[sel].min(), T[sel].max(), s[sel].min(), s[sel].max(),
                 (sel & ~(T > 0)).sum()))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\rho$ (kg m$^{-3}$)")
    ax.set_ylabel("T (K)")
    ax.set_title(a.title or a.snapshot)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print("phase diagram: %s (%d particles)" % (a.output, rho.size))
    if a.values:
        np.savez(a.values, rho=rho, u=u, T=T, s=s, mat_id=mat)
        print("values: %s" % a.values)
    return 0


if __name__ == "__main__":
    sys.exit(main())
