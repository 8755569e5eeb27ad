#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: the SWIFT adapter and eoskit-swift-setup, installed as a user
# installs them, against a fake SWIFT tree (tests/data/fake_swift: SWIFT's
# interfaces, written for these tests).
#  1. eoskit-swift-setup: refuses a tree it does not know and a non-SWIFT
#     folder; applies; applying again changes nothing; --undo restores the
#     header byte for byte; a hand-edited tree is refused.
#  2. Planetary builds: the fake SWIFT, shimmed, compiles with SWIFT's
#     warning flags and runs eos_init() as swift.c and engine.c do (start,
#     restart), with -P style overrides, used-parameter marking, the SWIFT
#     sound speed, and the error path.  Other builds: the adapter stops the
#     compilation with its #error naming the fix.
set -euo pipefail
: "${top_builddir:?}" "${top_srcdir:?}" "${srcdir:?}" "${CC:=cc}" "${MAKE:=make}"
: "${EOSKIT_EOS:?}" "${EOSKIT_GAMMA:?}"
work="$top_builddir/tests/swift-adapter-work"
stage="$work/stage"
rm -rf "$work"
mkdir -p "$work"
fail() {
  echo "FAIL: $*"
  exit 1
}
# The fake SWIFT's equation_of_state.c must not compile, with MESSAGE.
expect_compile_error() { # LOG MESSAGE WHAT
  # shellcheck disable=SC2046
  if $CC -std=gnu99 -I"$tree/src" $(pkg-config --cflags eoskit) -c "$tree/src/equation_of_state.c" \
    -o "$work/eos.o" 2>"$work/$1"; then
    fail "$3 was accepted"
  fi
  grep -qF "$2" "$work/$1" || { cat "$work/$1"; fail "no clear #error for $3"; }
}

echo "# install into $stage"
for d in src src/swift; do
  $MAKE -s -C "$top_builddir/$d" install DESTDIR="$stage" >>"$work/install.log" 2>&1 ||
    { cat "$work/install.log"; exit 1; }
done
$MAKE -s -C "$top_builddir" install-pkgconfigDATA DESTDIR="$stage" >>"$work/install.log" 2>&1 ||
  { cat "$work/install.log"; exit 1; }
pcdir=$(find "$stage" -name eoskit.pc -printf '%h\n' | head -n 1)
setup=$(find "$stage" -name eoskit-swift-setup -type f | head -n 1)
[ -n "$pcdir" ] && [ -x "$setup" ] || fail "eoskit.pc or eoskit-swift-setup was not installed"
[ -n "$(find "$stage" -path '*/eoskit/swift/equation_of_state.h')" ] ||
  fail "the adapter was not installed as include/eoskit/swift/equation_of_state.h"
export PKG_CONFIG_PATH="$pcdir" PKG_CONFIG_SYSROOT_DIR="$stage"

echo "# 1. eoskit-swift-setup on a fake SWIFT tree"
tree="$work/swift"
cp -R "$srcdir/data/fake_swift" "$tree"
chmod -R u+w "$tree"
header="$tree/src/equation_of_state/planetary/equation_of_state.h"
cp -p "$header" "$work/original.h"
sha=$(sha256sum "$header" | cut -d' ' -f1)

if "$setup" "$tree" >"$work/unknown.log" 2>&1; then fail "an unknown header was accepted"; fi
grep -q "not a version of SWIFT's planetary interface" "$work/unknown.log" &&
  grep -q "$sha" "$work/unknown.log" || { cat "$work/unknown.log"; fail "unclear refusal"; }
cmp -s "$header" "$work/original.h" && [ ! -e "$header.eoskit-orig" ] ||
  fail "a refused tree was changed"
echo "ok: unknown header refused, tree unchanged"

mkdir -p "$work/not-swift"
if "$setup" "$work/not-swift" >"$work/not.log" 2>&1; then fail "a non-SWIFT folder was accepted"; fi
grep -q "is not a SWIFT source tree" "$work/not.log" || { cat "$work/not.log"; fail "unclear"; }
echo "ok: a folder without SWIFT's files refused"

"$setup" --known-sha256 "$sha" "$tree" >"$work/apply.log"
head -n 1 "$header" | grep -q "eoskit-swift-setup shim" || fail "no shim after applying"
grep -q "#include <eoskit/swift/equation_of_state.h>" "$header" || fail "the shim lacks the include"
cmp -s "$header.eoskit-orig" "$work/original.h" || fail "the backup differs from the original"
cp -p "$header" "$work/shim.h"
echo "ok: applied (shim + byte-identical backup)"

