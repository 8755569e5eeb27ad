# SPDX-License-Identifier: LGPL-3.0-or-later
"""Rankine-Hugoniot shocked state of a material from the SAME EoS as the run
(eoskit eval, through eoskit_eval.py).

For an upstream state (rho0, u0, P0 = P(rho0, u0)) hit by a piston of particle
velocity jump up (a symmetric impact at +-up: the shocked material is at rest
in the centre-of-mass frame), the jump conditions
    mass:      rho0 Us = rho1 (Us - up)
    momentum:  P1 - P0 = rho0 Us up
    energy:    u1 - u0 = (P1 + P0) / 2 (1/rho0 - 1/rho1)
leave one unknown, rho1: P1(rho1) = P0 + rho0 up^2 / (1 - rho0/rho1),
u1(rho1) from the energy equation, and the root of P_eos(rho1, u1) - P1.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import eoskit_eval  # noqa: E402


def shocked_state(mat_id, rho0, u0, up, tables=None, program=None):
    P0 = float(eoskit_eval.pressure(mat_id, rho0, u0, tables=tables, program=program)[0])

    def jump(rho1):
        P1 = P0 + rho0 * up ** 2 / (1.0 - rho0 / rho1)
        u1 = u0 + 0.5 * (P1 + P0) * (1.0 / rho0 - 1.0 / rho1)
        return P1, u1

    def residual(rho1):
        P1, u1 = jump(rho1)
        return eoskit_eval.pressure(mat_id, rho1, u1, tables=tables, program=program) - P1

    # Near rho0 the required P1 is huge (weak-shock limit), at large rho1 the
    # EoS wins: the first sign change from below is the physical root.
    rho1 = eoskit_eval.bracket_root(residual, rho0 * (1.0 + 1e-4), 3.0 * rho0, n=200,
                                    rounds=5)
    P1, u1 = jump(rho1)
    Us = up / (1.0 - rho0 / rho1)
    return {"rho0": rho0, "u0": u0, "P0": P0, "up": up, "rho1": rho1, "P1": P1, "u1": u1,
            "Us": Us, "D": Us - up}


if __name__ == "__main__":
    import argparse
    ap = argparse.ArgumentParser(description="Hugoniot state from eoskit eval")
    ap.add_argument("mat_id", type=int)
    ap.add_argument("rho0", type=float)
    ap.add_argument("u0", type=float)
    ap.add_argument("up", type=float)
    ap.add_argument("--tables")
    a = ap.parse_args()
    s = shocked_state(a.mat_id, a.rho0, a.u0, a.up, tables=a.tables)
    print(" ".join("%s=%.6g" % kv for kv in s.items()))
