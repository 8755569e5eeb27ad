#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Settled slab: Tillotson granite (101) on Tillotson iron (100) at P0 = 100 MPa, layers along
# x, periodic in every direction, 3D, 64 x 8 x 8 = 4,096 particles.  ICs, settling rounds,
# the stability run, its time series (../tools/stability.py) and plot.
#   ./run.sh [--long]
# Settling: SETTLE rounds (default 2) of one t_cross each, every one restarted at rest
# (makeIC.py --from).  Then slab.yml (10 t_cross) or, with --long, slab_long.yml
# (~20 t_cross).  Needs a planetary eoskit (3D).  Writes into this folder.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
require_build planetary 3
params=slab.yml
if [ "${1:-}" = --long ]; then params=slab_long.yml; shift; fi
base=${params%.yml}
"$PYTHON" makeIC.py --layers 100:7800:0.5,101:2680:0.5 --P0 1e8 --nx 64 --nt 8 --out slab_in.hdf5
for r in $(seq 1 "${SETTLE:-2}"); do
  "$EOSKIT" sph slab_settle.yml --quiet ${THREADS:+--threads $THREADS} | tee output_settle_$r.log
  "$PYTHON" makeIC.py --from slab_settle_0001.hdf5 --out slab_in.hdf5
done
"$EOSKIT" sph $params ${THREADS:+--threads $THREADS} | tee output_$base.log
# t_cross: the granite layer (component 1, 0.5 m) over its sound speed.
"$PYTHON" ../tools/stability.py ${base}_0000.hdf5 --cross 1:0.5 --title "SettledSlab" \
  --tsv SettledSlab_$base.tsv --plot SettledSlab_$base.png | tee check_stability_$base.log
