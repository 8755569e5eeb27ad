#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""eoskit.pressure against a pure-NumPy Tillotson and WoMa's numba functions,
side by side in one run.

    tillotson_speed.py [--woma DIR] [--n 1e6] [--rounds 7] [--material 101]

DIR (or $WOMA_PATH): the folder holding WoMa's public `woma` package (its
source, fetched outside this tree; nothing of it is copied here).  Without
it, WoMa's rows are skipped and the script says so.

The same n Tillotson states (rho, u) of one material, log-uniform over the
cold, hybrid and hot branches (rho in [0.1, 3] rho_0, u in [1e4, 1e8] J/kg),
go through:
  * eoskit.pressure(rho, u, id) on float32 arrays: eoskit's batch API, on 1
    thread and on every core (eoskit.set_num_threads);
  * tillotson_numpy(): the Tillotson equations (Tillotson 1962, Melosh 1989;
    the form and constants of SWIFT's tillotson.h for MaterialIDs 100-103,
    which eoskit and WoMa use) as whole-array NumPy expressions, in float64
    and in float32;
  * WoMa: woma.eos.eos.A1_P_u_rho (its array function: a numba loop over its
    per-state dispatcher) and woma.eos.tillotson.P_u_rho in a numba loop of
    this script (WoMa's Tillotson alone), both in float64, after one warm-up
    call that compiles them.
Rounds are interleaved (every method once per round, in turn) and each
method's best and median round are printed, with its ratio to eoskit on
one thread, and how its pressures differ from eoskit's: the median
relative difference (where |P| > 1 Pa: eoskit's floor is SWIFT's P_min =
0.01 Pa, WoMa's 0), and the largest difference relative to the size of the
terms P sums (a rho u, b rho u / w, A mu, B mu^2: where they cancel, float32
and float64 differ by ~1e-7 of them).  The load average before and after says how busy the machine
was.  Needs /usr/bin/python3 with numpy (numba for WoMa) and the eoskit
module (planetary build).  Not a test: speeds are measured, not checked.
"""
import argparse
import os
import sys
import time
import types

import numpy as np

# SWIFT's Tillotson constants (tillotson.h; eoskit's presets are the same):
# rho_0, a, b, A, B, u_0, u_iv, u_cv, alpha, beta, eta_min, eta_zero, P_min.
TILLOTSON = {
    100: (7800., 0.5, 1.5, 1.28e11, 1.05e11, 9.5e6, 2.4e6, 8.67e6, 5., 5., 0., 0., 0.01),
    101: (2680., 0.5, 1.3, 1.8e10, 1.8e10, 1.6e7, 3.5e6, 1.8e7, 5., 5., 0., 0., 0.01),
    102: (998., 0.7, 0.15, 2.18e9, 1.325e10, 7.0e6, 4.19e5, 2.69e6, 10., 5., 0.925, 0.875,
          0.01),
    103: (2700., 0.5, 1.5, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 1.82e7, 5., 5., 0., 0., 0.01),
}


def tillotson_numpy(rho, u, c, dtype=np.float64):
    """P(rho, u) of the Tillotson EoS over arrays:
        eta = rho / rho_0, mu = eta - 1, nu = 1 / eta - 1, w = u / (u_0 eta^2) + 1
        P_c = (a + b / w) rho u + A mu + B mu^2  (taper (eta - eta_zero) /
              (eta_min - eta_zero) for eta_zero < eta < eta_min, 0 below eta_zero)
        P_e = a rho u + (b rho u / w + A mu exp(-beta nu)) exp(-alpha nu^2)
        P = P_c if eta >= 1 or u < u_iv; P_e if eta < 1 and u > u_cv;
            else ((u - u_iv) P_e + (u_cv - u) P_c) / (u_cv - u_iv);
        P = max(P, P_min)."""
    rho_0, a, b, A, B, u_0, u_iv, u_cv, alpha, beta, eta_min, eta_zero, P_min = \
        (dtype(x) for x in c)
    rho = rho.astype(dtype, copy=False)
    u = u.astype(dtype, copy=False)
    eta = rho / rho_0
    mu = eta - 1
    nu = 1 / eta - 1
    w = u / (u_0 * eta * eta) + 1
    rho_u = rho * u
    P_c = (a + b / w) * rho_u + A * mu + B * mu * mu
    if eta_zero > 0 or eta_min > 0:
        taper = np.clip((eta - eta_zero) / (eta_min - eta_zero), 0, 1)
        P_c = np.where(eta < eta_min, P_c * taper, P_c)
    P_e = a * rho_u + (b * rho_u / w + A * mu * np.exp(-beta * nu)) * np.exp(-alpha * nu * nu)
    P_h = ((u - u_iv) * P_e + (u_cv - u) * P_c) / (u_cv - u_iv)
    cold = (eta >= 1) | (u < u_iv)
    hot = (eta < 1) & (u > u_cv)
    P = np.where(cold, P_c, np.where(hot, P_e, P_h))
    return np.maximum(P, P_min)


def import_woma(path):
    """WoMa's EoS modules from `path` without running woma/__init__.py (it
    imports all of WoMa, SEAGen included; the EoS modules need numba only).
    Returns (woma.eos.eos, woma.eos.tillotson) or raises ImportError."""
    pkg_dir = os.path.join(path, "woma")
    if not os.path.isfile(os.path.join(pkg_dir, "eos", "tillotson.py")):
        raise ImportError("no woma/eos/tillotson.py under %s" % path)
    pkg = types.ModuleType("woma")
    pkg.__path__ = [pkg_dir]
    sys.modules["woma"] = pkg
    import woma.eos.eos as eos
    import woma.eos.tillotson as til
    return eos, til


def timed(f):
    t = time.perf_counter()
    out = f()
    return time.perf_counter() - t, out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--woma", default=os.environ.get("WOMA_PATH"),
                    help="folder holding the woma package (default $WOMA_PATH)")
    ap.add_argument("--n", type=float, default=1e6)
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--material", type=int, default=101, choices=sorted(TILLOTSON))
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args(argv)

    import eoskit
    if not eoskit.PLANETARY:
        sys.exit("tillotson_speed.py: needs the planetary build of eoskit")
    n, mid = int(a.n), a.material
    c = TILLOTSON[mid]
    g = np.random.default_rng(a.seed)
    rho = (c[0] * np.exp(g.uniform(np.log(0.1), np.log(3.), n))).astype(np.float32)
    u = np.exp(g.uniform(np.log(1e4), np.log(1e8), n)).astype(np.float32)
    rho64, u64 = rho.astype(np.float64), u.astype(np.float64)
    ids64 = np.full(n, mid, np.int64)

    load0 = os.getloadavg()
    eoskit.init(materials=[mid])
    cores = eoskit.get_num_threads()

    def eoskit_on(threads):
        def f():
            eoskit.set_num_threads(threads)
            return eoskit.pressure(rho, u, mid)
        return f

    methods = [("eoskit.pressure, float32, 1 thread", eoskit_on(1)),
               ("eoskit.pressure, float32, %d threads" % cores, eoskit_on(0)),
               ("NumPy Tillotson, float64", lambda: tillotson_numpy(rho64, u64, c)),
               ("NumPy Tillotson, float32",
                lambda: tillotson_numpy(rho, u, c, np.float32))]
    woma_note = None
    if not a.woma:
        woma_note = "WoMa: not given (--woma DIR or WOMA_PATH): its rows are skipped"
    else:
        try:
            t0 = time.perf_counter()
            w_eos, w_til = import_woma(a.woma)
            from numba import njit

            P_one = w_til.P_u_rho

            @njit
            def woma_tillotson_loop(u_, rho_, mat_id):
                out = np.empty_like(u_)
                for i in range(u_.size):
                    out[i] = P_one(u_[i], rho_[i], mat_id)
                return out
            # Warm-up calls compile the numba functions (not timed below).
            w_eos.A1_P_u_rho(u64[:10], rho64[:10], ids64[:10])
            woma_tillotson_loop(u64[:10], rho64[:10], mid)
            woma_note = "WoMa from %s (numba compilation %.1f s, not timed)" % (
                a.woma, time.perf_counter() - t0)
            methods += [("WoMa A1_P_u_rho (numba), float64",
                         lambda: w_eos.A1_P_u_rho(u64, rho64, ids64)),
                        ("WoMa tillotson.P_u_rho in a numba loop, float64",
                         lambda: woma_tillotson_loop(u64, rho64, mid))]
        except ImportError as e:
            woma_note = "WoMa: cannot import it from %s (%s): its rows are skipped" % (a.woma, e)

    times = {name: [] for name, _ in methods}
    results = {}
    for _ in range(a.rounds):
        for name, f in methods:
            dt, out = timed(f)
            times[name].append(dt)
            results[name] = out
    eoskit.set_num_threads(0)
    load1 = os.getloadavg()

    ref_name = methods[0][0]
    ref = np.asarray(results[ref_name], np.float64)
    ref_best = min(times[ref_name])
    print("# %d states of MaterialID %d (Tillotson %s), rho in [0.1, 3] rho_0, u in "
          "[1e4, 1e8] J/kg; %d interleaved rounds" % (n, mid, {100: "iron", 101: "granite",
                                                              102: "water", 103: "basalt"}[mid],
                                                      a.rounds))
    print("# load average before %.2f %.2f %.2f, after %.2f %.2f %.2f (1, 5, 15 min); %d cores"
          % (load0 + load1 + (os.cpu_count(),)))
    print("# " + woma_note)
    print()
    # The size of the terms P is a sum of: where they cancel (P near 0), a
    # float32 result differs from a float64 one by ~1e-7 of them, not of P.
    eta = rho64 / c[0]
    mu = eta - 1
    scale = (c[1] + c[2]) * rho64 * u64 + c[3] * np.abs(mu) + c[4] * mu * mu
    print("| method | best ns/state | median ns/state | best / eoskit 1 thread | "
          "median rel. diff. from eoskit | max abs. diff. / term size |")
    print("|---|---|---|---|---|---|")
    for name, _ in methods:
        t = sorted(times[name])
        P = np.asarray(results[name], np.float64)
        sel = (np.abs(ref) > 1) & (np.abs(P) > 1)
        med = np.median(np.abs(P[sel] / ref[sel] - 1)) if sel.any() else float("nan")
        worst = np.max(np.abs(P - ref) / np.maximum(scale, 1.))
        print("| %s | %.2f | %.2f | %.2f | %.1e | %.1e |" % (
            name, 1e9 * t[0] / n, 1e9 * t[len(t) // 2] / n, t[0] / ref_best, med, worst))
    return 0


if __name__ == "__main__":
    sys.exit(main())
