#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Driver-level error against wall time (issue 5): resolution ladders of the
SPH driver on scenes with known answers.

  sod1d   Sod shock tube 1D, nx = 200 ... 3200 left particles per unit length,
          Wendland C2 and cubic spline kernels (needs a 1D build; one thread)
  sod3d   Sod 3D, nx = 16, 32, 64 (12 x 12 across on the left), both kernels
          (a 3D ideal-gas or planetary build: material 0)
  planar  planar impact at +-500 m/s, Tillotson granite 101 and SESAME iron
          300, 2 x nx x 6 x 6 with nx = 40, 80, 160 (a planetary 3D build)

Error: Sod L1(rho) over 0.5 < x < 1.5 at t = 0.2 (examples/tools/sod.py, the
examples' check); planar impact: the plateau density and pressure against the
Rankine-Hugoniot state of the same EoS (examples/PlanarImpact/check.py, run as
is).  Wall time: the driver's integration loop without snapshot I/O (N steps /
particle-updates per second from its summary); the process wall time is in the
TSV too.  ICs are the examples' (masses corrected for the Wendland C2 lattice
self-contribution); for the cubic spline the masses are rescaled by that
kernel's own factor, measured by a zero-length probe run (the median SPH
density of the left block at t = 0 over the nominal one).

Writes a TSV, a log-log PNG of error against wall time and prints the fitted
slopes: L1 ~ dx^p (order p) and error ~ wall^q.
Usage: ladder.py --eoskit P [--eoskit P2 ...] [--tables DIR] [--work DIR]
                 [--tsv F] [--plot F] [--threads N] [--parts sod1d,sod3d,planar]
                 [--repeats N] [--quick]
       ladder.py --from-tsv FILE [--plot F]   (report and plot an earlier run)"""
import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "..", "examples")
sys.path.insert(0, os.path.join(EXAMPLES, "tools"))
import sod  # noqa: E402
import swift_ic  # noqa: E402

PY = sys.executable
KERNELS = ("wendland_C2", "cubic_spline")


def summary(text):
    """steps, N, loop seconds from the driver's summary block."""
    steps = int(re.search(r"steps\s*:\s*(\d+)", text).group(1))
    n = int(re.search(r"particles\s*:\s*(\d+)", text).group(1))
    ups = float(re.search(r"particle-updates/s\s*:\s*([0-9.eE+-]+)", text).group(1))
    return steps, n, n * steps / ups if ups > 0 else 0.0


REPEATS = 1  # --repeats: the fastest of this many runs (results are bitwise the same)


def run_driver(eoskit, params, cwd, threads, tables=None, repeats=None):
    cmd = [eoskit, "sph", params, "--quiet"]
    if threads:
        cmd += ["--threads", str(threads)]
    if tables:
        cmd += ["--tables", tables]
    best = None
    for _ in range(repeats or REPEATS):
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        if res.returncode != 0:
            sys.stderr.write(res.stdout + res.stderr)
            raise RuntimeError("%s failed in %s" % (" ".join(cmd), cwd))
        steps, n, loop = summary(res.stdout)
        # CPU seconds of the whole process (all threads): less sensitive to other jobs.
        cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
        if best is None or loop < best[2]:
            best = (steps, n, loop, wall, cpu)
    return best


def write_params(src, dst, kernel=None, time_end=None, delta=None):
    text = open(src).read()
    if kernel:
        text = re.sub(r"(\n\s*kernel:\s*)\S+", r"\g<1>" + kernel, text)
        if "kernel:" not in text:
            text = text.replace("\nSPH:\n", "\nSPH:\n  kernel:           %s\n" % kernel)
    if time_end is not None:
        text = re.sub(r"(\n\s*time_end:\s*)\S+", r"\g<1>%.6g" % time_end, text)
        text = re.sub(r"(\n\s*dt_max:\s*)\S+", r"\g<1>%.6g" % time_end, text)
        text = re.sub(r"(\n\s*dt_min:\s*)\S+", r"\g<1>%.6g" % (1e-3 * time_end), text)
    if delta is not None:
        text = re.sub(r"(\n\s*delta_time:\s*)\S+", r"\g<1>%.6g" % delta, text)
    with open(dst, "w") as f:
        f.write(text)


def rescale_masses(path, factor):
    import h5py
    with h5py.File(path, "r+") as f:
        f["PartType0/Masses"][...] *= factor


