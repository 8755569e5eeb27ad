# SPDX-License-Identifier: LGPL-3.0-or-later
"""Check of the Sod examples: L1 errors of a snapshot against the exact
solution and the convergence slope over a resolution ladder that this script
runs itself (eoskit sph on small ICs in a temporary folder).

Prints one 'L1(rho) = ...' line per run and 'slope = ...'; exits 1 if a
threshold given on the command line is missed."""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sod  # noqa: E402
import swift_ic  # noqa: E402


def run_one(eoskit, params, nx, nt, dim, workdir, threads):
    """Makes ICs of resolution nx, runs them to t = 0.2, returns (N, L1 dict)."""
    d = os.path.join(workdir, "nx%d" % nx)
    os.makedirs(d, exist_ok=True)
    n = sod.make_ic(os.path.join(d, "sodShock.hdf5"), nx, nt, dim,
                    eta=swift_ic.resolution_eta(params))
    cmd = [eoskit, "sph", os.path.abspath(params), "--quiet", "--output", d]
    if threads:
        cmd += ["--threads", str(threads)]
    res = subprocess.run(cmd, cwd=d, capture_output=True, text=True)
    if res.returncode != 0:
        sys.stderr.write(res.stdout + res.stderr)
        raise RuntimeError("eoskit sph failed for nx = %d" % nx)
    snap = swift_ic.read_snapshot(os.path.join(d, "sodShock_0001.hdf5"))
    return n, sod.measure(snap)


def main(dim, default_nt):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--snapshot", help="snapshot at t = 0.2 to measure")
    ap.add_argument("--ladder", default="",
                    help="comma-separated left resolutions nx to run and fit (e.g. 16,24,32)")
    ap.add_argument("--nt", type=int, default=default_nt,
                    help="left cells across the tube for the ladder runs")
    ap.add_argument("--params", default=os.path.join(os.getcwd(), "sodShock.yml"))
    ap.add_argument("--eoskit", default=os.environ.get("EOSKIT", "eoskit"))
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--max-l1", type=float, default=None,
                    help="fail if L1(rho) of --snapshot (or the finest ladder run) is larger")
    ap.add_argument("--min-slope", type=float, default=None,
                    help="fail if the fitted order p (L1 ~ dx^p) is smaller")
    ap.add_argument("--keep", help="keep the ladder runs in this folder")
    args = ap.parse_args()
    ok = True
    worst = None
    if args.snapshot:
        snap = swift_ic.read_snapshot(args.snapshot)
        e = sod.measure(snap)
        n = len(snap["Masses"])
        print("Sod %dD: N = %d, t = %.4g: L1(rho) = %.4g  L1(v) = %.4g  L1(P) = %.4g "
              "(%d particles in %.1f < x < %.1f)"
              % (dim, n, snap["time"], e["rho"], e["v"], e["P"], e["n"], *sod.L1_REGION))
        worst = e["rho"]
    if args.ladder:
        nxs = [int(s) for s in args.ladder.split(",") if s]
        work = args.keep or tempfile.mkdtemp(prefix="eoskit_sod_")
        try:
            errs = []
            for nx in nxs:
                n, e = run_one(args.eoskit, args.params, nx, args.nt, dim, work, args.threads)
                errs.append(e["rho"])
                print("Sod %dD ladder: nx = %d, N = %d: L1(rho) = %.4g  L1(v) = %.4g  "
                      "L1(P) = %.4g" % (dim, nx, n, e["rho"], e["v"], e["P"]))
            if worst is None:
                worst = errs[-1]
            if len(nxs) >= 2:
                p = sod.fit_slope(nxs, errs)
                print("Sod %dD convergence: L1(rho) ~ dx^%.3f over nx = %s (N ~ nx^%d: "
                      "L1 ~ N^%.3f)" % (dim, p, args.ladder, dim, -p / dim))
                if args.min_slope is not None and not p >= args.min_slope:
                    print("FAILED: order %.3f < %.3f" % (p, args.min_slope))
                    ok = False
        finally:
            if not args.keep:
                shutil.rmtree(work, ignore_errors=True)
    if args.max_l1 is not None and worst is not None and not worst <= args.max_l1:
        print("FAILED: L1(rho) = %.4g > %.4g" % (worst, args.max_l1))
        ok = False
    return 0 if ok else 1
