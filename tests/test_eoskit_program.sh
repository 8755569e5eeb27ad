#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: the eoskit program end to end (options, exit codes, output forms).
set -uo pipefail
: "${top_builddir:?}" "${EOSKIT_EOS:?}" "${EOSKIT_GAMMA:?}"
eoskit="$top_builddir/src/eoskit"
[ -x "$eoskit" ] || { echo "SKIP: the eoskit program is not built (configure --disable-program)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
pass() { echo "PASS: $1"; }
fail() { echo "FAIL: $1"; fails=$((fails + 1)); }
# shellcheck disable=SC1091  # tests/tables.sh
. "${srcdir:-$(dirname "$0")}/tables.sh"
params=()
if [ "$EOSKIT_EOS" = isothermal-gas ]; then
  printf 'EoS:\n  isothermal_internal_energy: 3\n' >"$work/p.yml"
  params=(--params "$work/p.yml")
fi

"$eoskit" --version | grep -q "eoskit .*($EOSKIT_EOS, gamma $EOSKIT_GAMMA)" &&
  pass "--version names the configuration" || fail "--version"
for sub in "" info eval; do
  # shellcheck disable=SC2086
  "$eoskit" $sub --help >"$work/help" 2>&1 && grep -qi usage "$work/help" &&
    pass "eoskit $sub --help" || fail "eoskit $sub --help"
done
# The program's name, not libtool's src/.libs/eoskit or lt-eoskit.
if "$eoskit" --help 2>&1 | grep -q '^Usage: eoskit \[OPTIONS\] SUBCOMMAND' &&
   ! "$eoskit" --help 2>&1 | grep -q '\.libs\|lt-eoskit'; then
  pass "eoskit --help names the program 'eoskit'"
else fail "eoskit --help names the program"; "$eoskit" --help 2>&1 | head -n 3; fi
"$eoskit" >/dev/null 2>&1 && fail "no subcommand should fail" || pass "no subcommand: non-zero exit"
"$eoskit" bogus >/dev/null 2>&1 && fail "unknown subcommand" || pass "unknown subcommand: non-zero"

if "$eoskit" info "${params[@]}" >"$work/info" 2>&1; then
  if grep -q "Equation of state: $EOSKIT_EOS" "$work/info" && ! grep -q FAIL "$work/info"; then
    pass "info: configuration and a full function matrix"
  else fail "info content"; cat "$work/info"; fi
else fail "info exit status"; cat "$work/info"; fi

printf '0 2 3\nnot a line\n0 4 5\n' | "$eoskit" eval "${params[@]}" >"$work/out" 2>"$work/err"
rc=$?
if [ $rc -ne 0 ] && grep -q '<stdin>:2:' "$work/err" && [ "$(wc -l <"$work/out")" -eq 2 ]; then
  pass "eval: bad line reported with its number, good lines answered, non-zero exit"
else fail "eval malformed-line handling (rc=$rc)"; cat "$work/out" "$work/err"; fi

# Output that cannot be written is an error, never a silent success.
if [ -w /dev/full ]; then
  echo "0 1 1" | "$eoskit" eval "${params[@]}" >/dev/full 2>"$work/err"; rc=$?
  if [ $rc -ne 0 ] && grep -q "cannot write the answers to standard output (No space left on device)" "$work/err"; then
    pass "eval >/dev/full: non-zero exit with a message"
  else fail "eval >/dev/full (rc=$rc)"; cat "$work/err"; fi
  "$eoskit" info "${params[@]}" >/dev/full 2>"$work/err"; rc=$?
  if [ $rc -ne 0 ] && grep -q "eoskit: cannot write standard output" "$work/err"; then
    pass "info >/dev/full: non-zero exit with a message"
  else fail "info >/dev/full (rc=$rc)"; cat "$work/err"; fi
  if [ "$EOSKIT_EOS" != isothermal-gas ]; then # the demo needs an adiabatic gas
    "$eoskit" sph -q --no-snapshots --demo-resolution 8 -j 1 >/dev/full 2>"$work/err"; rc=$?
    if [ $rc -ne 0 ] && grep -q "eoskit: cannot write standard output (No space left on device)" "$work/err"; then
      pass "sph >/dev/full: the summary that cannot be written is an error"
    else fail "sph >/dev/full (rc=$rc)"; cat "$work/err"; fi
  fi
fi
# eoskit sph --demo NAME: sod runs (adiabatic builds); an unknown name is an
# error listing the valid ones (every build); a file and --demo together too.
if [ "$EOSKIT_EOS" != isothermal-gas ]; then
  if (cd "$work" && "$eoskit" sph --demo sod --demo-resolution 8 -j 1 >demo.log 2>&1) &&
     grep -q "built-in demo 'sod' (Sod shock tube)" "$work/demo.log" &&
     grep -q "SPH run summary" "$work/demo.log" && [ -s "$work/sod_0004.hdf5" ]; then
    pass "sph --demo sod: the Sod tube runs and writes sod_0000..0004.hdf5"
  else fail "sph --demo sod"; tail -n 5 "$work/demo.log"; fi
fi
"$eoskit" sph --demo sedov >"$work/out" 2>"$work/err"; rc=$?
if [ $rc -eq 1 ] && grep -q "eoskit sph: sph: unknown demo 'sedov' (--demo takes one of: sod;" "$work/err" &&
   [ ! -s "$work/out" ]; then
  pass "sph --demo sedov: exit 1 naming the demo and listing the valid ones"
else fail "sph --demo with an unknown name (rc=$rc)"; cat "$work/err"; fi
printf 'TimeIntegration:\n  time_end: 1\n' >"$work/demo.yml"
"$eoskit" sph "$work/demo.yml" --demo sod >"$work/out" 2>"$work/err"; rc=$?
if [ $rc -eq 1 ] && grep -q "give a parameter file or --demo sod, not both" "$work/err"; then
  pass "sph FILE --demo: exit 1, one or the other"
else fail "sph FILE --demo (rc=$rc)"; cat "$work/err"; fi

echo "0 1 1" | "$eoskit" eval "${params[@]}" >&- 2>"$work/err"; rc=$?
if [ $rc -ne 0 ] && grep -q "cannot write the answers to standard output (Bad file descriptor)" "$work/err"; then
  pass "eval with stdout closed: non-zero exit with a message"
else fail "eval with stdout closed (rc=$rc)"; cat "$work/err"; fi

"$eoskit" eval --params /nonexistent.yml </dev/null >/dev/null 2>&1 &&
  fail "missing --params file accepted" || pass "eval: missing --params file is an error"

# The issue's acceptance check: gamma = 7/5, "0 2 3" gives P = 2.4 and
# c_s = sqrt(1.4 * 0.4 * 3).
if [ "$EOSKIT_EOS" = ideal-gas ] && [ "$EOSKIT_GAMMA" = 7/5 ]; then
  if echo "0 2 3" | "$eoskit" eval | awk '{ P = $4; c = $5; w = sqrt(1.4 * 0.4 * 3);
        exit !(NF == 7 && (P - 2.4) ^ 2 < (2.4e-6) ^ 2 && (c - w) ^ 2 < (w * 1e-6) ^ 2) }'; then
    pass "gamma 7/5: echo '0 2 3' | eoskit eval gives P = 2.4, c_s = sqrt(1.68)"
  else fail "gamma 7/5 acceptance check"; echo "0 2 3" | "$eoskit" eval; fi
