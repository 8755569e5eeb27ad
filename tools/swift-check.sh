#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit's SWIFT integration check (doc/swift.md).
#
#   tools/swift-check.sh [--work DIR] [--reuse] [--jobs N] [--only CASE,...] SWIFT_SOURCE_DIR
#
# Builds SWIFT twice from SWIFT_SOURCE_DIR (copies; the folder itself is not
# changed): stock, and with eoskit applied by the installed
# eoskit-swift-setup; both --with-hydro=planetary
# --with-equation-of-state=planetary, each with its MPI binary.  Then runs
# short versions of SWIFT's examples/Planetary that need no download and of
# eoskit's planar impact, and prints:
#   - every snapshot pressure against eoskit's P(rho, u, material)
#     (tools/swift_snapshot_check.c);
#   - stock SWIFT against SWIFT-with-eoskit with EoS:planetary_soundspeed:
#     swift, after the same steps: per field bit-identical or the largest
#     difference;
#   - the runs on 1 and 2 threads and with mpirun -np 2 (table cache, rank 0
#     first) complete; a run restarted from SWIFT's restart files rebuilds the
#     same materials (from the text tables and from the cache) and is
#     compared with the uninterrupted run, stock SWIFT alongside;
#   - SWIFT's start-up time for each example's materials, stock and eoskit;
#   - what the thermodynamic c_s changes: steps, interface pressure of the
#     planetary square, the planar impacts' Hugoniot plateau.
# Exits 1 if a check fails.  Needs: an installed planetary eoskit found by
# pkg-config (PKG_CONFIG_PATH), the table mirror (EOSKIT_TABLE_MIRROR, else
# ../shared/eos_tables next to this source tree), SWIFT's build dependencies
# (autoconf, automake, libtool, an MPI compiler, HDF5, GSL, FFTW; doc/swift.md),
# /usr/bin/python3 with numpy, h5py, scipy, and mpirun for the MPI run.
# --reuse keeps builds and ICs of an earlier run in the same --work folder
# when their inputs are unchanged (a build stopped during make is finished
# in place); --only runs some of the cases (sod, square,
# square_planetary, impact_granite, impact_hm80, impact_iron).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
work="${TMPDIR:-/tmp}/eoskit-swift-check"
reuse=0
jobs=2
only=""

src=""
while [ $# -gt 0 ]; do
  case "$1" in
    --work) work=$2; shift ;;
    --reuse) reuse=1 ;;
    --jobs) jobs=$2; shift ;;
    --only) only=$2; shift ;;
    -h | --help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "swift-check.sh: unknown option $1" >&2; exit 2 ;;
    *) src=$1 ;;
  esac
  shift
done
die() { echo "swift-check.sh: error: $*" >&2; exit 2; }
[ -n "$src" ] || die "give the SWIFT source folder (see --help)"
src=$(cd "$src" && pwd)
hdr="$src/src/equation_of_state/planetary/equation_of_state.h"
[ -f "$hdr" ] && [ -x "$src/autogen.sh" ] || die "$src is not a SWIFT source tree"
[ ! -e "$src/config.status" ] ||
  die "$src was configured in place; give an unconfigured SWIFT tree (a fresh git clone)"
PYTHON=${PYTHON:-/usr/bin/python3}
pkg-config --exists eoskit || die "pkg-config finds no eoskit (install it, set PKG_CONFIG_PATH)"
eoskit_prefix=$(pkg-config --variable=prefix eoskit)
eoskit_inc=$(pkg-config --variable=includedir eoskit)
eoskit_lib=$(pkg-config --variable=libdir eoskit)
setup="$eoskit_prefix/bin/eoskit-swift-setup"
export EOSKIT="$eoskit_prefix/bin/eoskit"
[ -x "$setup" ] && [ -x "$EOSKIT" ] || die "no eoskit-swift-setup or eoskit in $eoskit_prefix/bin"
grep -q 'EOSKIT_EOS_NAME "planetary"' "$eoskit_inc/eoskit/eoskit_config.h" ||
  die "the installed eoskit ($eoskit_prefix) is not a planetary build"
tables=${EOSKIT_TABLE_MIRROR:-$top/../shared/eos_tables}
[ -d "$tables" ] || die "no table mirror at $tables (set EOSKIT_TABLE_MIRROR)"
tables=$(cd "$tables" && pwd)
mpirun=${MPIRUN:-mpirun}
mpiflags=()
[ "$(id -u)" = 0 ] && mpiflags=(--allow-run-as-root --oversubscribe)
mkdir -p "$work"
work=$(cd "$work" && pwd)
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
say() { echo; echo "== $*"; }

