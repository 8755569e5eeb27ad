#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# GiantImpact: the README's main job.  ICs from eoskit planet (impact.yml:
# 1e4 Tillotson iron/granite particles), the run with eoskit sph
# (giant_impact.yml: self-gravity, to t = 4000 s, a snapshot every 500 s),
# the checks (check.py) and a PNG of the collision (plot.py).
#   ./run.sh [--output DIR] [--particles N] [--time-end T] [--frames K]
# Writes into DIR (default: this folder): giant_impact.hdf5 (ICs),
# giant_impact.yml (the run's parameter file), snapshots/giant_impact_*.hdf5,
# statistics.txt, restart/, giant_impact.png, output_*.log.
# Needs a planetary 3D eoskit ($EOSKIT, else on PATH, else ../../build/...).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../tools/common.sh"
require_build planetary 3
out=$here particles= time_end= frames=5
while [ $# -gt 0 ]; do
  case $1 in
    --output) out=$2; shift 2 ;;
    --particles) particles=$2; shift 2 ;;
    --time-end) time_end=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    *) echo "run.sh: unknown option '$1' (--output DIR, --particles N, --time-end T, --frames K)" >&2
       exit 2 ;;
  esac
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$out"
echo "== ICs: eoskit planet $here/impact.yml${particles:+ --particles $particles}"
"$EOSKIT" planet "$here/impact.yml" --output "$out" ${particles:+--particles "$particles"} \
  ${THREADS:+--threads "$THREADS"} | tee output_ics.log
if [ -n "$time_end" ]; then
  sed "s/^  time_end: .*/  time_end:   $time_end/" "$here/giant_impact.yml" >giant_impact.yml
elif [ "$here" != "$out" ]; then
  cp "$here/giant_impact.yml" giant_impact.yml
fi
rm -rf snapshots restart statistics.txt
echo "== run: eoskit sph giant_impact.yml (progress every second)"
"$EOSKIT" sph giant_impact.yml ${THREADS:+--threads "$THREADS"} 2>&1 | tee output_sph.log
echo "== check and plot"
"$PYTHON" "$here/check.py" --ic giant_impact.hdf5 --statistics statistics.txt \
  snapshots/giant_impact_*.hdf5 | tee output_check.log
"$PYTHON" "$here/plot.py" --ic giant_impact.hdf5 --out giant_impact.png --frames "$frames" \
  snapshots/giant_impact_*.hdf5 | tee -a output_check.log
echo "snapshots (SWIFT layout: h5py, swiftsimio): $out/snapshots/"
echo "picture of the collision: $out/giant_impact.png"
