#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Examples run unchanged in SWIFT and in eoskit sph, side by side on the same
# IC and the same parameter file (issue 17; the figures in each example's
# README).
#
#   compare_swift.sh --swift PATH [--eoskit PATH] [--threads K] [--work DIR]
#                    [--examples sod3d,sod3d_large,giant]
#
# PATH: a SWIFT binary configured --with-hydro=planetary
# --with-equation-of-state=planetary --with-kernel=wendland-C2 (the examples'
# kernel; SWIFT compiles its kernel in, eoskit reads SPH:kernel).
#   sod3d        examples/SodShock_3D at N = 24,624 (run.sh's IC), L1 of check.py
#   sod3d_large  the same at N = 99,792 (run.sh --large)
#   giant        examples/GiantImpact (README's main job: 1e4 particles, self-gravity,
#                t = 0 -> 4000 s), check.py's energy and angular momentum, and the
#                bound remnant of bench/impact/remnant.py
# The two codes run one after the other on K threads (default 1).  Per code:
# wall time of the process, steps, particle updates per second (SWIFT: the sum
# of its timesteps file's updates column over the wall time; eoskit: the same
# from its summary's steps x N), and the example's figures.  The parameter
# files are used as shipped: nothing is edited for either code.
# Not a test: the figures are measured, not checked.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
ex=$top/examples
. "$here/../swift_common.sh"
swift="" eoskit="" threads=1 work="" examples=sod3d,sod3d_large,giant
while [ $# -gt 0 ]; do
  case "$1" in
    --swift) swift=$2; shift ;;
    --eoskit) eoskit=$2; shift ;;
    --threads) threads=$2; shift ;;
    --work) work=$2; shift ;;
    --examples) examples=$2; shift ;;
    -h | --help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "compare_swift.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
die() { echo "compare_swift.sh: error: $*" >&2; exit 2; }
[ -n "$swift" ] && [ -x "$swift" ] || die "give --swift PATH (a SWIFT binary, see --help)"
eoskit=${eoskit:-$(command -v eoskit || true)}
[ -n "$eoskit" ] && [ -x "$eoskit" ] || die "no eoskit program (give --eoskit PATH)"
"$eoskit" info 2>/dev/null | grep -q planetary ||
  die "$eoskit is not a planetary build (configure --with-equation-of-state=planetary)"
PYTHON=${PYTHON:-/usr/bin/python3}
work=${work:-$(mktemp -d /tmp/eoskit_examples_swift.XXXXXX)}
mkdir -p "$work"
work=$(cd "$work" && pwd)

now() { date +%s.%N; }
# row CODE DIR WALL N: one line of the table from the run's logs.
row() {
  local steps updates
  if [ "$1" = SWIFT ]; then
    steps=$(swift_steps "$2")
    updates=$(swift_updates "$2")
  else
    steps=$(eoskit_steps "$2/run.log")
    updates=$(awk -v s="$steps" -v n="$4" 'BEGIN { printf "%.0f", s * n }')
  fi
  printf '| %s | %s s | %s | %.3g |' "$1" "$3" "$steps" \
    "$(awk -v u="$updates" -v w="$3" 'BEGIN { print u / w }')"
}
# both NAME PARAMS [SWIFT_FLAGS...]: runs SWIFT then eoskit in NAME/{swift,eoskit}
# on the parameter file PARAMS as shipped, the IC in NAME/.
both() {
  local name=$1 params=$2
  shift 2
  local d=$work/$name
  mkdir -p "$d/swift" "$d/eoskit"
  cp "$params" "$d/swift/" && cp "$params" "$d/eoskit/"
  local p
  p=$(basename "$params")
  for c in swift eoskit; do ln -sf ../"$(basename "$ic")" "$d/$c/"; done
  local t0
  t0=$(now)
  (cd "$d/swift" && "$swift" "$@" --threads="$threads" "$p" >run.log 2>&1) ||
    { tail -n 20 "$d/swift/run.log"; die "SWIFT failed on $name (log: $d/swift/run.log)"; }
  swift_wall=$(elapsed_since "$t0")
  t0=$(now)
  (cd "$d/eoskit" && "$eoskit" sph "$p" --threads "$threads" >run.log 2>&1) ||
    { tail -n 20 "$d/eoskit/run.log"; die "eoskit sph failed on $name (log: $d/eoskit/run.log)"; }
  eoskit_wall=$(elapsed_since "$t0")
}

