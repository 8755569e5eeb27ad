#!/usr/bin/env bash
# Square test, quasi-2D in 3D (48 x 48 x 6 = 13,824 particles): a dense square in
# pressure equilibrium should stay put.  ICs, run, check, plot.
#   ./run.sh [ideal|planetary]   (default: the one(s) this eoskit can run)
# ideal: ideal-gas (or planetary, material 0) gamma 5/3; planetary: a planetary
# build.  Writes into this folder.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
cases=("$@")
if [ ${#cases[@]} -eq 0 ]; then
  [ "$build_gamma" = 5/3 ] && cases+=(ideal)
  [ "$build_eos" = planetary ] && cases+=(planetary)
fi
for c in "${cases[@]}"; do
  [ "$c" = planetary ] && require_build planetary 3 || require_build "ideal-gas planetary" 3 5/3
  "$PYTHON" makeIC.py --case "$c" --n 48 --nz 6 --out square_$c.hdf5
  "$EOSKIT" sph square_$c.yml ${THREADS:+--threads $THREADS} | tee output_$c.log
  "$PYTHON" check.py square_${c}_0001.hdf5 --plot SquareTest_$c.png | tee check_$c.log
done
