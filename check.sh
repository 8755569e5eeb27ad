#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: the whole test suite, every EoS configuration.
#
# Builds each configuration out of tree under build/check/<name> (ideal gas
# with each adiabatic index and in 1D, isothermal gas, planetary), runs
# `make check` in each, runs a short fuzz run (if clang is there) and
# `make distcheck` in the default and planetary configurations, and ends
# with one line
#   N passed, N failed, N skipped
# over all configurations, counting test cases (tests/case_driver.sh: each
# GoogleTest case and each checked line of a test script; known failures,
# XFAIL, are listed on the line before).  Exits non-zero if anything failed.
# EOSKIT_REQUIRE_TABLES=1 turns a real-table case without its table into a
# failure (CI, where the table mirror is).
# Options: -j N (parallel make jobs, default: number of cores),
#          --no-distcheck, --no-fuzz, --fuzz-seconds N (per fuzz target,
#          default 20), --only NAME (one configuration, e.g. planetary, or
#          fuzz), --werror (developers: compiler warnings are errors).
# Each part prints its wall time.
set -uo pipefail
top=$(cd "$(dirname "$0")" && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
distcheck=1
fuzz=1
fuzz_seconds=20
only=""
werror=""
while [ $# -gt 0 ]; do
  case "$1" in
    -j) jobs=$2; shift 2 ;;
    --no-distcheck) distcheck=0; shift ;;
    --no-fuzz) fuzz=0; shift ;;
    --fuzz-seconds) fuzz_seconds=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --werror) werror=--enable-werror; shift ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "check.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

"$top/tools/ensure-deps.sh" || exit 1
if [ ! -x "$top/configure" ] || [ "$top/configure.ac" -nt "$top/configure" ]; then
  (cd "$top" && autoreconf -fi) >"$top/build-autoreconf.log" 2>&1 ||
    { cat "$top/build-autoreconf.log"; echo "0 passed, 1 failed"; exit 1; }
fi

# name|configure arguments
configs=(
  "ideal-gas-5_3|--with-equation-of-state=ideal-gas --with-adiabatic-index=5/3"
  "ideal-gas-7_5|--with-equation-of-state=ideal-gas --with-adiabatic-index=7/5"
  "ideal-gas-4_3|--with-equation-of-state=ideal-gas --with-adiabatic-index=4/3"
  "ideal-gas-2|--with-equation-of-state=ideal-gas --with-adiabatic-index=2"
  "ideal-gas-1d|--with-equation-of-state=ideal-gas --with-hydro-dimension=1"
  "isothermal-gas|--with-equation-of-state=isothermal-gas"
  "planetary|--with-equation-of-state=planetary"
)

passed=0 failed=0 skipped=0 xfailed=0
summary=()
t_start=$SECONDS
part_start=$SECONDS
elapsed() { # the wall time of the part that just ended, e.g. "(3m12s)"
  local t=$((SECONDS - part_start)); part_start=$SECONDS
  printf '(%dm%02ds)' $((t / 60)) $((t % 60))
}
count() { # sums one Automake count (PASS, FAIL, ...) over test-suite.logs: count KEY FILE...
  local k=$1; shift
  awk -v k="$k" '$1 == "#" && $2 == k":" { s += $3 } END { print s + 0 }' "$@"
}
for entry in "${configs[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  [ -n "$only" ] && [ "$only" != "$name" ] && continue
  dir="$top/build/check/$name"
  mkdir -p "$dir"
  log="$dir/check.log"
  echo "=== $name: configure $args $werror"
  part_start=$SECONDS
  # shellcheck disable=SC2086
  if ! (cd "$dir" && "$top/configure" $args $werror >"$log" 2>&1 && make -j"$jobs" >>"$log" 2>&1); then
    tail -n 30 "$log"
    echo "=== $name: BUILD FAILED (see $log)"
    failed=$((failed + 1)); summary+=("$name: build failed"); continue
  fi
  (cd "$dir" && make -j"$jobs" check >>"$log" 2>&1)
  suite="$dir/tests/test-suite.log"
  if [ ! -f "$suite" ]; then
    tail -n 30 "$log"; failed=$((failed + 1)); summary+=("$name: make check did not run"); continue
  fi
  # The C/C++ suite and, where the Python module is built, its pytest suite.
  suites=("$suite")
  [ -f "$dir/python/test-suite.log" ] && suites+=("$dir/python/test-suite.log")
  p=$(count PASS "${suites[@]}")
  f=$(($(count FAIL "${suites[@]}") + $(count ERROR "${suites[@]}") + $(count XPASS "${suites[@]}")))
  s=$(count SKIP "${suites[@]}")
  x=$(count XFAIL "${suites[@]}")
  grep -E '^(PASS|FAIL|SKIP|ERROR|XFAIL|XPASS):' "$log" | sed "s/^/  /"
  [ "$f" -gt 0 ] && { echo "--- failures in $name:"; cat "${suites[@]}"; }
  passed=$((passed + p)); failed=$((failed + f)); skipped=$((skipped + s)); xfailed=$((xfailed + x))
  extra=""
  [ "$x" -gt 0 ] && extra=", $x expected failures"
  summary+=("$name: $p passed, $f failed, $s skipped$extra $(elapsed)")
