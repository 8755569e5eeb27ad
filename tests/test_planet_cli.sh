#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit planet: bad input gives a clear error naming the layer and the
# reason (a table missing, an unknown key or material, a layer order that
# inverts the density, a mass no profile reaches, a relation the material
# cannot follow, a plot that cannot be made); outside the planetary build,
# the command says what it needs.
set -uo pipefail
: "${top_builddir:?}" "${EOSKIT_EOS:?}"
eoskit="$top_builddir/src/eoskit"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
pass() { echo "PASS: $1"; }
fail() { echo "FAIL: $1"; fails=$((fails + 1)); }

planet() { # planet NAME CORE CORE_T_RHO MANTLE MANTLE_T_RHO MASS [EXTRA LINE]
  cat >"$work/$1.yml" <<YML
Planet:
  name: $1
  layer_1_material: $2
  layer_1_T_rho: $3
  layer_2_material: $4
  layer_2_T_rho: $5
  surface_pressure: 1e5
  surface_temperature: 500
  mass: $6
  radius: 1 R_earth
${7:-}
YML
}
# expect_error NAME WHAT PATTERN...: exit status 1 and every pattern on stderr
expect_error() {
  local name=$1 what=$2; shift 2
  (cd "$work" && "$eoskit" planet "$name.yml" --no-plot "${EXTRA[@]}") >"$work/out" 2>"$work/err"
  local rc=$? ok=1
  [ $rc -eq 1 ] || ok=0
  for p in "$@"; do grep -q -- "$p" "$work/err" || ok=0; done
  if [ $ok -eq 1 ]; then pass "$what"; else
    fail "$what (exit $rc)"; cat "$work/err"; fi
}
EXTRA=()

if [ "$EOSKIT_EOS" != planetary ]; then
  planet p Til_iron power=2 Til_granite power=2 "1 M_earth"
  expect_error p "non-planetary build: eoskit planet says it needs the planetary EoS" \
    "planets need the planetary equation of state" "--with-equation-of-state=planetary"
  [ $fails -eq 0 ]; exit $?
fi

mkdir -p "$work/no_tables"
planet sesame SESAME_iron power=2 SESAME_basalt power=2 "1 M_earth"
EXTRA=(--tables "$work/no_tables")
expect_error sesame "a table missing names the layer, the material and the file" \
  "Planet layer 1 (MaterialID 300, SESAME iron 2140) cannot be used" "needs its table" \
  "SESAME_iron_2140.txt"
EXTRA=()

planet typo Til_iron power=2 Til_granite power=2 "1 M_earth" "  layer_1_Trho: power=2"
expect_error typo "an unknown key names the file, line and key" \
  "typo.yml:11: Planet:layer_1_Trho" "unknown key"

planet badmat Til_irn power=2 Til_granite power=2 "1 M_earth"
expect_error badmat "an unknown material names the key" "Planet:layer_1_material" \
  "unknown material 'Til_irn'"

planet inverted Til_granite power=2 Til_iron power=2 "1 M_earth"
expect_error inverted "a layer order that inverts the density names both layers" \
  "layer 1 (MaterialID 101, Tillotson granite" "is less dense" \
  "layer 2 (MaterialID 100, Tillotson iron" "densest first"

planet heavy Til_iron power=2 Til_granite power=2 "10 M_earth"
expect_error heavy "a mass no profile reaches gives the reachable range" \
  "no profile reaches the given masses and radii" "the planet holds between" \
  "M = 5.9724e+25 kg is outside"

planet cold Til_iron entropy=-1e5 Til_granite power=2 "1 M_earth"
expect_error cold "a relation the material cannot follow names the layer and why" \
  "Planet layer 1 (MaterialID 100, Tillotson iron, s = -100000 J/K/kg)" \
  "cannot follow this T-rho relation" "outside what the material represents"

planet noT Til_iron power=2 Til_granite power=2 "1 M_earth"
sed -i '/surface_temperature/d' "$work/noT.yml"
expect_error noT "a missing surface temperature is named" "missing Planet:surface_temperature"

planet fixed Til_iron power=2 Til_granite entropy=2000 "1 M_earth"
expect_error fixed "a surface temperature that a fixed outer entropy overrides is refused" \
  "fixed.yml:8: Planet:surface_temperature" "the outer layer has a fixed entropy"

# A plot that cannot be made: the message says why; the profile is still written.
planet plotless Til_iron power=2 Til_granite power=2 "1 M_earth"
(cd "$work" && EOSKIT_PYTHON=/nonexistent/python3 "$eoskit" planet plotless.yml) \
  >"$work/out" 2>"$work/err"
rc=$?
if [ $rc -eq 1 ] && grep -q "the plot was not made: cannot run /nonexistent/python3" "$work/err" &&
   [ -s "$work/plotless_profile.tsv" ] && grep -q "^plotless: M = 5.9724e+24 kg" "$work/out"; then
  pass "a missing Python: clear error, exit 1, profile and summary still there"
else fail "missing Python (exit $rc)"; cat "$work/out" "$work/err"; fi

printf 'Target:\n  name: t\nImpactor:\n  name: i\n' >"$work/half.yml"
expect_error half "an impact file without Impact: says what is missing" \
  "missing the Impact: section"

[ $fails -eq 0 ]
