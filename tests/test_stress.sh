#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: the short stress run (eoskit stress) of the configured EoS -- every
# function of every material that loads, over the probe grid and random
# points.  Fails on any policy violation (doc/stress.md) and then prints the
# violations; the full tables are kept in stress-short.log.
set -uo pipefail
: "${top_builddir:?}" "${EOSKIT_EOS:?}"
eoskit="$top_builddir/src/eoskit"
[ -x "$eoskit" ] || { echo "SKIP: the eoskit program is not built (configure --disable-program)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=()
if [ "$EOSKIT_EOS" = isothermal-gas ]; then
  printf 'EoS:\n  isothermal_internal_energy: 3\n' >"$work/p.yml"
  args+=(--params "$work/p.yml")
fi
if [ "$EOSKIT_EOS" = planetary ] && [ -d "${EOSKIT_TABLE_MIRROR:-}" ]; then
  args+=(--tables "$EOSKIT_TABLE_MIRROR")
fi
log=stress-short.log
"$eoskit" stress "${args[@]}" >"$log" 2>&1
rc=$?
case $rc in
  0) echo "PASS: eoskit stress (short): no policy violation"
     grep -E '^(Family|[0-9]+ violations)' "$log"
     exit 0 ;;
  1) echo "FAIL: eoskit stress (short): policy violations (full tables in tests/$log)"
     sed -n '/^Violations/,/^$/p' "$log"
     tail -n 1 "$log"
     exit 1 ;;
  *) echo "FAIL: eoskit stress did not run (exit $rc)"
     cat "$log"
     exit 1 ;;
esac