done

# A short libFuzzer run of the table readers and the YAML reader (clang,
# ASan + UBSan; tools/fuzz.sh, doc in fuzz/README.md).  The HDF5 IC reader's
# target is left to the documented longer run: HDF5 1.10 itself fails under
# ASan on some corrupt files.  Skipped (and counted so) without clang.
if [ "$fuzz" = 1 ] && { [ -z "$only" ] || [ "$only" = fuzz ]; }; then
  dir="$top/build/check/fuzz"
  mkdir -p "$dir"
  echo "=== fuzz: table readers and parameters, ${fuzz_seconds}s per target"
  part_start=$SECONDS
  if ! command -v clang++ >/dev/null 2>&1; then
    echo "  SKIP: clang++ not found (apt-get install -y clang libclang-rt-14-dev)"
    skipped=$((skipped + 1)); summary+=("fuzz: skipped (no clang)")
  elif "$top/tools/fuzz.sh" --builddir "$dir" -j "$jobs" --seconds "$fuzz_seconds" \
      --targets "hm80_table sesame_table parameters" >"$dir/fuzz.log" 2>&1; then
    grep -E '^=== .*: clean' "$dir/fuzz.log" | sed 's/^/  /'
    passed=$((passed + 1)); summary+=("fuzz: passed $(elapsed)")
  else
    tail -n 40 "$dir/fuzz.log"; failed=$((failed + 1)); summary+=("fuzz: FAILED (see $dir/fuzz.log)")
  fi
fi

# make distcheck in the default and the planetary configuration: the
# tarball builds, passes make check and installs cleanly in both.
if [ "$distcheck" = 1 ] && [ -z "$only" ]; then
  for dc in "default|" "planetary|--with-equation-of-state=planetary"; do
    dcname=${dc%%|*} dcargs=${dc#*|}
    dir="$top/build/check/distcheck-$dcname"
    mkdir -p "$dir"
    echo "=== make distcheck ($dcname configuration)"
    part_start=$SECONDS
    # shellcheck disable=SC2086
    if (cd "$dir" && "$top/configure" $dcargs >"$dir/distcheck.log" 2>&1 &&
        make -j"$jobs" distcheck DISTCHECK_CONFIGURE_FLAGS="$dcargs" >>"$dir/distcheck.log" 2>&1); then
      passed=$((passed + 1)); summary+=("distcheck ($dcname): passed $(elapsed)")
    else
      tail -n 40 "$dir/distcheck.log"; failed=$((failed + 1))
      summary+=("distcheck ($dcname): FAILED (see $dir/distcheck.log) $(elapsed)")
    fi
  done
fi

echo "=== summary (total $(( (SECONDS - t_start) / 60 ))m$(printf '%02d' $(( (SECONDS - t_start) % 60 )))s)"
for line in "${summary[@]}"; do echo "  $line"; done
# Known failures (XFAIL: run, reported, not counted as passed); an XPASS fails.
[ "$xfailed" -gt 0 ] && echo "$xfailed expected failures (XFAIL lines above: known, not passed)"
echo "$passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
