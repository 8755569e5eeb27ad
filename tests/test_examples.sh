#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# make check: small versions of the example scenes in examples/ (seconds each).
# Prints one PASS:/FAIL:/SKIP:/XFAIL: line per scene with its figures (N/A:
# for a scene this build cannot run, not counted); exits 0 if all that apply
# passed, 1 on a failure, 77 if no scene applies to this build.  XFAIL: a
# known failure, run and reported (tests/case_driver.sh).
# Uses $top_builddir/src/eoskit, $EOSKIT_EOS, $EOSKIT_GAMMA,
# $EOSKIT_HYDRO_DIMENSION (else read from src/eoskit_config.h),
# $EOSKIT_TABLE_MIRROR (the table folder, tests/tables.sh; a missing table
# skips its scene, or fails it with EOSKIT_REQUIRE_TABLES=1),
# /usr/bin/python3 with numpy + h5py.
set -u
top_builddir=${top_builddir:-..}
top_srcdir=${top_srcdir:-$(cd "$(dirname "$0")/.." && pwd)}
ex="$top_srcdir/examples"
EOSKIT="$top_builddir/src/eoskit"
[ -x "$EOSKIT" ] || { echo "SKIP: the eoskit program is not built (configure --disable-program)"; exit 77; }
PY=${PYTHON:-/usr/bin/python3}
export EOSKIT
eos=${EOSKIT_EOS:-}
gamma=${EOSKIT_GAMMA:-}
dim=${EOSKIT_HYDRO_DIMENSION:-}
[ -z "$dim" ] && dim=$(sed -n 's/^#define EOSKIT_HYDRO_DIMENSION \([0-9]\).*/\1/p' \
  "$top_builddir/src/eoskit_config.h" 2>/dev/null)
[ -z "$eos" ] && eos=$(sed -n 's/^#define EOSKIT_EOS_NAME "\(.*\)"/\1/p' "$top_builddir/src/eoskit_config.h")
[ -z "$gamma" ] && gamma=$(sed -n 's/^#define EOSKIT_GAMMA_NAME "\(.*\)"/\1/p' "$top_builddir/src/eoskit_config.h")
tables=${EOSKIT_TABLE_MIRROR:-}
# shellcheck disable=SC1091  # tests/tables.sh
. "$top_srcdir/tests/tables.sh"
NA=78 XFAIL=79 XPASS=80  # scene results besides 0 (pass), 77 (skip), other (fail)
if [ ! -x "$EOSKIT" ]; then echo "FAIL: no $EOSKIT"; exit 1; fi
if ! "$PY" -c 'import numpy, h5py' 2>/dev/null; then
  echo "SKIP: all examples ($PY lacks numpy/h5py: apt-get install python3-numpy python3-h5py)"
  exit 77
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/eoskit_examples.XXXXXX")
trap 'rm -rf "$work"' EXIT
pass=0 fail=0 skip=0 napp=0 xfail=0
result() { # result NAME STATUS LOGFILE
  local figs; figs=$(grep -v '^eoskit' "$3" | grep -E "L1|convergence|plateau|SquareTest|LayeredShockTube|^Stability .*: to t|FAILED|: M = .* kg, R = |interior [0-9]+: median|^GiantImpact:" | tr '\n' ' ')
  case $2 in
    0) echo "PASS: $1: $figs"; pass=$((pass + 1)) ;;
    77) echo "SKIP: $1: $(cat "$3")"; skip=$((skip + 1)) ;;
    "$NA") echo "N/A: $1: $(cat "$3")"; napp=$((napp + 1)) ;;
    "$XFAIL") echo "XFAIL: $1: known failure: $figs"; xfail=$((xfail + 1)) ;;
    "$XPASS") echo "XPASS: $1: a known failure now passes: update tests/test_examples.sh: $figs"
      fail=$((fail + 1)) ;;
    *) echo "FAIL: $1: $figs"; sed 's/^/    /' "$3" | tail -n 20; fail=$((fail + 1)) ;;
  esac
}
need_tables() { # need_tables FILE...: 0, or prints why and returns 77 (skip) or 1
  local why
  why=$(eoskit_missing_tables "$tables" "$@")
  [ -z "$why" ] && return 0
  if eoskit_tables_required; then echo "$why (EOSKIT_REQUIRE_TABLES=1)"; return 1; fi
  echo "$why"
  return 77
}
sod_ok() { # Sod needs gamma 5/3 with ideal-gas or planetary (material 0)
  [ "$gamma" = 5/3 ] && { [ "$eos" = ideal-gas ] || [ "$eos" = planetary ]; }
}
run_scene() { # run_scene NAME FUNCTION
  local d="$work/$1" st
  mkdir -p "$d"
  (cd "$d" && "$2") >"$d/log" 2>&1; st=$?
  result "$1" $st "$d/log"
}

