#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: set up and run the main job, a small giant impact.
# Installs missing Debian packages (as root), bootstraps, builds the planetary
# configuration (--with-equation-of-state=planetary) under build/planetary,
# shows `eoskit info` and a short `eoskit eval` demo, then runs the main job,
# examples/GiantImpact/run.sh: `eoskit planet` makes the ICs (a Tillotson
# iron/granite target and impactor, 1e4 particles), `eoskit sph` runs them
# with self-gravity to t = 4000 s (progress lines), and a PNG of the collision
# is drawn.  Outputs in build/planetary/giant_impact/.  Extra arguments go to
# configure.  The Sod shock tube demo is `eoskit sph --demo sod`.
set -euo pipefail
top=$(cd "$(dirname "$0")" && pwd)
"$top/tools/ensure-deps.sh"
if [ ! -x "$top/configure" ] || [ "$top/configure.ac" -nt "$top/configure" ]; then
  (cd "$top" && autoreconf -fi >/dev/null 2>&1)
fi
dir="$top/build/planetary"
mkdir -p "$dir"
cd "$dir"
[ -f Makefile ] || "$top/configure" --with-equation-of-state=planetary "$@" >configure.log 2>&1 ||
  { tail -n 20 configure.log; exit 1; }
echo "building eoskit (planetary) in $dir (log: make.log) ..."
make -j"$(nproc 2>/dev/null || echo 2)" >make.log 2>&1 || { tail -n 30 make.log; exit 1; }
echo "\$ eoskit info"
./src/eoskit info
echo
echo "\$ printf '100 8000 1e6\n101 2700 1e6\n0 1.225 2.1e5\n' | eoskit eval   # MAT_ID RHO U -> MAT_ID RHO U P C_S T S (SI)"
printf '100 8000 1e6\n101 2700 1e6\n0 1.225 2.1e5\n' | ./src/eoskit eval
echo
echo "\$ examples/GiantImpact/run.sh --output build/planetary/giant_impact   # the main job"
EOSKIT="$dir/src/eoskit" "$top/examples/GiantImpact/run.sh" --output "$dir/giant_impact"
