#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: the SWIFT integration check (tools/swift-check.sh, doc/swift.md),
# run only when SWIFT_SOURCE_DIR names a SWIFT source tree: it builds SWIFT
# twice and runs its examples (tens of minutes).  Skipped (77) otherwise.
# It uses the eoskit that pkg-config finds (install this build with
# `make install` and put its lib/pkgconfig on PKG_CONFIG_PATH).
set -euo pipefail
: "${top_srcdir:?}"
dir=${SWIFT_SOURCE_DIR:-}
if [ -z "$dir" ]; then
  echo "SKIP: SWIFT_SOURCE_DIR is not set (the SWIFT integration check needs a SWIFT source tree)"
  exit 77
fi
if [ ! -f "$dir/src/equation_of_state/planetary/equation_of_state.h" ]; then
  echo "SKIP: SWIFT_SOURCE_DIR=$dir is not a SWIFT source tree (no src/equation_of_state/planetary/equation_of_state.h)"
  exit 77
fi
pkg-config --exists eoskit || {
  echo "FAIL: SWIFT_SOURCE_DIR is set but pkg-config finds no installed eoskit (make install; PKG_CONFIG_PATH)"
  exit 1
}
exec "$top_srcdir/tools/swift-check.sh" --work "${SWIFT_CHECK_WORK:-$PWD/swift-check-work}" \
  --reuse "$dir"
