#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: configure's error paths.  An unknown choice lists the valid ones; a
# missing library names the Debian package.  Configuration-independent, so it
# runs in the default configuration only (skipped, exit 77, elsewhere).
set -uo pipefail
: "${top_srcdir:?}" "${EOSKIT_EOS:?}" "${EOSKIT_GAMMA:?}"
if [ "$EOSKIT_EOS" != ideal-gas ] || [ "$EOSKIT_GAMMA" != 5/3 ] ||
   [ "${EOSKIT_HYDRO_DIMENSION:-3}" != 3 ]; then
  echo "SKIP: runs in the default configuration only"; exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
expect() { # expect NAME PATTERN configure-args...
  local name=$1 pattern=$2; shift 2
  if (cd "$work" && "$top_srcdir/configure" "$@" >"$work/out" 2>&1); then
    echo "FAIL: $name: configure succeeded"; fails=$((fails + 1))
  elif grep -q -- "$pattern" "$work/out"; then
    echo "PASS: $name"
  else
    echo "FAIL: $name: no '$pattern' in:"; tail -n 5 "$work/out"; fails=$((fails + 1))
  fi
}
expect "unknown EoS lists the choices" \
  "valid choices for --with-equation-of-state are ideal-gas, isothermal-gas, planetary" \
  --with-equation-of-state=nonsense
expect "unknown gamma lists the choices" \
  "valid choices for --with-adiabatic-index are 5/3, 7/5, 4/3, 2" --with-adiabatic-index=3/2
expect "unknown dimension lists the choices" \
  "valid choices for --with-hydro-dimension are 1, 2, 3" --with-hydro-dimension=4
expect "HDF5 not found names libhdf5-dev" "apt-get install libhdf5-dev" --with-hdf5=/nonexistent
expect "GSL not found names libgsl-dev" "apt-get install libgsl-dev" --with-gsl=/nonexistent
expect "HDF5 cannot be disabled" "HDF5 is required" --without-hdf5
expect "CLI11 missing names libcli11-dev and --disable-program" \
  "apt-get install libcli11-dev" ac_cv_header_CLI_CLI_hpp=no
# The libraries a host links need neither CLI11 nor GoogleTest.
expect_ok() { # expect_ok NAME PATTERN configure-args...: configure succeeds, prints PATTERN
  local name=$1 pattern=$2; shift 2
  if ! (cd "$work" && "$@" >"$work/out" 2>&1); then
    echo "FAIL: $name: configure failed:"; tail -n 5 "$work/out"; fails=$((fails + 1))
  elif grep -q -- "$pattern" "$work/out"; then
    echo "PASS: $name"
  else
    echo "FAIL: $name: no '$pattern' in:"; tail -n 12 "$work/out"; fails=$((fails + 1))
  fi
}
expect_ok "--disable-program builds the libraries without CLI11" "eoskit program    : no" \
  "$top_srcdir/configure" --disable-program ac_cv_header_CLI_CLI_hpp=no
# GoogleTest hidden: a pkg-config folder with every module but gtest/gmock.
pcdir="$work/pc"
mkdir -p "$pcdir"
for d in $(pkg-config --variable pc_path pkg-config | tr ':' ' '); do
  for f in "$d"/*.pc; do
    case $(basename "$f") in gtest*|gmock*) ;; *) [ -e "$f" ] && ln -sf "$f" "$pcdir/" ;; esac
  done
done
expect_ok "without GoogleTest configure warns and make check will skip the unit tests" \
  "make check will skip the unit tests" env PKG_CONFIG_LIBDIR="$pcdir" "$top_srcdir/configure"
if (cd "$work" && "$top_srcdir/configure" --help | grep -q -- "--with-equation-of-state=<EoS>" &&
    "$top_srcdir/configure" --help | grep -q -- "--with-adiabatic-index=<gamma>"); then
  echo "PASS: configure --help documents both choices"
else echo "FAIL: configure --help"; fails=$((fails + 1)); fi
[ "$fails" -eq 0 ]
