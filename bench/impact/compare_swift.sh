#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# The giant impact of examples/Planets/impact.yml in eoskit sph and in SWIFT,
# side by side on the same IC and parameter file (doc/sph.md, "Against SWIFT").
#
#   compare_swift.sh --swift PATH [--eoskit PATH] [--particles N] [--time-end T]
#                    [--threads K] [--together] [--work DIR]
#
# PATH: a SWIFT binary built --with-hydro=planetary
# --with-equation-of-state=planetary (stock SWIFT, or SWIFT with eoskit's
# adapter: doc/swift.md).  Makes the IC with `eoskit planet` (N particles,
# default 2e4), writes one SWIFT parameter file (internal units 1e24 kg,
# 1e6 m, 1 s; cubic spline at eta 1.2348, CFL 0.2, alpha 1.5; self-gravity
# with the geometric MAC at theta_cr 0.5 and a softening of 1e5 m) that both
# codes read (eoskit's copy adds SPH:kernel: cubic_spline, SWIFT's default
# kernel), runs the two one after the other on K threads (default 2) to T
# seconds (default 8000; the bodies touch at 2725 s) -- with --together at
# the same time, so both see the same machine load -- and prints per code:
# wall time, steps, particle updates per second (SWIFT: the sum of its
# timesteps file's updates column), and remnant.py's bound mass of the
# largest remnant with its material fractions at the last snapshot.
# Not a test: the figures are measured, not checked.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
. "$here/../swift_common.sh"
swift="" eoskit="" n=2e4 t_end=8000 threads=2 work="" together=0
while [ $# -gt 0 ]; do
  case "$1" in
    --swift) swift=$2; shift ;;
    --eoskit) eoskit=$2; shift ;;
    --particles) n=$2; shift ;;
    --time-end) t_end=$2; shift ;;
    --threads) threads=$2; shift ;;
    --together) together=1 ;;
    --work) work=$2; shift ;;
    -h | --help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "compare_swift.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
die() { echo "compare_swift.sh: error: $*" >&2; exit 2; }
[ -n "$swift" ] || die "give --swift PATH (a SWIFT binary built with planetary hydro and EoS)"
[ -x "$swift" ] || die "$swift is not an executable"
eoskit=${eoskit:-$(command -v eoskit || true)}
[ -n "$eoskit" ] && [ -x "$eoskit" ] || die "no eoskit program (give --eoskit PATH)"
"$eoskit" info 2>/dev/null | grep -q planetary ||
  die "$eoskit is not a planetary build (configure --with-equation-of-state=planetary)"
PYTHON=${PYTHON:-/usr/bin/python3}
work=${work:-$(mktemp -d /tmp/eoskit_impact_swift.XXXXXX)}
mkdir -p "$work/swift" "$work/eoskit"
work=$(cd "$work" && pwd)
cd "$work"

sed -e "s/^\( *number: *\).*/\1$n/" -e 's/^\( *file: *\).*/\1impact.hdf5/' \
  "$top/examples/Planets/impact.yml" >impact.yml
"$eoskit" planet impact.yml >planet.log 2>&1 || { cat planet.log; die "eoskit planet failed"; }

cat >params.yml <<EOF
InternalUnitSystem:
  UnitMass_in_cgs:     1e27
  UnitLength_in_cgs:   1e8
  UnitVelocity_in_cgs: 1e8
  UnitCurrent_in_cgs:  1
  UnitTemp_in_cgs:     1
InitialConditions:
  file_name: ../impact.hdf5
  periodic:  0
TimeIntegration:
  time_begin: 0
  time_end:   $t_end
  dt_min:     1e-6
  dt_max:     100
Snapshots:
  basename:   impact
  time_first: 0
  delta_time: $t_end
Statistics:
  time_first: 0
  delta_time: 500
Restarts:
  enable: 0
SPH:
  resolution_eta:   1.2348
  delta_neighbours: 0.1
  CFL_condition:    0.2
  h_max:            10.0
  viscosity_alpha:  1.5
Gravity:
  eta:                           0.025
  MAC:                           geometric
  epsilon_fmm:                   0.001
  theta_cr:                      0.5
  max_physical_baryon_softening: 0.1
Scheduler:
  max_top_level_cells: 16
EoS:
  planetary_use_Til_iron:    1
  planetary_use_Til_granite: 1
EOF
cp params.yml swift/params.yml
sed 's/^\(  viscosity_alpha: .*\)$/\1\n  kernel:           cubic_spline/' params.yml >eoskit/params.yml

run_swift() {
  (cd swift && "$swift" --hydro --self-gravity --threads="$threads" params.yml >swift.log 2>&1) ||
    { tail -n 20 swift/swift.log; echo "SWIFT failed (log: $work/swift/swift.log)" >&2; return 1; }
}
run_eoskit() {
  (cd eoskit && "$eoskit" sph params.yml --threads "$threads" --output . >eoskit.log 2>&1) ||
    { tail -n 20 eoskit/eoskit.log; echo "eoskit sph failed (log: $work/eoskit/eoskit.log)" >&2; return 1; }
}
echo "=== SWIFT: $swift --hydro --self-gravity --threads=$threads (N = $n, t = 0 -> $t_end s)"
echo "=== eoskit: $eoskit sph --threads $threads"
if [ "$together" = 1 ]; then
  echo "    (the two at the same time)"
  t0=$(date +%s.%N)
  { if run_swift; then echo 0; else echo 1; fi >swift/rc; elapsed_since "$t0" >swift/wall; } &
  { if run_eoskit; then echo 0; else echo 1; fi >eoskit/rc; elapsed_since "$t0" >eoskit/wall; } &
  wait
  [ "$(cat swift/rc)" = 0 ] && [ "$(cat eoskit/rc)" = 0 ] || die "a run failed (above)"
  swift_wall=$(cat swift/wall) eoskit_wall=$(cat eoskit/wall)
else
  t0=$(date +%s.%N)
  run_swift || die "SWIFT failed"
  swift_wall=$(elapsed_since "$t0")
  t0=$(date +%s.%N)
  run_eoskit || die "eoskit sph failed"
  eoskit_wall=$(elapsed_since "$t0")
fi

# eoskit prints its rate in the summary.
swift_steps=$(swift_steps swift)
swift_updates=$(swift_updates swift)
eoskit_steps=$(eoskit_steps eoskit/eoskit.log)
eoskit_ups=$(awk '/particle-updates/ { print $3 }' eoskit/eoskit.log)
last() { ls "$1"/impact_*.hdf5 | sort | tail -n 1; }
printf '\n| code | wall [s] | steps | particle-updates/s |\n|---|---|---|---|\n'
printf '| SWIFT | %s | %s | %.3g |\n' "$swift_wall" "$swift_steps" \
  "$(awk -v u="$swift_updates" -v w="$swift_wall" 'BEGIN { print u / w }')"
printf '| eoskit sph | %s | %s | %s |\n\n' "$eoskit_wall" "$eoskit_steps" "$eoskit_ups"
"$PYTHON" "$here/remnant.py" "$(last swift)" "$(last eoskit)"
echo "runs and logs: $work"
