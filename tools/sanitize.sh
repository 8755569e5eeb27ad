#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: the test suite under AddressSanitizer + UndefinedBehaviorSanitizer.
#
# Configures a separate out-of-tree build (default build/sanitize/<eos>) with
#   -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer
#   -fno-sanitize-recover=undefined
# and runs `make check` in it, so that any ASan report (out-of-bounds, use
# after free, leak) or UBSan report (overflow, misaligned or null access,
# invalid shift, float-cast overflow ...) fails the test that triggered it.
# Ends with the Automake summary; exits non-zero if anything failed.
# Options: --eos ideal-gas|isothermal-gas|planetary (default planetary),
#          -j N (default: number of cores), --builddir DIR,
#          --cc CC --cxx CXX (default gcc/g++; clang/clang++ also work).
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
eos=planetary
jobs=$(nproc 2>/dev/null || echo 2)
builddir=""
cc=gcc cxx=g++
while [ $# -gt 0 ]; do
  case "$1" in
    --eos) eos=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -j*) jobs=${1#-j}; shift ;;
    --builddir) builddir=$2; shift 2 ;;
    --cc) cc=$2; shift 2 ;;
    --cxx) cxx=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "sanitize.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$builddir" ] || builddir="$top/build/sanitize/$eos"

if [ ! -x "$top/configure" ] || [ "$top/configure.ac" -nt "$top/configure" ]; then
  (cd "$top" && autoreconf -fi) || exit 1
fi
san="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
mkdir -p "$builddir"
cd "$builddir" || exit 1
echo "=== sanitize: configure --with-equation-of-state=$eos in $builddir"
"$top/configure" --with-equation-of-state="$eos" CC="$cc" CXX="$cxx" \
  CFLAGS="-O1 -g $san" CXXFLAGS="-O1 -g $san" LDFLAGS="$san" >configure.log 2>&1 ||
  { tail -n 30 configure.log; exit 1; }
make -j"$jobs" >build.log 2>&1 || { tail -n 40 build.log; exit 1; }
# Leak checking is on; halt_on_error makes the first report fail the test.
# As in tools/fuzz.sh: malloc returns NULL for impossible sizes, as it does
# outside ASan (HDF5 asks for ~2^54 bytes on some corrupted files and handles
# NULL), and leaks inside libhdf5 itself (HDF5 1.10 keeps state after a
# failed open, doc/hdf5_io.md) are suppressed; leaks in eoskit are not.
printf 'leak:libhdf5\n' >lsan.supp
export LSAN_OPTIONS="suppressions=$PWD/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:allocator_may_return_null=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
# One test is left out here only: Hdf5IcCorrupt.CorruptedBytes feeds ~1100
# byte-corrupted files to the IC reader, and on some of them HDF5 1.10 itself
# reads past a buffer decoding a damaged attribute message
# (H5O__msg_iterate_real; the bug the ic_reader fuzzer found: fuzz/findings/).
# Every public attribute call (H5Aexists, H5Aopen, H5Aiterate2)
# decodes it; the test still runs in every normal `make check`.
export GTEST_FILTER="${GTEST_FILTER:--Hdf5IcCorrupt.CorruptedBytes}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export EOSKIT_TABLE_MIRROR="${EOSKIT_TABLE_MIRROR:-$top/../shared/eos_tables}"
make -j"$jobs" check >check.log 2>&1
rc=$?
grep -E '^(PASS|FAIL|SKIP|ERROR|XFAIL|XPASS):' check.log
grep -E '^# (TOTAL|PASS|SKIP|XFAIL|FAIL|XPASS|ERROR):' tests/test-suite.log 2>/dev/null
if [ $rc -ne 0 ]; then
  echo "=== sanitizer or test reports (first 60 lines):"
  grep -h -B2 -A25 -E 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:' tests/*.log 2>/dev/null |
    head -n 60
fi
exit $rc
