# SPDX-License-Identifier: LGPL-3.0-or-later
"""Exact Riemann solver for an ideal gas (Toro 2009, chapter 4).

    rho, v, P = solve(x, t, x0, left=(rho_L, v_L, P_L), right=(rho_R, v_R, P_R), gamma)

samples the self-similar solution of a discontinuity at x0 at time t.
Used by the Sod examples and their checks; no dependency beyond numpy.
"""
import math

import numpy as np


def _f(p, rho, P, c, g):
    """Toro's f_K(p) and its derivative for one side."""
    if p > P:  # shock
        A = 2.0 / ((g + 1.0) * rho)
        B = (g - 1.0) / (g + 1.0) * P
        s = math.sqrt(A / (p + B))
        return (p - P) * s, s * (1.0 - 0.5 * (p - P) / (p + B))
    # rarefaction
    r = p / P
    f = 2.0 * c / (g - 1.0) * (r ** ((g - 1.0) / (2.0 * g)) - 1.0)
    df = 1.0 / (rho * c) * r ** (-(g + 1.0) / (2.0 * g))
    return f, df


def star_state(left, right, g):
    """Pressure and velocity in the star region."""
    rL, vL, PL = left
    rR, vR, PR = right
    cL, cR = math.sqrt(g * PL / rL), math.sqrt(g * PR / rR)
    if 2.0 * (cL + cR) / (g - 1.0) <= vR - vL:
        raise ValueError("the initial states generate a vacuum")
    p = max(1e-12, 0.5 * (PL + PR) - 0.125 * (vR - vL) * (rL + rR) * (cL + cR))
    for _ in range(100):
        fL, dL = _f(p, rL, PL, cL, g)
        fR, dR = _f(p, rR, PR, cR, g)
        p_new = p - (fL + fR + vR - vL) / (dL + dR)
        if p_new < 0.0:
            p_new = 1e-6 * p
        if abs(p_new - p) <= 1e-14 * (p_new + p):
            p = p_new
            break
        p = p_new
    fL, _ = _f(p, rL, PL, cL, g)
    fR, _ = _f(p, rR, PR, cR, g)
    return p, 0.5 * (vL + vR) + 0.5 * (fR - fL)


def solve(x, t, x0, left, right, g):
    """Density, velocity and pressure at positions x (array) and time t > 0."""
    x = np.asarray(x, dtype=float)
    rL, vL, PL = left
    rR, vR, PR = right
    cL, cR = math.sqrt(g * PL / rL), math.sqrt(g * PR / rR)
    ps, vs = star_state(left, right, g)
    gm = (g - 1.0) / (g + 1.0)
    S = (x - x0) / t
    rho = np.empty_like(S)
    v = np.empty_like(S)
    P = np.empty_like(S)
    # Left of the contact.
    if ps > PL:
        rsL = rL * (ps / PL + gm) / (gm * ps / PL + 1.0)
        SL = vL - cL * math.sqrt((g + 1.0) / (2.0 * g) * ps / PL + (g - 1.0) / (2.0 * g))
        heads = (SL, SL)
    else:
        rsL = rL * (ps / PL) ** (1.0 / g)
        csL = cL * (ps / PL) ** ((g - 1.0) / (2.0 * g))
        heads = (vL - cL, vs - csL)
    # Right of the contact.
    if ps > PR:
        rsR = rR * (ps / PR + gm) / (gm * ps / PR + 1.0)
        SR = vR + cR * math.sqrt((g + 1.0) / (2.0 * g) * ps / PR + (g - 1.0) / (2.0 * g))
        tails = (SR, SR)
    else:
        rsR = rR * (ps / PR) ** (1.0 / g)
        csR = cR * (ps / PR) ** ((g - 1.0) / (2.0 * g))
        tails = (vs + csR, vR + cR)
    for i, s in enumerate(S):
        if s <= vs:
            if s <= heads[0]:
                rho[i], v[i], P[i] = rL, vL, PL
            elif s >= heads[1]:
                rho[i], v[i], P[i] = rsL, vs, ps
            else:  # inside the left fan
                c = 2.0 / (g + 1.0) * (cL + 0.5 * (g - 1.0) * (vL - s))
                v[i] = 2.0 / (g + 1.0) * (cL + 0.5 * (g - 1.0) * vL + s)
                rho[i] = rL * (c / cL) ** (2.0 / (g - 1.0))
                P[i] = PL * (c / cL) ** (2.0 * g / (g - 1.0))
        else:
            if s >= tails[1]:
                rho[i], v[i], P[i] = rR, vR, PR
            elif s <= tails[0]:
                rho[i], v[i], P[i] = rsR, vs, ps
            else:  # inside the right fan
                c = 2.0 / (g + 1.0) * (cR - 0.5 * (g - 1.0) * (vR - s))
                v[i] = 2.0 / (g + 1.0) * (-cR + 0.5 * (g - 1.0) * vR + s)
                rho[i] = rR * (c / cR) ** (2.0 / (g - 1.0))
                P[i] = PR * (c / cR) ** (2.0 * g / (g - 1.0))
    return rho, v, P


if __name__ == "__main__":
    # Self-test against Toro's Test 1 (Sod, gamma 1.4): p* = 0.30313, u* = 0.92745.
    p, u = star_state((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), 1.4)
    assert abs(p - 0.30313) < 1e-5 and abs(u - 0.92745) < 1e-5, (p, u)
    print("riemann.py: Toro test 1 p* = %.5f u* = %.5f (expected 0.30313 0.92745)" % (p, u))
