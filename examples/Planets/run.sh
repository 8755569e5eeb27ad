#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Planets: profile (TSV), plot (PNG) and 1e5-particle SWIFT ICs of an Earth-like
# Tillotson planet, a SESAME iron/basalt planet and an HM80 ice giant, and the ICs
# of a giant impact; each with the SPH density error of its particles.
#   ./run.sh [earth_like|sesame_planet|ice_giant|impact]   (default: all four)
# Needs a planetary eoskit (3D); the SESAME and HM80 tables from EOSKIT_TABLES
# (default ../EoSTables, see ../EoSTables/get_eos_tables.sh).  Writes into this folder.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
require_build planetary 3
which=("$@"); [ ${#which[@]} -eq 0 ] && which=(earth_like sesame_planet ice_giant impact)
for c in "${which[@]}"; do
  case $c in
    earth_like|sesame_planet|ice_giant|impact) ;;
    *) echo "run.sh: unknown case '$c' (earth_like, sesame_planet, ice_giant, impact)" >&2; exit 2 ;;
  esac
  "$EOSKIT" planet $c.yml --tables "$TABLES" --check ${THREADS:+--threads $THREADS} | tee output_$c.log
  if [ $c = impact ]; then
    "$PYTHON" check.py --profile impact_target_profile.tsv \
      --profile impact_impactor_profile.tsv --ic impact.hdf5 --impact | tee -a output_$c.log
  else
    "$PYTHON" check.py --profile ${c}_profile.tsv --ic $c.hdf5 | tee -a output_$c.log
  fi
done