def sod_run(eoskit, dim, nx, nt, kernel, work, threads):
    d = os.path.join(work, "sod%dd_%s_nx%d" % (dim, kernel, nx))
    os.makedirs(d, exist_ok=True)
    ic = os.path.join(d, "sodShock.hdf5")
    src = os.path.join(EXAMPLES, "SodShock_%dD" % dim, "sodShock.yml")
    F = 1.0
    eta = swift_ic.resolution_eta(src)
    if kernel == "wendland_C2":
        sod.make_ic(ic, nx, nt, dim, eta=eta)
    else:
        # Probe: the t = 0 SPH density of uncorrected masses with this kernel.
        sod.make_ic(ic, nx, nt, dim, mass_correction=False, eta=eta)
        write_params(src, os.path.join(d, "probe.yml"), kernel, time_end=1e-9)
        run_driver(eoskit, "probe.yml", d, threads, repeats=1)
        s0 = swift_ic.read_snapshot(os.path.join(d, "sodShock_0000.hdf5"))
        x = s0["Coordinates"][:, 0]
        F = float(np.median(s0["Densities"][(x > 0.25) & (x < 0.75)]) / sod.LEFT[0])
        rescale_masses(ic, 1.0 / F)
    write_params(src, os.path.join(d, "sod.yml"), kernel)
    steps, n, loop, wall, cpu = run_driver(eoskit, "sod.yml", d, threads)
    e = sod.measure(swift_ic.read_snapshot(os.path.join(d, "sodShock_0001.hdf5")))
    s0 = swift_ic.read_snapshot(os.path.join(d, "sodShock_0000.hdf5"))
    x = s0["Coordinates"][:, 0]
    rho0 = float(np.median(s0["Densities"][(x > 0.25) & (x < 0.75)]) / sod.LEFT[0])
    return {"test": "sod%dd" % dim, "kernel": kernel, "nx": nx, "nt": nt, "N": n,
            "steps": steps, "loop_s": loop, "process_s": wall, "cpu_s": cpu, "error": e["rho"],
            "err_a": e["v"], "err_b": e["P"], "mass_factor": F, "rho0_ratio": rho0}


PLANAR = {"granite": (101, 2680.0, "planarImpact_granite"),
          "iron": (300, 7850.0, "planarImpact_iron")}


def planar_run(eoskit, case, nx, nt, work, threads, tables):
    mat, rho0, base = PLANAR[case]
    d = os.path.join(work, "planar_%s_nx%d" % (case, nx))
    os.makedirs(d, exist_ok=True)
    ex = os.path.join(EXAMPLES, "PlanarImpact")
    subprocess.run([PY, os.path.join(ex, "makeIC.py"), "--mat", str(mat), "--rho0", str(rho0),
                    "--u0", "0", "--v", "500", "--nx", str(nx), "--nt", str(nt),
                    "--out", base + ".hdf5"], cwd=d, check=True, capture_output=True)
    write_params(os.path.join(ex, base + ".yml"), os.path.join(d, "p.yml"))
    steps, n, loop, wall, cpu = run_driver(eoskit, "p.yml", d, threads, tables)
    env = dict(os.environ, EOSKIT=eoskit)
    cmd = [PY, os.path.join(ex, "check.py"), base + "_0001.hdf5", "--max-error", "1e9"]
    if tables:
        cmd += ["--tables", tables]
    res = subprocess.run(cmd, cwd=d, capture_output=True, text=True, env=env)
    # Relative errors from check.py's 6-digit values (its percentages have 2 decimals).
    rh = re.search(r"rho1 = (\S+) kg/m\^3, P1 = (\S+) Pa", res.stdout)
    pl = re.search(r"plateau .*: rho = (\S+) \(.*\), P = (\S+) \(", res.stdout)
    if res.returncode != 0 or not rh or not pl:
        sys.stderr.write(res.stdout + res.stderr)
        raise RuntimeError("PlanarImpact check failed in %s" % d)
    e_rho = float(pl.group(1)) / float(rh.group(1)) - 1.0
    e_P = float(pl.group(2)) / float(rh.group(2)) - 1.0
    s0 = swift_ic.read_snapshot(os.path.join(d, base + "_0000.hdf5"))
    return {"test": "planar_" + case, "kernel": "wendland_C2", "nx": nx, "nt": nt, "N": n,
            "steps": steps, "loop_s": loop, "process_s": wall, "cpu_s": cpu,
            "error": max(abs(e_rho), abs(e_P)), "err_a": e_rho, "err_b": e_P,
            "mass_factor": 1.0, "rho0_ratio": float(np.median(s0["Densities"]) / rho0)}


COLS = ["test", "kernel", "nx", "nt", "N", "steps", "loop_s", "process_s", "cpu_s", "threads",
        "error",
        "err_a", "err_b", "mass_factor", "rho0_ratio"]
NOTE = {"sod1d": "L1(rho); err_a = L1(v), err_b = L1(P)",
        "sod3d": "L1(rho); err_a = L1(v), err_b = L1(P)",
        "planar": "max(|e_rho|, |e_P|) of the plateau; err_a = e_rho, err_b = e_P"}