sod() { # sod NAME NX NT
  local d=$work/$1
  mkdir -p "$d"
  ic=$d/sodShock.hdf5
  "$PYTHON" "$ex/SodShock_3D/makeIC.py" --nx "$2" --nt "$3" --out "$ic" >/dev/null
  local n
  n=$("$PYTHON" -c "import h5py; print(int(h5py.File('$ic')['Header'].attrs['NumPart_Total'][0]))")
  both "$1" "$ex/SodShock_3D/sodShock.yml" --hydro
  echo "== $1: examples/SodShock_3D, N = $n, $threads thread(s)"
  echo "| code | wall | steps | particle-updates/s | L1(rho) | L1(v) | L1(P) |"
  echo "|---|---|---|---|---|---|---|"
  for c in SWIFT eoskit; do
    local lc w
    lc=$(echo "$c" | tr A-Z a-z)
    [ "$c" = SWIFT ] && w=$swift_wall || w=$eoskit_wall
    local l1
    l1=$("$PYTHON" "$ex/SodShock_3D/check.py" --snapshot "$d/$lc/sodShock_0001.hdf5" |
      sed -n 's/.*L1(rho) = \([^ ]*\)  L1(v) = \([^ ]*\)  L1(P) = \([^ ]*\) .*/\1 | \2 | \3/p')
    echo "$(row "$c" "$d/$lc" "$w" "$n") $l1 |"
  done
  echo
}

giant() {
  local d=$work/giant
  mkdir -p "$d"
  (cd "$d" && "$eoskit" planet "$ex/GiantImpact/impact.yml" --output "$d" >planet.log 2>&1) ||
    { cat "$d/planet.log"; die "eoskit planet failed"; }
  ic=$d/giant_impact.hdf5
  local n
  n=$("$PYTHON" -c "import h5py; print(int(h5py.File('$ic')['Header'].attrs['NumPart_Total'][0]))")
  both giant "$ex/GiantImpact/giant_impact.yml" --hydro --self-gravity
  echo "== giant: examples/GiantImpact, N = $n, $threads thread(s), t = 0 -> 4000 s"
  echo "| code | wall | steps | particle-updates/s |"
  echo "|---|---|---|---|"
  echo "$(row SWIFT "$d/swift" "$swift_wall" "$n")"
  echo "$(row eoskit "$d/eoskit" "$eoskit_wall" "$n")"
  for c in swift eoskit; do
    echo "-- $c: examples/GiantImpact/check.py"
    local snaps
    snaps=$(ls "$d/$c"/snapshots/giant_impact_*.hdf5 | sort)
    # shellcheck disable=SC2086
    "$PYTHON" "$ex/GiantImpact/check.py" --ic "$ic" --statistics "$d/$c/statistics.txt" \
      $snaps | grep -v '^ *$' || true
  done
  "$PYTHON" "$top/bench/impact/remnant.py" "$(ls "$d/swift"/snapshots/giant_impact_*.hdf5 | sort |
    tail -n 1)" "$(ls "$d/eoskit"/snapshots/giant_impact_*.hdf5 | sort | tail -n 1)"
  echo
}

IFS=, read -r -a which <<<"$examples"
for e in "${which[@]}"; do
  case $e in
    sod3d) sod sod3d 38 24 ;;
    sod3d_large) sod sod3d_large 154 24 ;;
    giant) giant ;;
    *) die "unknown example $e (sod3d, sod3d_large, giant)" ;;
  esac
done
echo "runs and logs: $work"