sod1d() {
  sod_ok && [ "$dim" = 1 ] || { echo "needs a 1D build, ideal-gas or planetary, gamma 5/3 (this: $eos $gamma ${dim}D)"; return $NA; }
  "$PY" "$ex/SodShock_1D/check.py" --params "$ex/SodShock_1D/sodShock.yml" --eoskit "$EOSKIT" \
    --ladder 200,400 --max-l1 0.01 --min-slope 0.5
}
sod3d() {
  sod_ok && [ "$dim" = 3 ] || { echo "needs a 3D build, ideal-gas or planetary, gamma 5/3 (this: $eos $gamma ${dim}D)"; return $NA; }
  "$PY" "$ex/SodShock_3D/check.py" --params "$ex/SodShock_3D/sodShock.yml" --eoskit "$EOSKIT" \
    --ladder 16,24 --nt 12 --max-l1 0.025 --min-slope 0.5
}
planar() {
  [ "$eos" = planetary ] && [ "$dim" = 3 ] || { echo "needs a planetary 3D build (this: $eos ${dim}D)"; return $NA; }
  "$PY" "$ex/PlanarImpact/makeIC.py" --mat 101 --rho0 2680 --u0 0 --v 500 --nx 40 --nt 6 \
    --out planarImpact_granite.hdf5 &&
  "$EOSKIT" sph "$ex/PlanarImpact/planarImpact_granite.yml" --quiet &&
  "$PY" "$ex/PlanarImpact/check.py" planarImpact_granite_0001.hdf5 --max-error 0.05
}
planar_iron() {
  [ "$eos" = planetary ] && [ "$dim" = 3 ] || { echo "needs a planetary 3D build (this: $eos ${dim}D)"; return $NA; }
  need_tables SESAME_iron_2140.txt || return $?
  "$PY" "$ex/PlanarImpact/makeIC.py" --mat 300 --rho0 7850 --u0 0 --v 500 --nx 40 --nt 6 \
    --out planarImpact_iron.hdf5 &&
  "$EOSKIT" sph "$ex/PlanarImpact/planarImpact_iron.yml" --quiet --tables "$tables" &&
  "$PY" "$ex/PlanarImpact/check.py" planarImpact_iron_0001.hdf5 --tables "$tables" --max-error 0.08
}
square_ideal() {
  sod_ok && [ "$dim" = 3 ] || { echo "needs a 3D build, ideal-gas or planetary, gamma 5/3 (this: $eos $gamma ${dim}D)"; return $NA; }
  "$PY" "$ex/SquareTest/makeIC.py" --case ideal --n 24 --out square_ideal.hdf5 &&
  sed 's/time_end: .*/time_end:   0.1/; s/delta_time: .*/delta_time: 0.1/' \
    "$ex/SquareTest/square_ideal.yml" > square_ideal.yml &&
  "$EOSKIT" sph square_ideal.yml --quiet &&
  "$PY" "$ex/SquareTest/check.py" square_ideal_0001.hdf5 --max-blip 2 --max-drift 1 \
    --max-pressure-error 0.1 --max-floor 0.01
}
square_planetary() {
  [ "$eos" = planetary ] && [ "$dim" = 3 ] || { echo "needs a planetary 3D build (this: $eos ${dim}D)"; return $NA; }
  "$PY" "$ex/SquareTest/makeIC.py" --case planetary --n 24 --out square_planetary.hdf5 &&
  sed 's/time_end: .*/time_end:   5e-5/; s/delta_time: .*/delta_time: 5e-5/' \
    "$ex/SquareTest/square_planetary.yml" > square_planetary.yml &&
  "$EOSKIT" sph square_planetary.yml --quiet &&
  "$PY" "$ex/SquareTest/check.py" square_planetary_0001.hdf5 --max-drift 1 || return 1
  # Pressure equilibrium is lost at the stiff granite-water contact with
  # standard SPH (examples/SquareTest/README.md): a known failure.
  if "$PY" "$ex/SquareTest/check.py" square_planetary_0001.hdf5 --max-pressure-error 0.1 \
      --max-floor 0.01 >criterion.log; then
    return $XPASS
  fi
  return $XFAIL
}
# Hydro stability, small versions (doc/stability.md has the long runs): a few sound
# crossings, a snapshot each half crossing, the time series of tools/stability.py.
square_ideal_stability() {
  sod_ok && [ "$dim" = 3 ] || { echo "needs a 3D build, ideal-gas or planetary, gamma 5/3 (this: $eos $gamma ${dim}D)"; return $NA; }
  "$PY" "$ex/SquareTest/makeIC.py" --case ideal --n 16 --out square_ideal.hdf5 &&
  sed 's/time_end: .*/time_end:   1.0/; s/delta_time: .*/delta_time: 0.25/' \
    "$ex/SquareTest/square_ideal_long.yml" > long.yml &&
  "$EOSKIT" sph long.yml --quiet &&
  "$PY" "$ex/tools/stability.py" square_ideal_long_0000.hdf5 --cross 1:0.5 --title "SquareTest ideal" \
    --max-energy 1e-3 --max-edge 1.5 --max-mach 0.3
}
square_planetary_stability() {
  [ "$eos" = planetary ] && [ "$dim" = 3 ] || { echo "needs a planetary 3D build (this: $eos ${dim}D)"; return $NA; }
  "$PY" "$ex/SquareTest/makeIC.py" --case planetary --n 16 --out square_planetary.hdf5 &&
  sed 's/time_end: .*/time_end:   4e-4/; s/delta_time: .*/delta_time: 1e-4/' \
    "$ex/SquareTest/square_planetary_long.yml" > long.yml &&
  "$EOSKIT" sph long.yml --quiet &&
  "$PY" "$ex/tools/stability.py" square_planetary_long_0000.hdf5 --cross 1:0.5 \
    --title "SquareTest planetary" --max-energy 0.05 --max-edge 1.5 --max-mach 0.3
}
slab() {
  [ "$eos" = planetary ] && [ "$dim" = 3 ] || { echo "needs a planetary 3D build (this: $eos ${dim}D)"; return $NA; }
  "$PY" "$ex/SettledSlab/makeIC.py" --nx 32 --nt 6 --out slab_in.hdf5 &&
  sed 's/time_end: .*/time_end:   1e-4/; s/delta_time: .*/delta_time: 1e-4/' \
    "$ex/SettledSlab/slab_settle.yml" > settle.yml &&
  "$EOSKIT" sph settle.yml --quiet &&
  "$PY" "$ex/SettledSlab/makeIC.py" --from slab_settle_0001.hdf5 --out slab_in.hdf5 &&
  sed 's/time_end: .*/time_end:   4e-4/; s/delta_time: .*/delta_time: 1e-4/' \
    "$ex/SettledSlab/slab.yml" > slab.yml &&
  "$EOSKIT" sph slab.yml --quiet &&
  "$PY" "$ex/tools/stability.py" slab_0000.hdf5 --cross 1:0.5 --title "SettledSlab" \
    --max-energy 1e-3 --max-edge 1 --max-mach 0.05
}
layered() {
  [ "$eos" = planetary ] && [ "$dim" = 3 ] || { echo "needs a planetary 3D build (this: $eos ${dim}D)"; return $NA; }
  need_tables SESAME_iron_2140.txt SESAME_water_7154.txt || return $?
  mkdir -p only && ln -sf "$(cd "$tables" && pwd)"/SESAME_iron_2140.txt \
    "$(cd "$tables" && pwd)"/SESAME_water_7154.txt only/ &&
  "$PY" "$ex/LayeredShockTube/makeIC.py" --n 32 --out layered.hdf5 &&
  "$EOSKIT" sph "$ex/LayeredShockTube/layered.yml" --quiet --tables only &&
  "$PY" "$ex/LayeredShockTube/check.py" layered_0001.hdf5 --max-energy 0.05
}