commit=${SWIFT_COMMIT:-$(git -C "$src" rev-parse HEAD 2>/dev/null || echo unknown)}
say "SWIFT $commit ($src), planetary header SHA-256 $(sha256sum "$hdr" | cut -d' ' -f1)"
echo "eoskit $(pkg-config --modversion eoskit) at $eoskit_prefix; tables $tables; work $work"

# ------------------------------------------------------------------ builds --
tree_hash() { (cd "$1" && find . -path ./.git -prune -o -type f -print0 | sort -z |
  xargs -0 sha256sum | sha256sum | cut -d' ' -f1); }
src_hash=$(tree_hash "$src")
eoskit_hash=$( (tree_hash "$eoskit_inc/eoskit"; sha256sum "$eoskit_lib"/libeoskit.so*) |
  sha256sum | cut -d' ' -f1)

build() { # stock|eoskit
  local v=$1 d="$work/build-$1" stamp="$src_hash"
  [ "$v" = eoskit ] && stamp="$src_hash $eoskit_hash"
  local t0=$SECONDS
  if [ $reuse = 1 ] && [ -x "$d/swift" ] && [ "$(cat "$d/.check-stamp" 2>/dev/null)" = "$stamp" ]; then
    echo "$v: reusing the build in $d"
    return
  fi
  if [ $reuse = 1 ] && [ -f "$d/config.status" ] &&
    [ "$(cat "$d/.check-started" 2>/dev/null)" = "$stamp" ]; then
    # Same inputs, configured, stopped during make: make finishes it.
    echo "$v: resuming the interrupted build in $d (make -j$jobs >>make.log)"
    (cd "$d" && make -j"$jobs" >>make.log 2>&1) ||
      { tail -30 "$d/make.log"; die "the $v build failed"; }
  else
    rm -rf "$d"
    mkdir -p "$d"
    (cd "$src" && tar --exclude=./.git -cf - .) | (cd "$d" && tar -xf -)
    echo "$stamp" >"$d/.check-started"
    local flags=()
    if [ "$v" = eoskit ]; then
      "$setup" "$d" | sed 's/^/  /'
      flags=(CFLAGS="$(pkg-config --cflags eoskit)" LIBS="$(pkg-config --libs eoskit)")
    fi
    echo "$v: building in $d (make -j$jobs; the logs are there)"
    (cd "$d" && ./autogen.sh >autogen.log 2>&1 &&
      ./configure --with-hydro=planetary --with-equation-of-state=planetary "${flags[@]}" \
        >configure.log 2>&1 && make -j"$jobs" >make.log 2>&1) ||
      { tail -30 "$d/make.log" "$d/configure.log" 2>/dev/null; die "the $v build failed"; }
  fi
  echo "$stamp" >"$d/.check-stamp"
  echo "$v: built in $((SECONDS - t0)) s: $(cd "$d" && ls swift swift_mpi 2>/dev/null | tr '\n' ' ')"
}
say "Builds (--with-hydro=planetary --with-equation-of-state=planetary)"
build stock
build eoskit
stock="$work/build-stock"
eos="$work/build-eoskit"
ldd "$eos/swift" | grep -q libeoskit || fail "SWIFT-with-eoskit does not link libeoskit"
have_mpi=1
[ -x "$eos/swift_mpi" ] && [ -x "$stock/swift_mpi" ] && command -v "$mpirun" >/dev/null ||
  { have_mpi=0; fail "no swift_mpi or mpirun: the MPI run cannot be made"; }

# ------------------------------------------------------------------- cases --
ics="$work/ics"
mkdir -p "$ics"
checker="$work/swift_snapshot_check"
hdf5_cflags=$(pkg-config --cflags hdf5 2>/dev/null || echo -I/usr/include/hdf5/serial)
hdf5_libs=$(pkg-config --libs hdf5 2>/dev/null || echo -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5)
# shellcheck disable=SC2046,SC2086
cc -std=gnu99 -O2 -Wall -Wextra -Werror -o "$checker" "$here/swift_snapshot_check.c" \
  $(pkg-config --cflags eoskit) $hdf5_cflags $(pkg-config --libs eoskit) $hdf5_libs -lm \
  -Wl,-rpath,"$eoskit_lib"
ex="$src/examples/Planetary"
common=(-P TimeIntegration:dt_min:1e-12 -P Scheduler:max_top_level_cells:64)

