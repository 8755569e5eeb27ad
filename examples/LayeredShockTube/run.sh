#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Layered shock tube, SESAME iron (300) | SESAME water (302), 3D thin tube,
# N = 2 x 128 x 6 x 6 = 9,216.  The run gets a table folder holding ONLY the two
# tables it needs (symlinks), which shows the lazy loading: loading any other
# table would fail.  ICs, run, check, plot.  Needs a planetary 3D eoskit and
# the tables in EOSKIT_TABLES (default ../EoSTables).  Writes into this folder.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
require_build planetary 3
only=$(mktemp -d /tmp/eoskit_layered_tables.XXXXXX)
trap 'rm -rf "$only"' EXIT
for t in SESAME_iron_2140.txt SESAME_water_7154.txt; do ln -s "$(cd "$TABLES" && pwd)/$t" "$only/$t"; done
"$PYTHON" makeIC.py --n 128 --out layered.hdf5
"$EOSKIT" sph layered.yml --tables "$only" ${THREADS:+--threads $THREADS} | tee output.log
"$PYTHON" check.py layered_0001.hdf5 --plot LayeredShockTube.png | tee check.log
