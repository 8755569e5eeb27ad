#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Sod shock tube 1D: ICs (N = 900: 800 | 100), run, check (L1 and a
# convergence ladder nx = 200 ... 1600), plot.  Needs eoskit built with
# --with-hydro-dimension=1 and ideal-gas gamma 5/3 or planetary (material 0)
# (EOSKIT=/path/to/eoskit if it is not on PATH); writes into this folder.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
require_build "ideal-gas planetary" 1 5/3
"$PYTHON" makeIC.py --nx 800 --out sodShock.hdf5
"$EOSKIT" sph sodShock.yml ${THREADS:+--threads $THREADS} | tee output.log
"$PYTHON" check.py --snapshot sodShock_0001.hdf5 --ladder 200,400,800,1600 | tee check.log
"$PYTHON" plotSolution.py sodShock_0001.hdf5 SodShock.png
