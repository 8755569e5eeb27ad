#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""eoskit planet against WoMa and SEAGen, side by side in one run.

    compare_woma.py --woma DIR --seagen DIR [--eoskit PATH] [--tables DIR]
                    [--sizes 1e5,1e6] [--work DIR] [--parts profiles,particles,orbit]

DIR: folders holding the `woma` and `seagen` packages (their public sources,
fetched outside this repository; see doc/planets.md).  Runs, on the same
inputs and this machine:
  * profiles: WoMa's gen_prof_L2_find_R1_given_M_R at num_prof = 1000, 2000,
    4000, 8000 (its fixed-step Euler integration; bisection tolerance 1e-7)
    and eoskit planet at tolerance 1e-7, 1e-8, 1e-9 (adaptive), for the
    Tillotson Earth-like planet and a SESAME iron/basalt planet: R_1, P_c,
    T_c, rho_c, and the wall time of the profile (WoMa: after a warm-up call
    that compiles its numba functions);
  * particles: eoskit's nested Fibonacci shells and SEAGen's GenSphere (what
    WoMa's ParticlePlanet calls) on the same eoskit profile, placement time,
    and the SPH density error of both against the profile, by layer, from
    the same code (eoskit planet --check-particles);
  * the impact orbit of WoMa's tutorial: woma.impact_pos_vel_b_v_c_r against
    eoskit's (via the impact example's printout).
Prints Markdown tables.  Needs /usr/bin/python3 with numpy, scipy, h5py,
numba (Debian: python3-numba).  Not a test: speeds are measured, not checked.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src",
                                "planet"))
from plot_planet import read_profile  # noqa: E402  (the TSV reader of eoskit planet)

R_E, M_E = 6.371e6, 5.9724e24

CASES = {
    "Tillotson Earth-like": dict(mats=["Til_iron", "Til_granite"], T_rho=["power=2", "power=2"],
                                 P_s=1e5, T_s=500.0, M=M_E, R=R_E),
    "SESAME iron/basalt": dict(mats=["SESAME_iron", "SESAME_basalt"],
                               T_rho=["power=2", "power=2"], P_s=1e5, T_s=500.0, M=M_E, R=R_E),
}


def planet_yml(case, tol, path):
    c = CASES[case]
    with open(path, "w") as f:
        f.write("Planet:\n  name: case\n")
        for k, (m, t) in enumerate(zip(c["mats"], c["T_rho"]), 1):
            f.write(f"  layer_{k}_material: {m}\n  layer_{k}_T_rho: {t}\n")
        f.write(f"  surface_pressure: {c['P_s']}\n  surface_temperature: {c['T_s']}\n")
        f.write(f"  mass: {c['M']}\n  radius: {c['R']}\n  tolerance: {tol}\n")
        f.write("  profile_points: 4000\n  plot: none\n")


def run_eoskit(args, yml, extra=()):
    cmd = [args.eoskit, "planet", yml, "--tables", args.tables, "--no-plot"] + list(extra)
    t0 = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, text=True, cwd=os.path.dirname(yml))
    wall = time.perf_counter() - t0
    if out.returncode != 0:
        sys.exit(f"eoskit failed: {' '.join(cmd)}\n{out.stderr}")
    return out.stdout, wall


def eoskit_profile(args, case, tol, work):
    yml = os.path.join(work, "case.yml")
    planet_yml(case, tol, yml)
    text, wall = run_eoskit(args, yml, ["--particles", "0"])
    s = re.search(r"in (\d+) integrations \((\d+) steps.*\), (\S+) s", text)
    prof = read_profile(os.path.join(work, "case_profile.tsv"))
    with open(os.path.join(work, "case_profile.tsv")) as f:
        R1 = float(re.search(r"# layer 1: outer radius (\S+) m", f.read())[1])
    return dict(R1=R1, P_c=prof["P"][0], T_c=prof["T"][0], rho_c=prof["rho"][0],
                seconds=float(s[3]), wall=wall, integrations=int(s[1]))


def woma_profile(case, num_prof):
    import woma
    c = CASES[case]
    p = woma.Planet(A1_mat_layer=c["mats"], A1_T_rho_type=c["T_rho"], P_s=c["P_s"],
                    T_s=c["T_s"], M=c["M"], R=c["R"], num_prof=num_prof, verbosity=0)
    t0 = time.perf_counter()
    p.gen_prof_L2_find_R1_given_M_R(tol=1e-7, verbosity=0)
    dt = time.perf_counter() - t0
    return dict(R1=p.A1_R_layer[0], P_c=p.P_0, T_c=p.T_0, rho_c=p.rho_0, M=p.M, seconds=dt)


