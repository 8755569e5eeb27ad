#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Square test, quasi-2D in 3D (48 x 48 x 6 = 13,824 particles): a dense square in
# pressure equilibrium should stay put.  ICs, run, check, plot.
#   ./run.sh [--long] [ideal|planetary]   (default: the one(s) this eoskit can run)
# ideal: ideal-gas (or planetary, material 0) gamma 5/3; planetary: a planetary
# build.  --long: the hydro stability run, ~20 sound crossings of the square
# (square_<case>_long.yml, a snapshot about every t_cross) and the time series
# of ../tools/stability.py (SquareTest_<case>_long.png / .tsv); a few minutes
# per case on 2 cores.  Writes into this folder.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
long=
if [ "${1:-}" = --long ]; then long=_long; shift; fi
cases=("$@")
if [ ${#cases[@]} -eq 0 ]; then
  [ "$build_gamma" = 5/3 ] && cases+=(ideal)
  [ "$build_eos" = planetary ] && cases+=(planetary)
fi
for c in "${cases[@]}"; do
  [ "$c" = planetary ] && require_build planetary 3 || require_build "ideal-gas planetary" 3 5/3
  "$PYTHON" makeIC.py --case "$c" --n "${N_SQUARE:-48}" --nz 6 --out square_$c.hdf5
  "$EOSKIT" sph square_$c$long.yml ${THREADS:+--threads $THREADS} | tee output_$c$long.log
  if [ -n "$long" ]; then
    # t_cross: the square's side over its own sound speed.
    "$PYTHON" ../tools/stability.py square_${c}_long_0000.hdf5 --cross 1:0.5 \
      --title "SquareTest $c" --tsv SquareTest_${c}_long.tsv --plot SquareTest_${c}_long.png \
      | tee check_stability_$c.log
    last=$(ls square_${c}_long_[0-9][0-9][0-9][0-9].hdf5 | tail -n 1)
    "$PYTHON" check.py "$last" | tee check_${c}_long.log
  else
    "$PYTHON" check.py square_${c}_0001.hdf5 --plot SquareTest_$c.png | tee check_$c.log
  fi
done
