# SPDX-License-Identifier: LGPL-3.0-or-later
"""Batch access to `eoskit eval` (MAT_ID RHO U -> MAT_ID RHO U P C_S T S, SI).

The examples compute their reference states from the SAME equation of state
as the run by calling the eoskit program, never a Python copy of the EoS.
"""
import os
import subprocess

import numpy as np


def eoskit_program():
    """$EOSKIT, else the eoskit on PATH."""
    return os.environ.get("EOSKIT", "eoskit")


def evaluate(mat_ids, rho, u, tables=None, params=None, program=None):
    """Returns (P, c_s, T, s) arrays (SI) for the states (mat_id, rho, u)."""
    rho = np.atleast_1d(np.asarray(rho, dtype=float))
    u = np.atleast_1d(np.asarray(u, dtype=float))
    n = max(len(rho), len(u))
    rho = np.broadcast_to(rho, (n,))
    u = np.broadcast_to(u, (n,))
    mat = np.broadcast_to(np.atleast_1d(mat_ids), (n,))
    lines = "".join("%d %.17g %.17g\n" % (int(m), r, e) for m, r, e in zip(mat, rho, u))
    cmd = [program or eoskit_program(), "eval"]
    if tables:
        cmd += ["--tables", tables]
    if params:
        cmd += ["--params", params]
    res = subprocess.run(cmd, input=lines, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError("%s failed (%d): %s" % (" ".join(cmd), res.returncode, res.stderr))
    out = np.array([[float(x) for x in line.split()] for line in res.stdout.splitlines()
                    if line.strip()])
    if out.shape != (n, 7):
        raise RuntimeError("eoskit eval returned %s values, expected (%d, 7)" % (out.shape, n))
    return out[:, 3], out[:, 4], out[:, 5], out[:, 6]


def pressure(mat_id, rho, u, **kw):
    return evaluate(mat_id, rho, u, **kw)[0]


def bracket_root(fun, lo, hi, n=64, rounds=6, increasing=None):
    """Root of a vectorised fun(x) in [lo, hi] by repeated grid refinement
    (each round is one batch of `n` evaluations, i.e. one eoskit call).
    Returns the first sign change from lo."""
    for _ in range(rounds):
        x = np.linspace(lo, hi, n)
        y = fun(x)
        s = np.sign(y)
        idx = np.nonzero(s[:-1] * s[1:] <= 0)[0]
        if len(idx) == 0:
            raise RuntimeError("no sign change in [%g, %g]" % (lo, hi))
        k = idx[0]
        lo, hi = x[k], x[k + 1]
        ylo, yhi = y[k], y[k + 1]
    if yhi == ylo:
        return 0.5 * (lo + hi)
    return lo - ylo * (hi - lo) / (yhi - ylo)