# Each case: its folder of inputs (ICs + parameter file), the parameter file,
# the snapshot of the end, and the -P options.
declare -A yml final opts
make_ics() {
  local c=$1 d="$ics/$1"
  local recipe
  recipe="$(declare -f make_ics | sha256sum | cut -d' ' -f1) $src_hash"
  [ $reuse = 1 ] && [ "$(cat "$d/.done" 2>/dev/null)" = "$recipe" ] && return
  rm -rf "$d"
  mkdir -p "$d"
  case $c in
    sod) # SWIFT's set-up needs a glass download: eoskit's lattices at SWIFT's eta.
      cp "$ex/SodShock_3D/sodShock.yml" "$d/"
      (cd "$d" && "$PYTHON" "$top/examples/SodShock_3D/makeIC.py" --nx 16 --nt 20 \
        --params sodShock.yml --out sodShock.hdf5) ;;
    square)
      cp "$ex/SquareTest_3D/square_equal_spacing.yml" "$ex/SquareTest_3D/makeICEqualSpacing.py" "$d/"
      (cd "$d" && "$PYTHON" makeICEqualSpacing.py) ;;
    square_planetary)
      cp "$top/examples/SquareTest/square_planetary.yml" "$d/"
      (cd "$d" && "$PYTHON" "$top/examples/SquareTest/makeIC.py" --case planetary --n 24 --nz 8 \
        --out square_planetary.hdf5) ;;
    impact_granite | impact_hm80 | impact_iron)
      local mat=101 rho0=2680 u0=0
      [ $c = impact_hm80 ] && mat=202 rho0=2000 u0=1e4
      [ $c = impact_iron ] && mat=300 rho0=7850 u0=1e4
      cp "$top/examples/PlanarImpact/planarImpact_granite.yml" "$d/impact.yml"
      (cd "$d" && EOSKIT_TABLES="$tables" "$PYTHON" "$top/examples/PlanarImpact/makeIC.py" \
        --mat $mat --rho0 $rho0 --u0 $u0 --v 500 --nx 64 --nt 10 --out impact.hdf5) ;;
  esac >"$d/makeIC.log" 2>&1 || { cat "$d/makeIC.log"; die "ICs of $c"; }
  echo "$recipe" >"$d/.done"
}
cases=(sod square square_planetary impact_granite impact_hm80 impact_iron)
[ -n "$only" ] && IFS=, read -r -a cases <<<"$only"

yml[sod]=sodShock.yml
opts[sod]="-P TimeIntegration:time_end:0.05 -P Snapshots:delta_time:0.05"
final[sod]=sodShock_0001.hdf5
yml[square]=square_equal_spacing.yml
opts[square]="-P TimeIntegration:time_end:0.01 -P Snapshots:delta_time:0.01"
final[square]=square_equal_spacing_0001.hdf5
yml[square_planetary]=square_planetary.yml
opts[square_planetary]="-P TimeIntegration:time_end:5e-5 -P Snapshots:delta_time:5e-5 -P TimeIntegration:dt_max:1e-5 -P Statistics:delta_time:1e-4 -P EoS:planetary_use_Til_granite:1 -P EoS:planetary_use_Til_water:1"
final[square_planetary]=square_planetary_0001.hdf5
for c in impact_granite impact_hm80 impact_iron; do
  yml[$c]=impact.yml
  final[$c]=impact_0001.hdf5
  opts[$c]="-P Snapshots:basename:impact -P InitialConditions:file_name:impact.hdf5 -P TimeIntegration:dt_max:1e-5 -P Statistics:delta_time:1e-4"
done
opts[impact_granite]+=" -P EoS:planetary_use_Til_granite:1"
opts[impact_hm80]+=" -P EoS:planetary_use_HM80_rock:1 -P EoS:planetary_HM80_rock_table_file:$tables/HM80_rock.txt"
opts[impact_iron]+=" -P EoS:planetary_use_SESAME_iron:1 -P EoS:planetary_SESAME_iron_table_file:$tables/SESAME_iron_2140.txt"

