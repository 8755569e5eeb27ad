#!/usr/bin/env bash
# Sod shock tube 3D: ICs, run, check (L1 and convergence ladder), plot.
#   ./run.sh            N = 26,244 (72 x 18 x 18 | 36 x 9 x 9)
#   ./run.sh --large    N = 98,784 (112 x 28 x 28 | 56 x 14 x 14)
# Needs eoskit built for 3D with ideal-gas gamma 5/3 or planetary (material 0)
# (EOSKIT=/path/to/eoskit if it is not on PATH); writes into this folder.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
require_build "ideal-gas planetary" 3 5/3
nx=72 nt=18
[ "${1:-}" = "--large" ] && { nx=112 nt=28; }
"$PYTHON" makeIC.py --nx $nx --nt $nt --out sodShock.hdf5
"$EOSKIT" sph sodShock.yml ${THREADS:+--threads $THREADS} | tee output.log
"$PYTHON" check.py --snapshot sodShock_0001.hdf5 --ladder 16,24,32,48 --nt 12 | tee check.log
"$PYTHON" plotSolution.py sodShock_0001.hdf5 SodShock.png
