#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: set up and run the main job on the built-in default.
# Installs missing Debian packages (as root), bootstraps, builds the default
# configuration (ideal gas, gamma = 5/3) under build/default, then runs the
# main job on the built-in default scene: `eoskit sph` with no parameter file
# (a Sod shock tube, snapshots in build/default/demo/), after `eoskit info`
# and a short `eoskit eval` demo.  Extra arguments go to configure.
set -euo pipefail
top=$(cd "$(dirname "$0")" && pwd)
"$top/tools/ensure-deps.sh"
if [ ! -x "$top/configure" ] || [ "$top/configure.ac" -nt "$top/configure" ]; then
  (cd "$top" && autoreconf -fi >/dev/null 2>&1)
fi
dir="$top/build/default"
mkdir -p "$dir"
cd "$dir"
[ -f Makefile ] || "$top/configure" "$@" >configure.log 2>&1 ||
  { tail -n 20 configure.log; exit 1; }
make -j"$(nproc 2>/dev/null || echo 2)" >make.log 2>&1 || { tail -n 30 make.log; exit 1; }
echo "\$ eoskit info"
./src/eoskit info
echo
echo "\$ printf '0 1.225 2.1e5\n0 1e-3 1e7\n0 1e3 1e4\n' | eoskit eval   # MAT_ID RHO U -> MAT_ID RHO U P C_S T S (SI)"
printf '0 1.225 2.1e5\n0 1e-3 1e7\n0 1e3 1e4\n' | ./src/eoskit eval
echo
echo "\$ eoskit sph --output demo   # the built-in default scene: Sod shock tube to t = 0.2"
mkdir -p demo
./src/eoskit sph --output demo
echo "snapshots (SWIFT layout, open with h5py or swiftsimio): $dir/demo/"