"$setup" --known-sha256 "$sha" "$tree" >"$work/again.log"
grep -q "already applied" "$work/again.log" || { cat "$work/again.log"; fail "re-apply message"; }
cmp -s "$header" "$work/shim.h" && [ ! "$header" -nt "$work/shim.h" ] &&
  [ ! "$work/shim.h" -nt "$header" ] || fail "re-applying changed the shim or its time stamp"
cmp -s "$header.eoskit-orig" "$work/original.h" || fail "re-applying changed the backup"
echo "ok: applying again changes nothing"

if [ "$EOSKIT_EOS" = planetary ]; then
  echo "# 2. the shimmed fake SWIFT, built as SWIFT builds (SWIFT's warning flags)"
  # SWIFT's config.h spells the gamma macros with their values (5./3.).
  gamma_macro() { echo "HYDRO_GAMMA_$(echo "$1" | tr / _ | sed 's/^2$/2_1/')"; }
  gamma_value() { case $1 in 2) echo 2. ;; *) echo "${1%/*}./${1#*/}." ;; esac; }
  swift_config() { # $1: SWIFT's gamma
    printf '#define EOS_PLANETARY 1\n#define HAVE_HDF5 1\n#define %s %s\n' \
      "$(gamma_macro "$1")" "$(gamma_value "$1")" >"$tree/src/config.h"
  }
  other_gamma=7/5
  [ "$EOSKIT_GAMMA" = 7/5 ] && other_gamma=5/3
  swift_config "$other_gamma"
  expect_compile_error gamma.log "SWIFT's --with-adiabatic-index differs from eoskit's" \
    "a SWIFT configured with another adiabatic index"
  echo "ok: a SWIFT with gamma $other_gamma against eoskit's $EOSKIT_GAMMA: #error"
  swift_config "$EOSKIT_GAMMA"
  swift_flags="-std=gnu99 -O2 -Wall -Wextra -Wno-unused-parameter -Wshadow -Werror -Wstrict-prototypes"
  libdir=$(pkg-config --variable=libdir eoskit)
  # SWIFT's own include folders come first, eoskit's flags last (as in
  # SWIFT's CFLAGS / LIBS).
  # shellcheck disable=SC2046,SC2086
  $CC $swift_flags -I"$tree/src" "$srcdir/swift_host.c" "$tree/src/equation_of_state.c" \
    "$tree/src/fake_swift.c" $(pkg-config --cflags eoskit) $(pkg-config --libs eoskit) -lm \
    -o "$work/swift_host" 2>"$work/build.log" || { cat "$work/build.log"; fail "build"; }
  echo "ok: compiled with $swift_flags"
  export LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  run() { (cd "$work" && ./swift_host "$@"); }

  run EoS:planetary_use_Til_granite:1 EoS:planetary_use_idg_def:1 \
    EoS:planetary_soundspeed:swift Snapshots:basename:impact \
    --default EoS:table_resample_cells_per_octave:0 >"$work/run.log" ||
    { cat "$work/run.log"; fail "run"; }
  cat "$work/run.log"
  for want in "used EoS:planetary_use_Til_granite 1" "used EoS:planetary_use_idg_def 1" \
    "used EoS:planetary_soundspeed 1" \
    "used EoS:table_resample_cells_per_octave 1" \
    "Til_iron.rho_0 -1 (SWIFT's initialiser)" \
    "Equation of state: Planetary." "sound speed from SWIFT's formulas" \
    "Planetary material 0: ideal gas" "Planetary material 101: Tillotson granite" \
    "'Equation of state materials' = '0 ideal gas; 101 Tillotson granite'" \
    "'Equation of state sound speed' = 'swift'" \
    "material 101 c_s equals SWIFT's formula" \
    "restart: every function identical at every sampled state" "; fingerprint "; do
    grep -qF "$want" "$work/run.log" || fail "missing: $want"
  done
  s101=$(sed -n 's/^material 101 P .* s \(.*\)$/\1/p' "$work/run.log")
  awk -v s="$s101" 'BEGIN { exit !(s + 0 > 0) }' || fail "granite entropy is not > 0: $s101"
  echo "ok: -P overrides read, used keys marked, SWIFT's c_s, real entropy, restart identical"

  # A typo in EoS: stops SWIFT's eos_init, naming the key and the closest one.
  if run EoS:planetary_use_Til_granit:1 >"$work/typo.log" 2>&1; then
    cat "$work/typo.log"; fail "a misspelled EoS: key was accepted"
  fi
  grep -qF "did you mean EoS:planetary_use_Til_granite?" "$work/typo.log" ||
    { cat "$work/typo.log"; fail "the typo's message does not name the closest key"; }
  echo "ok: a misspelled EoS: key is an error with the closest known key"

  run EoS:planetary_use_Til_basalt:1 >"$work/thermo.log" || { cat "$work/thermo.log"; fail; }
  grep -qF "material 103 c_s differs from SWIFT's formula" "$work/thermo.log" &&
    grep -qF "sound speed thermodynamic" "$work/thermo.log" ||
    { cat "$work/thermo.log"; fail "the default is not the thermodynamic c_s"; }
  echo "ok: thermodynamic c_s by default"

  run EoS:planetary_use_Til_granite:1 EoS:table_cache_directory:new-cache >"$work/cache.log" ||
    { cat "$work/cache.log"; fail "run with a table cache"; }
  [ -f "$work/new-cache/eoskit-cache-material-101.h5" ] ||
    fail "EoS:table_cache_directory: the folder was not made or the cache not written"
  grep -qF "table cache new-cache" "$work/cache.log" || fail "the cache is not reported"
  echo "ok: EoS:table_cache_directory made and filled"

  run --us-mass-cgs 2000 EoS:planetary_use_Til_iron:1 >"$work/units.log" ||
    { cat "$work/units.log"; fail; }
  grep -qF "differ from InternalUnitSystem" "$work/units.log" ||
    { cat "$work/units.log"; fail "units passed in that differ from InternalUnitSystem"; }
  echo "ok: units that differ from InternalUnitSystem (a restart's snapshot units) reported"

  if run EoS:planetary_use_Til_granite:1 EoS:planetary_soundspeed:fast >"$work/bad.log" 2>&1; then
    fail "an invalid EoS:planetary_soundspeed was accepted"
  fi
  grep -qF "fake.yml: EoS:planetary_soundspeed = 'fast'" "$work/bad.log" &&
    grep -qF "thermodynamic (the default) or swift" "$work/bad.log" ||
    { cat "$work/bad.log"; fail "unclear message for a bad value"; }
  if run EoS:planetary_use_HM80_ice:1 EoS:planetary_HM80_ice_table_file:missing.txt \
    >"$work/missing.log" 2>&1; then
    fail "a missing table was accepted"
  fi
  grep -qF "eoskit could not initialise the planetary equation of state" "$work/missing.log" &&
    grep -qF "EoS:planetary_HM80_ice_table_file" "$work/missing.log" ||
    { cat "$work/missing.log"; fail "unclear message for a missing table"; }
  echo "ok: errors stop the host with eoskit's message (key, value, what was expected)"