def read_tsv(path):
    rows = []
    with open(path) as f:
        lines = [l.rstrip("\n") for l in f if not l.startswith("#")]
    cols = lines[0].split("\t")
    for line in lines[1:]:
        r = dict(zip(cols, line.split("\t")))
        for k in r:
            if k not in ("test", "kernel"):
                r[k] = float(r[k]) if "." in r[k] or "e" in r[k] else int(r[k])
        rows.append(r)
    return rows


def fit(x, y):
    return float(np.polyfit(np.log(np.asarray(x, float)), np.log(np.asarray(y, float)), 1)[0])


def series(rows):
    out = {}
    for r in rows:
        out.setdefault((r["test"], r["kernel"]), []).append(r)
    return out


def report(rows):
    print("%-16s %-13s %6s %7s %6s %9s %9s %9s %10s %10s %10s" % (
        "test", "kernel", "nx", "N", "steps", "loop_s", "process_s", "cpu_s", "error", "err_a",
        "err_b"))
    for r in rows:
        print("%-16s %-13s %6d %7d %6d %9.3f %9.3f %9.3f %10.4g %10.4g %10.4g" % (
            r["test"], r["kernel"], r["nx"], r["N"], r["steps"], r["loop_s"], r["process_s"],
            r["cpu_s"], r["error"], r["err_a"], r["err_b"]))
    print("Fitted slopes (least squares in log-log):")
    for (test, kernel), rs in series(rows).items():
        if len(rs) < 2:
            continue
        nx = [r["nx"] for r in rs]
        err = [r["error"] for r in rs]
        p = -fit(nx, err)  # err ~ dx^p, dx ~ 1 / nx
        q = fit([max(r["loop_s"], 1e-6) for r in rs], err)
        c = fit(nx, [max(r["loop_s"], 1e-6) for r in rs])
        qc = fit([max(r["cpu_s"], 1e-6) for r in rs], err)
        qu = fit([r["N"] * r["steps"] for r in rs], err)
        print("  %-16s %-13s error ~ dx^%.3f, ~ wall^%.3f (wall ~ nx^%.2f), ~ cpu^%.3f, "
              "~ (N steps)^%.3f, nx %s" % (test, kernel, p, q, c, qc, qu,
                                             ",".join(str(n) for n in nx)))
        if test.startswith("planar"):
            for key, name in (("err_a", "rho"), ("err_b", "P")):
                e = [max(abs(r[key]), 1e-12) for r in rs]
                print("  %-16s %-13s   |e_%s| ~ dx^%.3f, ~ wall^%.3f" % (
                    "", "", name, -fit(nx, e), fit([max(r["loop_s"], 1e-6) for r in rs], e)))


def plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(14, 6), sharey=True)
    marker = {"wendland_C2": "o", "cubic_spline": "s"}
    colour = {"sod1d": "C0", "sod3d": "C1", "planar_granite": "C2", "planar_iron": "C3"}
    for ax, key, xlabel in ((axes[0], "loop_s", "wall time of the integration loop (s)"),
                            (axes[1], "cpu_s", "CPU time of the eoskit sph process (s)")):
        for (test, kernel), rs in series(rows).items():
            t = [max(r[key], 1e-3) for r in rs]
            ls = "-" if kernel == "wendland_C2" else "--"
            if test.startswith("planar"):
                ax.loglog(t, [abs(r["err_a"]) for r in rs], marker="^", ls=ls,
                          color=colour[test], label="%s |e_rho|" % test)
                ax.loglog(t, [abs(r["err_b"]) for r in rs], marker="v", ls=":",
                          color=colour[test], label="%s |e_P|" % test)
                ys = [abs(r["err_b"]) for r in rs]
            else:
                ys = [r["error"] for r in rs]
                ax.loglog(t, ys, marker=marker[kernel], ls=ls, color=colour[test],
                          label="%s L1(rho), %s" % (test, kernel))
            for r, x, y in zip(rs, t, ys):
                ax.annotate(str(r["nx"]), (x, y), fontsize=6, textcoords="offset points",
                            xytext=(3, 3))
        ax.set_xlabel(xlabel)
        ax.grid(which="both", alpha=0.3)
    axes[0].set_ylabel("error (Sod: L1(rho); planar impact: relative plateau error)")
    axes[0].legend(fontsize=7)
    fig.suptitle("eoskit sph: error against run time over resolution ladders (labels: nx)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print("wrote %s" % png)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--eoskit", action="append", default=[],
                    help="an eoskit program (repeat for several builds: a 1D one runs Sod "
                    "1D, a 3D one Sod 3D, a planetary 3D one also the planar impact)")
    ap.add_argument("--tables", help="table folder (SESAME_iron_2140.txt)")
    ap.add_argument("--work", help="keep the runs here (default: a temporary folder)")
    ap.add_argument("--tsv", default="benchmarks-driver.tsv")
    ap.add_argument("--plot", default="benchmarks-driver.png")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--parts", default="sod1d,sod3d,planar")
    ap.add_argument("--quick", action="store_true", help="two small rungs per ladder (a smoke "
                    "test of the script, not the benchmark)")
    ap.add_argument("--from-tsv", help="no runs: report and plot the rows of this TSV")
    ap.add_argument("--repeats", type=int, default=1,
                    help="run each rung this many times and keep the fastest")
    args = ap.parse_args()
    global REPEATS
    REPEATS = max(1, args.repeats)
    if args.from_tsv:
        rows = read_tsv(args.from_tsv)
        report(rows)
        plot(rows, args.plot)
        return 0
    parts = args.parts.split(",")
    work = args.work or tempfile.mkdtemp(prefix="eoskit_ladder_")
    os.makedirs(work, exist_ok=True)
    rows = []
    t_start = time.perf_counter()

    builds = {}  # (eos, dim) -> program; the first given wins
    for prog in args.eoskit:
        out = subprocess.run([prog, "info"], capture_output=True, text=True).stdout
        eos = re.search(r"Equation of state: (\S+)", out)
        dim = re.search(r"Hydro dimension: (\d)", out)
        if eos and dim:
            builds.setdefault((eos.group(1), int(dim.group(1))), prog)

    def pick(dim, eos_list):
        for e in eos_list:
            if (e, dim) in builds:
                return builds[(e, dim)]
        return None

    def add(r, threads=None):
        r["threads"] = threads or args.threads
        rows.append(r)
        print("  %-15s %-13s nx %5d  N %7d  %6d steps  %8.2f s  error %.4g" % (
            r["test"], r["kernel"], r["nx"], r["N"], r["steps"], r["loop_s"], r["error"]),
            flush=True)

    try:
        gas = ("ideal-gas", "planetary")  # Sod: material 0, gamma 5/3
        if "sod1d" in parts:
            prog = pick(1, gas)
            if not prog:
                print("sod1d: skipped (no --eoskit of a 1D ideal-gas or planetary build)")
            else:
                # One thread: 1D runs of a few thousand particles are slower on two
                # (the fork costs more than the work; worse on a shared machine).
                for k in KERNELS:
                    for nx in ([200, 400] if args.quick else [200, 400, 800, 1600, 3200]):
                        add(sod_run(prog, 1, nx, 0, k, work, 1), 1)
        if "sod3d" in parts:
            prog = pick(3, gas)
            if not prog:
                print("sod3d: skipped (no --eoskit of a 3D ideal-gas or planetary build)")
            else:
                for k in KERNELS:
                    for nx in ([16, 24] if args.quick else [16, 32, 64]):
                        add(sod_run(prog, 3, nx, 12, k, work, args.threads))
        if "planar" in parts:
            prog = pick(3, ("planetary",))
            if not prog:
                print("planar: skipped (no --eoskit of a planetary 3D build)")
            else:
                cases = ["granite"]
                if args.tables and os.path.isfile(os.path.join(args.tables,
                                                               "SESAME_iron_2140.txt")):
                    cases.append("iron")
                else:
                    print("planar iron: skipped (no SESAME_iron_2140.txt in --tables)")
                for c in cases:
                    for nx in ([40, 60] if args.quick else [40, 80, 160]):
                        add(planar_run(prog, c, nx, 6, work, args.threads, args.tables))
    finally:
        if not args.work:
            shutil.rmtree(work, ignore_errors=True)
    if not rows:
        print("ladder: nothing ran")
        return 77
    with open(args.tsv, "w") as f:
        f.write("# eoskit sph driver ladders; error: " + "; ".join(
            "%s %s" % kv for kv in NOTE.items()) + "; loop_s: integration loop without "
            "snapshot I/O; process_s: the whole eoskit sph process; cpu_s: its CPU time (all "
            "threads); mass_factor: the cubic "
            "spline probe's factor (masses divided by it; 1: the examples' Wendland C2 "
            "correction only); rho0_ratio: median t = 0 SPH density of the bulk over the "
            "nominal one\n")
        f.write("\t".join(COLS) + "\n")
        for r in rows:
            f.write("\t".join(("%.6g" % r[c]) if isinstance(r[c], float) else str(r[c])
                              for c in COLS) + "\n")
    print("wrote %s (%d runs, %.0f s in all)" % (args.tsv, len(rows),
                                                time.perf_counter() - t_start))
    report(rows)
    plot(rows, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
