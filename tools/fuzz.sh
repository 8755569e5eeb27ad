#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: libFuzzer runs of the input parsers -- the HM80 and SESAME-style
# table readers, the YAML parameter reader and the HDF5 IC reader
# (fuzz/fuzz_*.cc, seed corpora in fuzz/corpus/<target>/).
#
# Builds the library with clang (-fsanitize=fuzzer-no-link,address,undefined)
# in a separate out-of-tree build (default build/fuzz), links each target with
# -fsanitize=fuzzer, and runs every target for N seconds on a scratch copy of
# its seed corpus (new inputs go to build/fuzz/corpus/<target>, crashes,
# leaks and timeouts to build/fuzz/artifacts/<target>/).  Needs Debian's
# clang and libclang-rt-14-dev.  Exits non-zero if any target found a crash,
# a leak, a sanitizer report or a hang (-timeout, default 10 s per input).
# Options: --seconds N (per target, default 30), --targets "a b" (default
#          all: hm80_table sesame_table parameters ic_reader), --builddir DIR,
#          -j N (build jobs), --jobs N (parallel fuzzing jobs per target,
#          default 1), --timeout S; anything after -- is passed to libFuzzer.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
seconds=30
targets="hm80_table sesame_table parameters ic_reader"
builddir="$top/build/fuzz"
jobs=$(nproc 2>/dev/null || echo 2)
fjobs=1
timeout=10
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --targets) targets=$2; shift 2 ;;
    --builddir) builddir=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -j*) jobs=${1#-j}; shift ;;
    --jobs) fjobs=$2; shift 2 ;;
    --timeout) timeout=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "fuzz.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
command -v clang++ >/dev/null ||
  { echo "fuzz.sh: clang++ not found; install with: apt-get install -y clang libclang-rt-14-dev" >&2; exit 1; }

if [ ! -x "$top/configure" ] || [ "$top/configure.ac" -nt "$top/configure" ]; then
  (cd "$top" && autoreconf -fi) || exit 1
fi
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
mkdir -p "$builddir"
cd "$builddir" || exit 1
if [ ! -f src/.libs/libeoskit.a ] || [ ! -f config.status ]; then
  echo "=== fuzz: configure (clang, planetary) in $builddir"
  "$top/configure" --with-equation-of-state=planetary --disable-shared --disable-openmp \
    CC=clang CXX=clang++ CFLAGS="-O1 -g $san -fsanitize=fuzzer-no-link" \
    CXXFLAGS="-O1 -g $san -fsanitize=fuzzer-no-link" LDFLAGS="$san" >configure.log 2>&1 ||
    { tail -n 30 configure.log; exit 1; }
fi
make -C src -j"$jobs" libeoskit.la >build.log 2>&1 || { tail -n 40 build.log; exit 1; }
libs=$(sed -n "s/^dependency_libs='\(.*\)'/\1/p" src/libeoskit.la)
# malloc returns NULL for impossible sizes, as it does outside ASan (HDF5 asks
# for 2^54 bytes on some corrupted files and handles NULL).  Leaks inside
# libhdf5 itself (HDF5 1.10 keeps state after a failed H5Fopen, see
# doc/hdf5_io.md) are suppressed; leaks in eoskit code are not.
printf 'leak:libhdf5\n' >lsan.supp
export LSAN_OPTIONS="suppressions=$builddir/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
for t in $targets; do
  src="$top/fuzz/fuzz_$t.cc"
  [ -f "$src" ] || { echo "fuzz.sh: no target $t ($src)" >&2; exit 2; }
  # shellcheck disable=SC2086
  clang++ -std=c++17 -O1 -g $san -fsanitize=fuzzer -I"$builddir/src" -I"$top/src" -I"$top/fuzz" \
    $(pkg-config --cflags yaml-cpp hdf5 2>/dev/null) "$src" src/.libs/libeoskit.a $libs \
    -o "fuzz_$t" >>build.log 2>&1 || { echo "=== $t: link failed"; tail -n 20 build.log; exit 1; }
  mkdir -p "corpus/$t" "artifacts/$t"
  cp -n "$top/fuzz/corpus/$t/"* "corpus/$t/" 2>/dev/null
  echo "=== $t: fuzzing for ${seconds}s"
  ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}" \
    "./fuzz_$t" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 \
    -max_len=65536 -jobs="$fjobs" -workers="$fjobs" -print_final_stats=1 \
    -artifact_prefix="artifacts/$t/" "${extra[@]}" "corpus/$t" >"fuzz_$t.log" 2>&1
  rc=$?
  grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss_mb)' "fuzz_$t.log" | tail -n 3
  if [ $rc -ne 0 ]; then
    status=1
    echo "=== $t: FAILED (exit $rc); artifacts:"; ls "artifacts/$t"
    grep -E -A20 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:' "fuzz_$t.log" | head -n 40
  else
    echo "=== $t: clean ($(ls "corpus/$t" | wc -l) corpus files)"
  fi
done
exit $status