say "SWIFT examples that need a download or tables the mirror lacks"
echo "SodShock_3D: SWIFT's makeIC.py reads glassCube_64/32.hdf5 (getGlass.sh downloads them);"
echo "  run here on eoskit's perfect lattices (examples/SodShock_3D/makeIC.py) with SWIFT's sodShock.yml"
for c in KelvinHelmholtz_EarthLike_3D RayleighTaylor_EarthLike_3D; do
  missing=""
  for t in ANEOS_forsterite_S19.txt ANEOS_Fe85Si15_S20.txt; do
    grep -q "$t" "$ex/$c"/*.yml && [ ! -f "$tables/$t" ] && missing+=" $t"
  done
  [ -z "$missing" ] && echo "$c: its tables are in the mirror, but this check does not run it" ||
    echo "$c: not run, the mirror lacks$missing"
done

# run CASE LABEL BINARY THREADS [MPI] -- EXTRA...: in $work/runs/CASE/LABEL.
run() {
  local c=$1 label=$2 bin=$3 threads=$4 np=$5
  shift 5
  local d="$work/runs/$c/$label"
  rm -rf "$d"
  mkdir -p "$d"
  cp "$ics/$c"/* "$d/"
  local cmd=("$bin" --hydro --threads="$threads" "${common[@]}")
  # shellcheck disable=SC2206
  cmd+=(${opts[$c]} "$@" "${yml[$c]}")
  [ "$np" -gt 1 ] && cmd=("$mpirun" "${mpiflags[@]}" -np "$np" "${cmd[@]}")
  echo "${cmd[*]}" >"$d/command.txt"
  if (cd "$d" && "${cmd[@]}" >run.log 2>&1); then
    [ -f "$d/${final[$c]}" ] || { fail "$c/$label: no final snapshot ${final[$c]}"; return 1; }
    return 0
  fi
  fail "$c/$label exited with an error (see $d/run.log)"
  tail -5 "$d/run.log"
  return 1
}
logline() { "$PYTHON" "$here/swift_check.py" log "$work/runs/$1/$2/run.log"; }
pcheck() { # case label
  local d="$work/runs/$1/$2"
  (cd "$d" && "$checker" "${final[$1]}") | sed 's/^/    /' || fail "$1/$2: pressures differ from eoskit's"
}

declare -A startup
for c in "${cases[@]}"; do
  say "$c"
  make_ics "$c"
  run "$c" stock "$stock/swift" 1 1 || continue
  run "$c" swiftcs "$eos/swift" 1 1 -P EoS:planetary_soundspeed:swift || continue
  run "$c" thermo "$eos/swift" 1 1 || continue
  echo "  stock SWIFT:                   $(logline "$c" stock)"
  echo "  eoskit, SWIFT's c_s:           $(logline "$c" swiftcs)"
  echo "  eoskit, thermodynamic c_s:     $(logline "$c" thermo)"
  startup[$c]="$(logline "$c" stock | sed 's/.*eos_gap=\([^ ]*\).*/\1/') $(logline "$c" thermo | sed 's/.*eos_gap=\([^ ]*\) eoskit_ready=\(.*\)/\1 \2/')"
  echo "  pressures of the final snapshots against eoskit's P(rho, u, material):"
  for l in swiftcs thermo; do echo "   $l:"; pcheck "$c" $l; done
  echo "  stock SWIFT vs SWIFT-with-eoskit (EoS:planetary_soundspeed: swift), final snapshot:"
  "$PYTHON" "$here/swift_check.py" compare "$work/runs/$c/stock/${final[$c]}" \
    "$work/runs/$c/swiftcs/${final[$c]}"
  case $c in
    square_planetary)
      for l in stock swiftcs thermo; do
        echo "  interface pressure ($l): $("$PYTHON" "$here/swift_check.py" interface \
          "$work/runs/$c/$l/${final[$c]}")"
      done ;;
    impact_*)
      for l in stock swiftcs thermo; do
        echo "  Hugoniot plateau ($l):"
        (cd "$work/runs/$c/$l" && "$PYTHON" "$top/examples/PlanarImpact/check.py" \
          "${final[$c]}" --tables "$tables" --max-error 1) | sed 's/^/    /'
      done ;;
  esac
  cache="$work/runs/$c/cache" # made by eos_init
  rm -rf "$cache"
  run "$c" threads2 "$eos/swift" 2 1 -P EoS:table_cache_directory:"$cache" &&
    { echo "  2 threads (table cache, first start): completed: $(logline "$c" threads2)"; pcheck "$c" threads2; }
  if [ $have_mpi = 1 ]; then
    run "$c" mpi "$eos/swift_mpi" 1 2 -P EoS:table_cache_directory:"$cache" &&
      { echo "  mpirun -np 2 (table cache, rank 0 first): completed: $(logline "$c" mpi)"
        grep -h "ready in" "$work/runs/$c/mpi/run.log" | sed 's/^/    /'
        pcheck "$c" mpi; }
  fi
done

