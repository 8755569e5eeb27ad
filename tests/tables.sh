# SPDX-License-Identifier: LGPL-3.0-or-later
# shellcheck shell=dash
# eoskit tests: where the real EoS tables are (sourced by make check's
# AM_TESTS_ENVIRONMENT and by the test scripts; test_util.hpp's table_dir()
# follows the same rule).  In this order:
#   1. $EOSKIT_TABLE_MIRROR, when set;
#   2. ../shared/eos_tables beside the source tree (the project's mirror);
#   3. examples/EoSTables in the source tree, once get_eos_tables.sh has
#      put a table there (the README's step for a new user).
# No machine path: nothing else is looked at.

# eoskit_table_dir TOP_SRCDIR: prints the folder, or nothing.
eoskit_table_dir() {
  local f
  if [ -n "${EOSKIT_TABLE_MIRROR:-}" ]; then
    printf '%s\n' "$EOSKIT_TABLE_MIRROR"
    return 0
  fi
  if [ -d "$1/../shared/eos_tables" ]; then
    (cd "$1/../shared/eos_tables" && pwd)
    return 0
  fi
  for f in "$1"/examples/EoSTables/*.txt; do
    if [ -f "$f" ]; then
      (cd "$1/examples/EoSTables" && pwd)
      return 0
    fi
  done
}

# eoskit_missing_tables DIR FILE...: prints why the tables cannot be used
# (no folder, or the files it lacks), or nothing when all are there.
eoskit_missing_tables() {
  local dir=$1 f missing=""
  shift
  if [ -z "$dir" ]; then
    echo "no EoS tables (set EOSKIT_TABLE_MIRROR=DIR, or fetch them: examples/EoSTables/get_eos_tables.sh)"
    return 0
  fi
  for f in "$@"; do
    [ -f "$dir/$f" ] || missing="$missing $f"
  done
  if [ -n "$missing" ]; then
    echo "not in the table folder $dir:$missing (fetch them: examples/EoSTables/get_eos_tables.sh --only$missing)"
  fi
}

# eoskit_tables_required: 0 when a missing table must fail the test instead
# of skipping it (EOSKIT_REQUIRE_TABLES=1, set by CI, where the mirror is).
eoskit_tables_required() { [ "${EOSKIT_REQUIRE_TABLES:-0}" = 1 ]; }
