#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Particle-updates per second of `eoskit sph` on the Sod 3D scene, at two sizes
# (24,624 and 99,792 particles: SWIFT's reference runs) and 1 and 2 threads.
# Runs t = 0 -> 0.05 (a quarter of the scene) without snapshots and prints a
# table: one line per size and thread count.
#   ./bench.sh [THREADS...]     (default: 1 2; REPEATS=3 runs each, the fastest is shown)
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/common.sh
require_build "ideal-gas planetary" 3 5/3
threads=("$@"); [ ${#threads[@]} -eq 0 ] && threads=(1 2)
repeats=${REPEATS:-3}
work=$(mktemp -d /tmp/eoskit_bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
sed -e 's/^\(  *time_end: *\).*/\10.05/' sodShock.yml > "$work/bench.yml"
printf '%-10s %-8s %-8s %-14s %s\n' N threads steps updates/s wall
for size in "38 24" "154 24"; do
  set -- $size
  "$PYTHON" makeIC.py --nx "$1" --nt "$2" --out "$work/sodShock.hdf5" >/dev/null
  for t in "${threads[@]}"; do
    best=
    for r in $(seq "$repeats"); do # the fastest of the repeats: a shared VM varies
      out=$(cd "$work" && "$EOSKIT" sph bench.yml --threads "$t" --quiet --no-snapshots)
      ups=$(printf '%s\n' "$out" | awk '/particle-updates/{print $3}')
      if [ -z "$best" ] || awk -v a="$ups" -v b="$best_ups" 'BEGIN{exit !(a > b)}'; then
        best=$out best_ups=$ups
      fi
    done
    n=$(printf '%s\n' "$best" | awk '/particles  /{print $3}')
    steps=$(printf '%s\n' "$best" | awk '/steps  /{print $3}')
    wall=$(printf '%s\n' "$best" | sed -n 's/.*wall time *: \(.*\) (.*/\1/p')
    printf '%-10s %-8s %-8s %-14s %s\n' "$n" "$t" "$steps" "$best_ups" "$wall"
  done
done