# ---------------------------------------------------------------- restarts --
# A run stopped half-way with restart files (-n, Restarts:onexit), then
# continued with -r to the end.  SWIFT does not store the EoS in its restart
# files: eos_init() runs again in engine.c, so what must hold is that the
# same materials come back, from the text tables and from the table cache:
# eos_init's fingerprint (P, c_s, s, T of every material at 256 states) at
# the restart equals the one at the start.  SWIFT itself rebuilds its tree on
# a restart and two restarts of the same files need not agree bit for bit
# (seen with stock SWIFT too), so the final snapshots are compared with the
# uninterrupted run and printed, stock and eoskit side by side.
restart_run() { # case label binary steps extra-P...: 0 if both legs ran
  local c=$1 label=$2 bin=$3 n=$4
  shift 4
  local d="$work/runs/$c/$label"
  local rst=(-P Restarts:enable:1 -P Restarts:onexit:1 -P Restarts:delta_hours:100)
  rm -rf "$d"
  mkdir -p "$d"
  cp "$ics/$c"/* "$d/"
  # shellcheck disable=SC2086
  (cd "$d" && "$bin" --hydro --threads=1 "${common[@]}" ${opts[$c]} "$@" "${rst[@]}" \
    -n "$n" "${yml[$c]}" >first.log 2>&1) || { fail "$c/$label: the first leg failed ($d/first.log)"; return 1; }
  ls "$d"/restart/*.rst >/dev/null 2>&1 || { fail "$c/$label: no restart files in $d/restart"; return 1; }
  # shellcheck disable=SC2086
  (cd "$d" && "$bin" --hydro --threads=1 "${common[@]}" ${opts[$c]} "$@" "${rst[@]}" \
    -r "${yml[$c]}" >restarted.log 2>&1) && [ -f "$d/${final[$c]}" ] ||
    { fail "$c/$label: the restart did not complete ($d/restarted.log)"; return 1; }
}
fingerprint() { sed -n 's/.*; fingerprint \([0-9a-f]*\)\..*/\1/p' "$1" | head -n 1; }
say "Restarts (stopped half-way with restart files, continued with -r)"
for c in sod impact_granite impact_hm80 impact_iron; do
  [[ " ${cases[*]} " == *" $c "* ]] || continue
  [ -f "$work/runs/$c/swiftcs/${final[$c]}" ] && [ -f "$work/runs/$c/stock/${final[$c]}" ] || continue
  n=$(( $(logline "$c" swiftcs | sed 's/steps=\([0-9]*\).*/\1/') / 2 ))
  [ "$n" -ge 2 ] || n=2
  echo " $c: stopped after step $n"
  cache="$work/runs/$c/restart-cache"
  rm -rf "$cache"
  restart_run "$c" restart-stock "$stock/swift" "$n" || continue
  restart_run "$c" restart-eoskit-text "$eos/swift" "$n" -P EoS:planetary_soundspeed:swift || continue
  restart_run "$c" restart-eoskit-cache "$eos/swift" "$n" -P EoS:planetary_soundspeed:swift \
    -P EoS:table_cache_directory:"$cache" || continue
  f=()
  for l in restart-eoskit-text restart-eoskit-cache; do
    for g in first restarted; do f+=("$(fingerprint "$work/runs/$c/$l/$g.log")"); done
  done
  echo "  eoskit material fingerprints (text tables: start, restart; cache: start, restart):"
  echo "    ${f[*]}"
  [ -n "${f[0]}" ] && [ "${f[0]}" = "${f[1]}" ] && [ "${f[0]}" = "${f[2]}" ] && [ "${f[0]}" = "${f[3]}" ] ||
    fail "$c: the restart rebuilt different materials"
  grep -h "ready in" "$work/runs/$c/restart-eoskit-cache/restarted.log" | sed 's/^/    restart from the cache: /'
  echo "  final snapshot, restarted vs uninterrupted: stock SWIFT"
  "$PYTHON" "$here/swift_check.py" compare "$work/runs/$c/stock/${final[$c]}" \
    "$work/runs/$c/restart-stock/${final[$c]}" | sed 's/^/  /'
  for l in text cache; do
    echo "  final snapshot, restarted vs uninterrupted: eoskit (SWIFT's c_s), materials from the $l"
    "$PYTHON" "$here/swift_check.py" compare "$work/runs/$c/swiftcs/${final[$c]}" \
      "$work/runs/$c/restart-eoskit-$l/${final[$c]}" | sed 's/^/  /'
  done
done

# ----------------------------------------------------------------- summary --
say "SWIFT start-up of each example's materials (s; log time stamps between the last constant printed and the next line, 0.1 s resolution; eoskit's own measurement in brackets)"
printf '  %-18s %10s %10s %16s\n' case stock eoskit "(eoskit, exact)"
for c in "${cases[@]}"; do
  # shellcheck disable=SC2086
  set -- ${startup[$c]:-? ? ?}
  printf '  %-18s %10s %10s %16s\n' "$c" "$1" "$2" "($3)"
done
say "Result: $failures failure(s)"
[ $failures = 0 ]