def seagen_ic(profile, N, path):
    """SEAGen on an eoskit profile (radii strictly increasing: the inner row of
    each boundary pair), written as a SWIFT IC."""
    import h5py
    import seagen
    keep = np.concatenate([[True], np.diff(profile["r"]) > 0])
    keep[0] = False  # SEAGen wants the outer radius of each shell, > 0
    r = profile["r"]
    sel = np.nonzero(keep)[0]
    # row i's shell is (r[i-1], r[i]]: take the inner-side row at a boundary
    A1 = {k: profile[k][sel] for k in ("r", "rho", "u", "T", "P", "mat_id")}
    t0 = time.perf_counter()
    s = seagen.GenSphere(int(N), A1["r"], A1["rho"], A1["mat_id"].astype(int), A1["u"],
                         A1["T"], A1["P"], verbosity=0, seed=1)
    dt = time.perf_counter() - t0
    n = len(s.A1_x)
    h = np.cbrt(48 * s.A1_m / (4 / 3 * np.pi * s.A1_rho)) / 2  # WoMa's estimate
    box = 100 * r[-1]
    with h5py.File(path, "w") as f:
        g = f.create_group("Header")
        g.attrs["BoxSize"] = [box] * 3
        g.attrs["NumPart_Total"] = [n, 0, 0, 0, 0, 0]
        g.attrs["NumPart_Total_HighWord"] = [0] * 6
        g.attrs["Flag_Entropy_ICs"] = [0] * 6
        g.attrs["Dimension"] = 3
        g.attrs["NumFilesPerSnapshot"] = 1
        p = f.create_group("PartType0")
        p["Coordinates"] = np.stack([s.A1_x, s.A1_y, s.A1_z], axis=1) + box / 2
        p["Velocities"] = np.zeros((n, 3))
        p["Masses"] = s.A1_m
        p["SmoothingLength"] = h
        p["InternalEnergy"] = s.A1_u
        p["ParticleIDs"] = np.arange(1, n + 1)
        p["MaterialIDs"] = s.A1_mat.astype(np.int32)
    return dt, n, float(np.std(s.A1_m) / np.mean(s.A1_m))


