#!/bin/sh
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit tests: a snapshot written by eoskit opens in h5py with SWIFT's layout
# and so does a snapshot of an `eoskit sph` run (tests/check_snapshot_h5py.py).
# Skipped (77) without python3, h5py or numpy.
set -u
: "${srcdir:=.}"
# The first Python with h5py and numpy ($PYTHON if set).
found=
for py in ${PYTHON:-} python3 /usr/bin/python3; do
  if command -v "$py" >/dev/null 2>&1 && "$py" -c 'import h5py, numpy' 2>/dev/null; then
    found=$py
    break
  fi
done
test -n "$found" || { echo "no python3 with h5py and numpy: skipped"; exit 77; }
test -x ./test_hdf5_io || { echo "SKIP: needs ./test_hdf5_io (GoogleTest was not found)"; exit 77; }
PYTHON=$found
work=$(mktemp -d "${TMPDIR:-/tmp}/eoskit-h5py-XXXXXX") || exit 99
trap 'rm -rf "$work"' EXIT
EOSKIT_H5PY_SNAPSHOT="$work/snap_0000.hdf5" ./test_hdf5_io \
  --gtest_also_run_disabled_tests --gtest_filter=Hdf5Snapshot.DISABLED_WriteForH5py >"$work/log" 2>&1 || { cat "$work/log"; exit 1; }
test -f "$work/snap_0000.hdf5" || { echo "no snapshot written"; cat "$work/log"; exit 1; }
"$PYTHON" "$srcdir/check_snapshot_h5py.py" "$work/snap_0000.hdf5" || exit 1
# A snapshot of a run (its /HydroScheme and /Policy come from the driver): the
# built-in Sod demo of eoskit sph, coarse.
test -x ../src/eoskit || { echo "SKIP: needs ../src/eoskit (configure --disable-program)"; exit 77; }
if grep -q 'EOSKIT_EOS_NAME "isothermal' ../src/eoskit_config.h; then
  echo "SKIP: the run part: the built-in demo needs an adiabatic gas (isothermal build)"; exit 77
fi
mkdir "$work/demo"
../src/eoskit sph --demo-resolution 8 --output "$work/demo" --quiet >"$work/demo.log" 2>&1 ||
  { cat "$work/demo.log"; exit 1; }
"$PYTHON" "$srcdir/check_snapshot_h5py.py" "$(ls "$work"/demo/*_0001.hdf5)" --run
