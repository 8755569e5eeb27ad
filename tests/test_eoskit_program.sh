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

echo "test_eoskit_program: $fails failure(s)"
[ "$fails" -eq 0 ]
