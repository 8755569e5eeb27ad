#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Sod shock tube 3D: ICs, run, check (L1 and convergence ladder), plot.
#   ./run.sh            N = 24,624 (38 x 24 x 24 | 19 x 12 x 12)
#   ./run.sh --large    N = 99,792 (154 x 24 x 24 | 77 x 12 x 12)
# (the sizes of SWIFT's reference runs: L1(rho) 0.016 and 0.012)
# Needs eoskit built for 3D with ideal-gas gamma 5/3 or planetary (material 0)
# (EOSKIT=/path/to/eoskit if it is not on PATH); writes into this folder.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
require_build "ideal-gas planetary" 3 5/3
nx=38 nt=24
[ "${1:-}" = "--large" ] && { nx=154 nt=24; }
"$PYTHON" makeIC.py --nx $nx --nt $nt --out sodShock.hdf5
"$EOSKIT" sph sodShock.yml ${THREADS:+--threads $THREADS} | tee output.log
"$PYTHON" check.py --snapshot sodShock_0001.hdf5 --ladder 16,24,32,48,64 --nt 12 | tee check.log
"$PYTHON" plotSolution.py sodShock_0001.hdf5 SodShock.png
