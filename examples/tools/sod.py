# SPDX-License-Identifier: LGPL-3.0-or-later
"""The Sod shock tube of the SodShock_1D / SodShock_3D examples.

SWIFT's states rho_L = 1, P_L = 1, v = 0 | rho_R = 0.125, P_R = 0.1, ideal gas
gamma = 5/3, t = 0.2, in a periodic box x in [0, 2): left state in [0, 1),
right state in [1, 2); the interface at x = 1 and its periodic mirror at
x = 0 (= 2).  Equal particle masses: left lattice spacing a, right spacing
2a in 3D (8a in 1D, the density ratio).  SI internal units.

Functions: make_ic (the IC maker), profile (exact solution), measure (L1
errors of a snapshot), plot (density, velocity, pressure, entropy).
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import riemann  # noqa: E402
import swift_ic  # noqa: E402

GAMMA = 5.0 / 3.0
LEFT = (1.0, 0.0, 1.0)     # rho, v, P
RIGHT = (0.125, 0.0, 0.1)
T_END = 0.2
X_INTERFACE = 1.0
# The L1 norm is taken away from the mirror interface at x = 0 / 2 (its waves
# reach x < 0.26 and x > 1.65 by t = 0.2).
L1_REGION = (0.5, 1.5)
# Optional lattice displacement: jitter * a * U(-1/2, 1/2).  Off by default:
# the SWIFT reference runs use perfect lattices.
JITTER_3D = 0.0


def make_ic(path, nx, nt, dim, jitter=None, mass_correction=True, seed=1,
            eta=swift_ic.ETA):
    """Writes the Sod ICs: nx left cells along x (left spacing a = 1/nx), nt
    across in 2D/3D (the right block has nx/r, nt/2 with r = 2 in 3D, 8 in 1D).
    Returns the number of particles.

    mass_correction: the particle mass is rho_L a^d / F, F being the SPH
    density of the perfect lattice over the nominal one (the Wendland C2 self
    contribution, 1.0168 in 1D, 1.0184 in 3D at eta = 1.2348, 1.0037 in 3D at
    eta = 1.487), so the SPH densities start at rho_L and rho_R instead of
    above them (masses stay equal).  For a displaced lattice F is the mean SPH
    density of the left block itself (computed here with the driver's kernel
    and h rule; ~1.029 in 3D).  eta: SPH:resolution_eta of the run (h and F)."""
    ratio = 8 if dim == 1 else 2
    if nx % ratio or (dim > 1 and nt % 2):
        raise ValueError("nx must be a multiple of %d and nt even" % ratio)
    if jitter is None:
        jitter = JITTER_3D if dim > 1 else 0.0
    a = 1.0 / nx
    rng = np.random.default_rng(seed)
    left, offsets = swift_ic.cubic_lattice(0.0, nx, nt, a, dim, jitter, rng,
                                           return_offsets=True)
    right = swift_ic.cubic_lattice(1.0, nx // ratio, nt // 2, ratio * a, dim, jitter, rng)
    pos = np.vstack([left, right])
    Lt = nt * a if dim > 1 else 1.0
    box = [2.0, Lt, Lt]
    pos[:, 0] %= 2.0
    if dim > 1:
        pos[:, 1:dim] %= Lt
    F = 1.0
    if mass_correction:
        F = (swift_ic.jittered_lattice_density_factor(offsets, dim, eta) if jitter > 0.0
             else swift_ic.lattice_density_factor(dim, eta))
    m = LEFT[0] * a ** dim / F
    u_L = LEFT[2] / ((GAMMA - 1.0) * LEFT[0])
    u_R = RIGHT[2] / ((GAMMA - 1.0) * RIGHT[0])
    u = np.concatenate([np.full(len(left), u_L), np.full(len(right), u_R)])
    h = np.concatenate([np.full(len(left), eta * a),
                        np.full(len(right), eta * ratio * a)])
    swift_ic.write_ics(path, pos, np.zeros_like(pos), m, h, u, 0, box, dim, periodic=True)
    return len(pos)


def profile(x, t=T_END):
    """Exact rho, v, P at positions x (the interface at x = 1)."""
    return riemann.solve(x, t, X_INTERFACE, LEFT, RIGHT, GAMMA)


def measure(snap):
    """L1 errors (mean over the particles with 0.5 < x < 1.5 of |q - q_exact|)
    of density, velocity and pressure for a snapshot dict (swift_ic.read_snapshot)."""
    x = snap["Coordinates"][:, 0]
    sel = (x > L1_REGION[0]) & (x < L1_REGION[1])
    rho_e, v_e, P_e = profile(x[sel], snap["time"])
    return {
        "rho": float(np.mean(np.abs(snap["Densities"][sel] - rho_e))),
        "v": float(np.mean(np.abs(snap["Velocities"][sel, 0] - v_e))),
        "P": float(np.mean(np.abs(snap["Pressures"][sel] - P_e))),
        "n": int(sel.sum()),
    }


def fit_slope(resolutions, errors):
    """Least-squares slope p of log L1 = p log(dx) + c, dx = 1 / nx."""
    dx = 1.0 / np.asarray(resolutions, dtype=float)
    p, _ = np.polyfit(np.log(dx), np.log(np.asarray(errors, dtype=float)), 1)
    return float(p)


def plot(snap, png, title):
    """Density, velocity, pressure and entropic function A = P / rho^gamma."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = snap["Coordinates"][:, 0]
    rho = snap["Densities"]
    v = snap["Velocities"][:, 0]
    P = snap["Pressures"]
    A = P / rho ** GAMMA
    xe = np.linspace(0.0, 2.0, 2001)
    # The exact solution of both interfaces: x = 1 and the mirror at 0 / 2.
    rho_e, v_e, P_e = profile(xe, snap["time"])
    m_rho, m_v, m_P = riemann.solve(xe, snap["time"], 2.0, RIGHT, LEFT, GAMMA)
    m_rho2, m_v2, m_P2 = riemann.solve(xe, snap["time"], 0.0, RIGHT, LEFT, GAMMA)
    near2 = xe > 1.5
    near0 = xe < 0.5
    for arr, mir, mir0 in ((rho_e, m_rho, m_rho2), (v_e, m_v, m_v2), (P_e, m_P, m_P2)):
        arr[near2] = mir[near2]
        arr[near0] = mir0[near0]
    A_e = P_e / rho_e ** GAMMA
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    # The examples' parameter files use SI internal units.
    for ax, q, qe, name in ((axes[0, 0], rho, rho_e, r"density $\rho$ (kg m$^{-3}$)"),
                            (axes[0, 1], v, v_e, r"velocity $v_x$ (m s$^{-1}$)"),
                            (axes[1, 0], P, P_e, r"pressure $P$ (Pa)"),
                            (axes[1, 1], A, A_e,
                             r"entropic function $P/\rho^\gamma$ (Pa m$^{3\gamma}$ kg$^{-\gamma}$)")):
        ax.plot(x, q, ".", ms=1.5, color="C0", alpha=0.4, label="eoskit sph")
        ax.plot(xe, qe, "-", color="C3", lw=1.2, label="exact")
        ax.axvspan(*L1_REGION, color="0.92", zorder=-1)
        ax.set_ylabel(name)
        ax.set_xlim(0, 2)
    for ax in axes[1]:
        ax.set_xlabel("x (m)")
    axes[0, 0].legend(loc="upper right", fontsize=8)
    fig.suptitle(title + "  (shaded: L1 region)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