# Planets (examples/Planets): profile, particles, their SPH density error, the IC
# checked and read back by eoskit sph; the plot (matplotlib: ~2 s) for earth_like only.
plot_opt() { [ "$plot" = yes ] && "$PY" -c 'import matplotlib' 2>/dev/null || echo --no-plot; }
planet_case() { # planet_case NAME N PLOT(yes|no) [TABLE...]
  local name=$1 n=$2 plot=$3; shift 3
  [ "$eos" = planetary ] && [ "$dim" = 3 ] || { echo "needs a planetary 3D build (this: $eos ${dim}D)"; return $NA; }
  for t in "$@"; do
    [ -f "$tables/$t" ] || { echo "no $t in EOSKIT_TABLE_MIRROR='$tables'"; return 77; }
  done
  # shellcheck disable=SC2046
  "$EOSKIT" planet "$ex/Planets/$name.yml" --tables "${tables:-.}" --particles "$n" --check \
    $(plot_opt) || return 1
  if [ -z "$(plot_opt)" ]; then
    for f in *_profile.png; do [ -s "$f" ] || { echo "no plot $f"; return 1; }; done
  fi
}
sph_reads() { # sph_reads IC: eoskit sph takes one step from the IC unchanged
  printf 'TimeIntegration:\n  time_end: 1\n  dt_max: 1\nSnapshots:\n  basename: read\n  delta_time: 1\nInitialConditions:\n  file_name: %s\n' \
    "$1" >read.yml
  "$EOSKIT" sph read.yml --quiet --tables "${tables:-.}" >sph.log 2>&1 || { cat sph.log; return 1; }
  echo "eoskit sph read $1: $(grep -c . sph.log) summary lines"
}
planets_earth() {
  planet_case earth_like 3000 yes && sph_reads earth_like.hdf5 &&
  "$PY" "$ex/Planets/check.py" --profile earth_like_profile.tsv --ic earth_like.hdf5
}
planets_impact() {
  planet_case impact 4000 no && sph_reads impact.hdf5 &&
  "$PY" "$ex/Planets/check.py" --profile impact_target_profile.tsv \
    --profile impact_impactor_profile.tsv --ic impact.hdf5 --impact
}
planets_sesame() {
  planet_case sesame_planet 2000 no SESAME_iron_2140.txt SESAME_basalt_7530.txt &&
  "$PY" "$ex/Planets/check.py" --profile sesame_planet_profile.tsv --ic sesame_planet.hdf5
}
planets_ice_giant() {
  planet_case ice_giant 2000 no HM80_rock.txt HM80_ice.txt HM80_HHe.txt &&
  "$PY" "$ex/Planets/check.py" --profile ice_giant_profile.tsv --ic ice_giant.hdf5
}
# The README's main job (examples/GiantImpact/run.sh) at 1000 particles to t = 1000 s
# (contact at 458 s): ICs, run, check (energy, angular momentum, the bodies touch), PNG.
giant_impact() {
  [ "$eos" = planetary ] && [ "$dim" = 3 ] || { echo "needs a planetary 3D build (this: $eos ${dim}D)"; return $NA; }
  "$PY" -c 'import matplotlib' 2>/dev/null ||
    { echo "$PY lacks matplotlib (apt-get install python3-matplotlib)"; return 77; }
  PYTHON="$PY" "$ex/GiantImpact/run.sh" --output . --particles 1000 --time-end 1000 --frames 3 ||
    return 1
  [ -s giant_impact.png ] || { echo "no giant_impact.png"; return 1; }
  [ -s snapshots/giant_impact_0002.hdf5 ] || { echo "no snapshot at t = 1000"; return 1; }
}

run_scene SodShock_1D sod1d
run_scene SodShock_3D sod3d
run_scene PlanarImpact_granite planar
run_scene PlanarImpact_iron planar_iron
run_scene SquareTest_ideal square_ideal
run_scene SquareTest_planetary square_planetary
run_scene LayeredShockTube layered
run_scene SquareTest_ideal_stability square_ideal_stability
run_scene SquareTest_planetary_stability square_planetary_stability
run_scene SettledSlab slab
run_scene Planets_earth_like planets_earth
run_scene Planets_impact planets_impact
run_scene Planets_sesame planets_sesame
run_scene Planets_ice_giant planets_ice_giant
run_scene GiantImpact giant_impact
# Not the "N passed, N failed" form: only check.sh prints that line.
echo "examples: scenes passed $pass, failed $fail, skipped $skip, known failures $xfail, not for this build $napp"
[ $fail -gt 0 ] && exit 1
[ $((pass + xfail)) -eq 0 ] && exit 77
exit 0
