#!/usr/bin/env bash
# eoskit: the eoskit program end to end (options, exit codes, output forms).
set -uo pipefail
: "${top_builddir:?}" "${EOSKIT_EOS:?}" "${EOSKIT_GAMMA:?}"
eoskit="$top_builddir/src/eoskit"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
pass() { echo "PASS: $1"; }
fail() { echo "FAIL: $1"; fails=$((fails + 1)); }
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
if [ "$EOSKIT_EOS" = planetary ] && [ -f "${EOSKIT_TABLE_MIRROR:-/nonexistent}/SESAME_iron_2140.txt" ]; then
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

# The materials doc is generated from the registry and must stay equal to it.
if [ "$EOSKIT_EOS" = planetary ] && [ -n "${top_srcdir:-}" ]; then
  if "$eoskit" materials | diff - "$top_srcdir/doc/materials.md" >"$work/diff"; then
    pass "doc/materials.md equals 'eoskit materials'"
  else fail "doc/materials.md is stale: regenerate it with 'eoskit materials > doc/materials.md'"
    head -n 20 "$work/diff"; fi
fi

echo "test_eoskit_program: $fails failure(s)"
[ "$fails" -eq 0 ]