else
  echo "# 2. eoskit built with $EOSKIT_EOS: the adapter refuses"
  printf '#define EOS_PLANETARY 1\n#define HYDRO_GAMMA_5_3 5./3.\n' >"$tree/src/config.h"
  expect_compile_error refuse.log "needs eoskit configured with --with-equation-of-state=planetary" \
    "the adapter against a $EOSKIT_EOS build"
  echo "ok: #error names --with-equation-of-state=planetary"
fi

echo "# 3. --undo"
"$setup" --undo "$tree" >"$work/undo.log"
cmp -s "$header" "$work/original.h" || fail "--undo did not restore the header byte for byte"
[ ! -e "$header.eoskit-orig" ] || fail "--undo left the backup"
[ "$header" -nt "$work/original.h" ] || fail "--undo left the restored header older than the shim"
"$setup" --undo "$tree" >"$work/undo2.log"
grep -q "nothing to undo" "$work/undo2.log" || fail "a second --undo"
echo "ok: --undo restores byte for byte (and newer, so make rebuilds); again: nothing to undo"

"$setup" --known-sha256 "$sha" "$tree" >/dev/null
echo "/* edited */" >>"$header.eoskit-orig"
if "$setup" --undo "$tree" >"$work/edited.log" 2>&1; then fail "an edited backup was restored"; fi
grep -q "was changed since" "$work/edited.log" || { cat "$work/edited.log"; fail "unclear"; }
echo "ok: a backup edited since applying is refused"