def density_lines(text):
    return re.findall(r"layer (\d) \(MaterialID (\d+)\): all \d+: median (\S+), p95 (\S+); "
                      r"interior \d+: median (\S+), p95 (\S+), bias (\S+)", text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--woma", required=True)
    ap.add_argument("--seagen", required=True, help="folder holding the seagen package")
    ap.add_argument("--eoskit", default="eoskit")
    ap.add_argument("--tables", default=os.environ.get("EOSKIT_TABLE_MIRROR", "."))
    ap.add_argument("--sizes", default="1e5,1e6")
    ap.add_argument("--work", default=None)
    ap.add_argument("--parts", default="profiles,particles,orbit")
    args = ap.parse_args()
    sys.path[:0] = [args.woma, args.seagen]
    work = args.work or tempfile.mkdtemp(prefix="eoskit-woma-")
    os.makedirs(work, exist_ok=True)

    parts = args.parts.split(",")
    if "profiles" in parts:
        profiles(args, work)
    if "particles" in parts:
        particles(args, work)
    if "orbit" in parts:
        args.work_dir = work
        orbit(args)


def profiles(args, work):
    print("## Profiles (same inputs; R_1 given M and R)\n")
    for case in CASES:
        woma_profile(case, 200)  # numba compilation
        print(f"### {case}\n")
        print("| code | resolution | R_1 (m) | P_c (Pa) | T_c (K) | rho_c (kg/m^3) | time (s) |")
        print("|---|---|---|---|---|---|---|")
        for tol in (1e-7, 1e-8, 1e-9):
            e = eoskit_profile(args, case, tol, work)
            print(f"| eoskit | tolerance {tol:g} ({e['integrations']} integrations) | "
                  f"{e['R1']:.10g} | {e['P_c']:.9g} | {e['T_c']:.9g} | {e['rho_c']:.9g} | "
                  f"{e['seconds']:.3g} (process {e['wall']:.3g}) |")
        prev = None
        for n in (1000, 2000, 4000, 8000):
            w = woma_profile(case, n)
            print(f"| WoMa | num_prof {n} (M tweaked to {w['M'] / M_E:.7f} M_E) | {w['R1']:.7g} | "
                  f"{w['P_c']:.7g} | {w['T_c']:.7g} | {w['rho_c']:.7g} | {w['seconds']:.3g} |")
            if prev:  # first order: f(inf) ~ 2 f(2n) - f(n)
                ex = {k: 2 * w[k] - prev[k] for k in ("R1", "P_c", "T_c", "rho_c")}
                last_ex = (n, ex)
            prev = w
        n, ex = last_ex
        print(f"| WoMa | Richardson (first order) from {n // 2} and {n} | {ex['R1']:.7g} | "
              f"{ex['P_c']:.7g} | {ex['T_c']:.7g} | {ex['rho_c']:.7g} | |")
        print()



def particles(args, work):
    print("## Particles (the Tillotson Earth-like profile; SPH density by the same code)\n")
    yml = os.path.join(work, "case.yml")
    planet_yml("Tillotson Earth-like", 1e-8, yml)
    run_eoskit(args, yml, ["--particles", "0"])
    prof = read_profile(os.path.join(work, "case_profile.tsv"))
    print("| method | N | placement (s) | layer | median all | p95 all | median interior | "
          "p95 interior | bias interior |")
    print("|---|---|---|---|---|---|---|---|---|")
    for N in [float(x) for x in args.sizes.split(",")]:
        text, _ = run_eoskit(args, yml, ["--particles", str(int(N)), "--check"])
        t = float(re.search(r"placed in (\S+) s", text)[1])
        for L in density_lines(text):
            print(f"| eoskit shells | {int(N)} | {t:.3g} | {L[0]} ({L[1]}) | {L[2]} | {L[3]} | "
                  f"{L[4]} | {L[5]} | {L[6]} |")
        ic = os.path.join(work, "seagen.hdf5")
        dt, n, spread = seagen_ic(prof, N, ic)
        text, _ = run_eoskit(args, yml, ["--particles", "0", "--check-particles", ic])
        for L in density_lines(text):
            print(f"| SEAGen (mass spread {spread:.1e}) | {n} | {dt:.3g} | {L[0]} ({L[1]}) | "
                  f"{L[2]} | {L[3]} | {L[4]} | {L[5]} | {L[6]} |")
    print()



def orbit(args):
    print("## Impact orbit (WoMa's tutorial: b = sin 45 deg, v_c = v_esc, r = 4 R_E)\n")
    import woma
    M_t, M_i, R_t, R_i = 0.887 * M_E, 0.133 * M_E, 0.96 * R_E, 0.57 * R_E
    G = 6.67408e-11
    v_esc = np.sqrt(2 * G * (M_t + M_i) / (R_t + R_i))
    pos, vel, t = woma.impact_pos_vel_b_v_c_r(np.sin(np.pi / 4), v_esc, 4 * R_E, R_t, R_i, M_t,
                                              M_i, return_t=True)
    print(f"WoMa:   x = {pos} m, v = {vel} m/s, t = {t:.9g} s")
    # eoskit: bodies solved to exactly these M and R (two Tillotson layers, R_1 free).
    yml = os.path.join(args.work_dir, "orbit.yml")
    with open(yml, "w") as f:
        for sec, M, R in (("Target", M_t, R_t), ("Impactor", M_i, R_i)):
            f.write(f"{sec}:\n  name: orbit_{sec.lower()}\n  layer_1_material: Til_iron\n"
                    "  layer_1_T_rho: power=2\n  layer_2_material: Til_granite\n"
                    f"  layer_2_T_rho: power=2\n  surface_pressure: 1e5\n"
                    f"  surface_temperature: 500\n  mass: {M!r}\n  radius: {R!r}\n")
        f.write("Impact:\n  impact_parameter: 0.7071067811865476\n"
                f"  speed_at_contact: 1 v_esc\n  separation: {4 * R_E!r}\n  number: 1000\n")
    text, _ = run_eoskit(args, yml)
    m = re.search(r"x = \((\S+), (\S+), (\S+)\) m, v = \((\S+), (\S+), (\S+)\) m/s, "
                  r"time to contact (\S+) s", text)
    x, v, tt = [float(m[i]) for i in (1, 2, 3)], [float(m[i]) for i in (4, 5, 6)], float(m[7])
    print(f"eoskit: x = {x} m, v = {v} m/s, t = {tt:.9g} s")
    d = np.linalg.norm(np.array(x) - pos) / np.linalg.norm(pos)
    print(f"|dx| / |x| = {d:.2e}, |dv| / |v| = "
          f"{np.linalg.norm(np.array(v) - vel) / np.linalg.norm(vel):.2e}, "
          f"|dt| / t = {abs(tt / t - 1):.2e}")


if __name__ == "__main__":
    main()