fi

# Planetary: only the materials in the input are loaded.  The table folder
# holds just SESAME iron, so reading any other table would fail.
missing=""
[ "$EOSKIT_EOS" = planetary ] && missing=$(eoskit_missing_tables "${EOSKIT_TABLE_MIRROR:-}" SESAME_iron_2140.txt)
if [ -n "$missing" ]; then
  if eoskit_tables_required; then fail "planetary eval with tables: $missing (EOSKIT_REQUIRE_TABLES=1)"
  else echo "SKIP: planetary eval with tables (lazy loading, missing-table message): $missing"; fi
elif [ "$EOSKIT_EOS" = planetary ]; then
  mkdir -p "$work/tables"
  cp "$EOSKIT_TABLE_MIRROR/SESAME_iron_2140.txt" "$work/tables/"
  if printf '300 8000 1e6\n101 2700 1e6\n' | "$eoskit" eval --tables "$work/tables" >"$work/out" 2>"$work/err" &&
     [ "$(wc -l <"$work/out")" -eq 2 ] &&
     grep -q "loaded 2 of .* materials, only those in the input: 101 (Tillotson granite), 300 (SESAME iron 2140)" "$work/err"; then
    pass "planetary eval loads only the two materials it saw"
  else fail "planetary lazy loading"; cat "$work/out" "$work/err"; fi
  if printf '302 1000 1e6\n' | "$eoskit" eval --tables "$work/tables" >"$work/out" 2>"$work/err"; then
    fail "a missing table should be an error"
  elif grep -q "EoS:planetary_SESAME_water_table_file" "$work/err" &&
       grep -q "get_eos_tables.sh --only SESAME_water_7154.txt" "$work/err" &&
       grep -q "$work/tables/SESAME_water_7154.txt" "$work/err"; then
    pass "a missing table names the key, the path tried and the get_eos_tables.sh line"
  else fail "missing-table message"; cat "$work/err"; fi
