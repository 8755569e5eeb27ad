#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Planar impact: Tillotson granite (101) and SESAME iron (300) slabs at +-500 m/s,
# 3D, N = 20,480 each (2 x 160 x 8 x 8).  ICs, run, Rankine-Hugoniot check, plots.
#   ./run.sh [granite|iron]   (default: both)
# Needs a planetary eoskit (3D); the iron table from EOSKIT_TABLES (default
# ../EoSTables, see ../EoSTables/get_eos_tables.sh).  Writes into this folder.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
require_build planetary 3
which=("$@"); [ ${#which[@]} -eq 0 ] && which=(granite iron)
for m in "${which[@]}"; do
  case $m in
    granite) mat=101 rho0=2680 ;;
    iron) mat=300 rho0=7850 ;;
    *) echo "run.sh: unknown case '$m' (granite or iron)" >&2; exit 2 ;;
  esac
  "$PYTHON" makeIC.py --mat $mat --rho0 $rho0 --u0 0 --v 500 --nx 160 --nt 8 \
    --out planarImpact_$m.hdf5
  "$EOSKIT" sph planarImpact_$m.yml --tables "$TABLES" ${THREADS:+--threads $THREADS} \
    | tee output_$m.log
  "$PYTHON" check.py planarImpact_${m}_0001.hdf5 --tables "$TABLES" \
    --plot PlanarImpact_$m.png | tee check_$m.log
done
