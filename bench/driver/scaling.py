#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The SPH driver's cost as the problem grows (issue 16): particle-updates per
second and peak memory per particle for the Sod 3D tube and the granite planar
impact at N ~ 1e4, 1e5 and 1e6, on each thread count given.

  sod3d   examples/SodShock_3D's ICs (left nx x nt x nt, right half that; the
          example's aspect ratio, nx = 28, 60, 132), its parameter file
  planar  examples/PlanarImpact's granite slabs (2 x nx x nt x nt: nx x nt =
          80 x 8, 174 x 17, 376 x 36), its parameter file

Each run integrates about 20 CFL steps from t = 0 without snapshots; the rate
is the driver's own (N x steps over the integration loop's wall time, the
first density and the IC read not included), the memory the process's peak
resident set (wait4 of the child).  Prints a table, fits
time per update ~ N^s per scene and thread count, and with --plot draws both.
Not a test: the figures are measured, not checked.
Usage: scaling.py --eoskit PATH [--threads 1,2] [--sizes 1e4,1e5,1e6]
                  [--parts sod3d,planar] [--work DIR] [--tsv F] [--plot F]"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
EX = os.path.join(HERE, "..", "..", "examples")
PY = sys.executable

# (nx, nt) per target size, and the CFL step estimate's ingredients.
SOD = {1e4: (28, 18), 1e5: (60, 38), 1e6: (132, 82)}
PLANAR = {1e4: (80, 8), 1e5: (174, 17), 1e6: (376, 36)}


def count(part, nx, nt):
    return nx * nt * nt + (nx // 2) * (nt // 2) ** 2 if part == "sod3d" else 2 * nx * nt * nt


def make_case(part, size, work):
    nx, nt = (SOD if part == "sod3d" else PLANAR)[size]
    d = os.path.join(work, "%s_%d" % (part, count(part, nx, nt)))
    os.makedirs(d, exist_ok=True)
    ic = os.path.join(d, "ic.hdf5")
    if part == "sod3d":
        src = os.path.join(EX, "SodShock_3D", "sodShock.yml")
        if not os.path.exists(ic):
            subprocess.run([PY, os.path.join(EX, "SodShock_3D", "makeIC.py"), "--nx", str(nx),
                            "--nt", str(nt), "--out", ic], check=True, stdout=subprocess.DEVNULL)
        # ~20 steps of 2 CFL gamma h / (2 c_L), h = 1.487 / nx, c_L = 1.29.
        t_end = 20 * 0.2 * 1.936 * 1.487 / nx / 2.58
    else:
        src = os.path.join(EX, "PlanarImpact", "planarImpact_granite.yml")
        if not os.path.exists(ic):
            subprocess.run([PY, os.path.join(EX, "PlanarImpact", "makeIC.py"), "--mat", "101",
                            "--rho0", "2680", "--u0", "0", "--v", "500", "--nx", str(nx),
                            "--nt", str(nt), "--out", ic], check=True, stdout=subprocess.DEVNULL)
        # ~20 steps with v_sig ~ 2 c0 (granite c0 ~ 2.6 km/s), h = 1.2348 / nx.
        t_end = 20 * 0.2 * 1.936 * 1.2348 / nx / 5200.
    text = open(src).read()
    text = re.sub(r"(?m)^(\s*time_end:\s*).*$", r"\g<1>%.6g" % t_end, text)
    text = re.sub(r"(?m)^(\s*file_name:\s*).*$", r"\g<1>ic.hdf5", text)
    params = os.path.join(d, "params.yml")
    open(params, "w").write(text)
    return d, count(part, nx, nt)


def run(eoskit, d, threads, tables):
    cmd = [eoskit, "sph", "params.yml", "--threads", str(threads), "--no-snapshots"]
    if tables:
        cmd += ["--tables", tables]
    with open(os.path.join(d, "out.log"), "w") as out, open(os.path.join(d, "err.log"), "w") as err:
        p = subprocess.Popen(cmd, cwd=d, stdout=out, stderr=err)
        _, status, usage = os.wait4(p.pid, 0)  # this child's own peak resident set
    text = open(os.path.join(d, "out.log")).read()
    if status != 0:
        sys.exit("scaling.py: %s failed in %s:\n%s" % (" ".join(cmd), d,
                 open(os.path.join(d, "err.log")).read()[-2000:]))
    rate = float(re.search(r"particle-updates/s\s*:\s*(\S+)", text).group(1))
    steps = int(re.search(r"steps\s*:\s*(\d+)", text).group(1))
    return rate, steps, usage.ru_maxrss * 1024.


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--eoskit", required=True)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--sizes", default="1e4,1e5,1e6")
    ap.add_argument("--parts", default="sod3d,planar")
    ap.add_argument("--work", default=None)
    ap.add_argument("--tables", default=None)
    ap.add_argument("--tsv", default="driver-scaling.tsv")
    ap.add_argument("--plot", default=None)
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="eoskit_scaling_")
    sizes = sorted(float(s) for s in a.sizes.split(","))
    threads = [int(t) for t in a.threads.split(",")]
    rows = []
    print("| scene | N | threads | steps | particle-updates/s | peak memory | per particle |")
    print("|---|---|---|---|---|---|---|")
    for part in a.parts.split(","):
        for size in sizes:
            d, n = make_case(part, size, work)
            for t in threads:
                rate, steps, peak = run(os.path.abspath(a.eoskit), d, t, a.tables)
                rows.append((part, n, t, steps, rate, peak))
                print("| %s | %d | %d | %d | %.3g | %.0f MiB | %.0f B |"
                      % (part, n, t, steps, rate, peak / 2**20, peak / n), flush=True)
    with open(a.tsv, "w") as f:
        f.write("scene\tN\tthreads\tsteps\tupdates_per_s\tpeak_bytes\n")
        for r in rows:
            f.write("%s\t%d\t%d\t%d\t%.6g\t%.0f\n" % r)
    print()
    for part in a.parts.split(","):
        for t in threads:
            sel = [r for r in rows if r[0] == part and r[2] == t]
            if len(sel) < 2:
                continue
            n = np.array([r[1] for r in sel], float)
            cost = 1. / np.array([r[4] for r in sel])
            s = np.polyfit(np.log(n), np.log(cost), 1)[0]
            mem = np.array([r[5] for r in sel])
            marginal = (mem[-1] - mem[0]) / (n[-1] - n[0])
            print("%s, %d thread(s): time per update ~ N^%.3f over N = %d..%d; "
                  "memory %.0f B per added particle" % (part, t, s, n[0], n[-1], marginal))
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        for part in a.parts.split(","):
            for t in threads:
                sel = [r for r in rows if r[0] == part and r[2] == t]
                n = [r[1] for r in sel]
                ax1.loglog(n, [r[4] for r in sel], "o-", label="%s, %d thread(s)" % (part, t))
                ax2.semilogx(n, [r[5] / r[1] for r in sel], "o-",
                             label="%s, %d thread(s)" % (part, t))
        ax1.set_xlabel("particles N")
        ax1.set_ylabel("particle-updates per second")
        ax1.set_title("eoskit sph: rate against N")
        ax2.set_xlabel("particles N")
        ax2.set_ylabel("peak resident memory / N [bytes]")
        ax2.set_title("memory per particle")
        for ax in (ax1, ax2):
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print("plot: " + a.plot)


if __name__ == "__main__":
    main()
