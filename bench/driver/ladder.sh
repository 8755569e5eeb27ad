#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Driver-level error against wall time (ladder.py): Sod 1D and 3D, both kernels, and the
# planar impact, over resolution ladders.  A benchmark, not a test (~5-10 min on 2 cores).
#   bench/driver/ladder.sh [--eoskit PROG ...] [--tables DIR] [--threads N] [--repeats N] [--quick]
#                          [--work DIR] [--tsv FILE] [--plot PNG]
# Without --eoskit: $EOSKIT_1D and $EOSKIT_3D (each if set), else $EOSKIT.  Tables:
# $EOSKIT_TABLE_MIRROR unless --tables.  Writes benchmarks-driver.tsv / .png in the
# current folder unless --tsv / --plot.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
PYTHON=${PYTHON:-/usr/bin/python3}
args=("$@")
case " ${args[*]-} " in *" --eoskit "*) ;; *)
  for p in "${EOSKIT_1D:-}" "${EOSKIT_3D:-}"; do [ -n "$p" ] && args+=(--eoskit "$p"); done
  case " ${args[*]-} " in *" --eoskit "*) ;; *) args+=(--eoskit "${EOSKIT:-eoskit}") ;; esac ;;
esac
case " ${args[*]} " in *" --tables "*) ;; *)
  [ -n "${EOSKIT_TABLE_MIRROR:-}" ] && args+=(--tables "$EOSKIT_TABLE_MIRROR") ;;
esac
exec "$PYTHON" "$here/ladder.py" "${args[@]}"
