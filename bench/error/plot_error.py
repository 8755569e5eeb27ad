#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Plots of bench/error/error_bench.cpp's TSV: one PNG per family, error
(95th percentile of the relative error, log) against ns per call (log), one
marker per method, one colour per function (P, c_s, T), one point per
material.  Reference methods (no error of their own) are drawn at the
bottom edge.

    /usr/bin/python3 bench/error/plot_error.py benchmarks-error.tsv OUTDIR [--stat err_p95]
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
COLOURS = {"P": "tab:blue", "c_s": "tab:orange", "T": "tab:green"}


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    stat = "err_p95"
    if "--stat" in sys.argv:
        stat = sys.argv[sys.argv.index("--stat") + 1]
        args = [a for a in args if a != stat]
    if len(args) != 2:
        sys.exit(__doc__)
    tsv, outdir = args
    with open(tsv) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    os.makedirs(outdir, exist_ok=True)
    for fam in sorted({r["family"] for r in rows}):
        fr = [r for r in rows if r["family"] == fam]
        methods = list(dict.fromkeys(r["method"] for r in fr))
        vals = [float(r[stat]) for r in fr if r[stat] not in ("nan", "") and float(r[stat]) > 0]
        floor = 10 ** math.floor(math.log10(min(vals))) / 10 if vals else 1e-9
        fig, ax = plt.subplots(figsize=(7.5, 5.2))
        for mi, m in enumerate(methods):
            for fn, col in COLOURS.items():
                pts = [r for r in fr if r["method"] == m and r["function"] == fn]
                if not pts:
                    continue
                x = [float(r["ns_per_call"]) for r in pts]
                y = []
                for r in pts:
                    v = r[stat]
                    y.append(floor if v in ("nan", "") or float(v) <= 0 else float(v))
                ax.scatter(x, y, marker=MARKERS[mi % len(MARKERS)], c=col, s=36, alpha=0.8,
                           edgecolors="k", linewidths=0.4)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("ns per call (median, in-cache random states)")
        ax.set_ylabel(f"relative error ({stat.replace('err_', '')}); reference rows at bottom")
        ax.set_title(f"eoskit run time against error: {fam}")
        ax.grid(True, which="both", alpha=0.3)
        handles = [plt.Line2D([], [], marker=MARKERS[i % len(MARKERS)], ls="", c="grey",
                              mec="k", label=m) for i, m in enumerate(methods)]
        handles += [plt.Line2D([], [], marker="o", ls="", c=c, mec="k", label=fn)
                    for fn, c in COLOURS.items()]
        ax.legend(handles=handles, fontsize=7, loc="best")
        fig.tight_layout()
        suffix = "" if stat == "err_p95" else "-" + stat.replace("err_", "")
        out = os.path.join(outdir, f"benchmarks-error-{fam}{suffix}.png")
        fig.savefig(out, dpi=110)
        plt.close(fig)
        print(out)


if __name__ == "__main__":
    main()