fi

# The materials doc and get_eos_tables.sh's table list are generated from the
# registry and must stay equal to it.
if [ "$EOSKIT_EOS" = planetary ] && [ -n "${top_srcdir:-}" ]; then
  if "$eoskit" materials | diff - "$top_srcdir/doc/materials.md" >"$work/diff"; then
    pass "doc/materials.md equals 'eoskit materials'"
  else fail "doc/materials.md is stale: regenerate it with 'eoskit materials > doc/materials.md'"
    head -n 20 "$work/diff"; fi
  if "$eoskit" materials --list | diff - "$top_srcdir/examples/EoSTables/materials.list" >"$work/diff"; then
    pass "examples/EoSTables/materials.list equals 'eoskit materials --list'"
  else fail "examples/EoSTables/materials.list is stale: regenerate it with 'eoskit materials --list > examples/EoSTables/materials.list'"
    head -n 20 "$work/diff"; fi
  # The list has every table of the registry, with its size and checksum.
  if [ "$(awk '$3 == "table" && $5 != "-" && $6 ~ /^[0-9]+$/ && length($7) == 64 && $7 !~ /[^0-9a-f]/' \
          "$top_srcdir/examples/EoSTables/materials.list" | wc -l)" -eq 14 ]; then
    pass "materials.list: 14 tables, each with its size and SHA-256"
  else fail "materials.list: 14 tables with size and SHA-256"; fi

  # info: one line for the custom slots nobody configured, a row (and a note)
  # for one that is configured, and a count of what was probed and loaded.
  printf 'EoS:\n  planetary_Til_custom_3_param_file: %s/no_such_file.txt\n' "$work" >"$work/custom.yml"
  "$eoskit" info --params "$work/custom.yml" >"$work/info" 2>&1
  if grep -q '^  190-192, 194-199, 900-909: custom slots, not configured' "$work/info" &&
     grep -q '^  193  custom Tillotson 3 .*(not loaded: see note 1)' "$work/info" &&
     grep -q "^note 1: 193: .*no_such_file.txt" "$work/info" &&
     [ "$(grep -c '^note ' "$work/info")" -eq 1 ] &&
     grep -q '^  200-202, 300-307, 400-402: tables, not looked for: no table folder' "$work/info" &&
     grep -q '^Probed 7 of the 40 materials: 6 loaded with every function ok, 0 loaded with a failing function, 1 not loaded (notes below); 19 custom slots not configured; 14 tables without a table folder.' "$work/info" &&
     ! grep -q 'materials loaded: 0' "$work/info"; then
    pass "info: one line for unconfigured custom slots, a row for a configured one, probed vs loaded"
  else fail "info: custom slots and the probed/loaded summary"; cat "$work/info"; fi
fi

echo "test_eoskit_program: $fails failure(s)"
[ "$fails" -eq 0 ]
