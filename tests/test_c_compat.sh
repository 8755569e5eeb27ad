#!/usr/bin/env bash
# eoskit: the C-compatibility test.
#  1. The selected header (and all it includes) compiles as strict C99
#     (-std=c99 -Wall -Wextra -pedantic -Werror) and as strict C++17.
#  2. The library and headers are installed into a staging folder, and a C
#     "hydro" program is built against them (flags from the installed
#     eoskit.pc) and run.
set -euo pipefail
: "${top_builddir:?}" "${top_srcdir:?}" "${srcdir:?}" "${CC:=cc}" "${CXX:=c++}"
: "${C99_STRICT_FLAGS:=-std=c99 -Wall -Wextra -pedantic -Werror}" "${MAKE:=make}"
work="$top_builddir/tests/c-compat-work"
stage="$top_builddir/tests/stage"
rm -rf "$work" "$stage"
mkdir -p "$work"

echo "# 1. strict C99 and C++17 against the build tree"
# shellcheck disable=SC2086
$CC $C99_STRICT_FLAGS -I"$top_builddir/src" -I"$top_srcdir/src" -c "$srcdir/c_hydro.c" \
  -o "$work/c_hydro_c99.o"
$CXX -std=c++17 -Wall -Wextra -pedantic -Werror -x c++ -I"$top_builddir/src" \
  -I"$top_srcdir/src" -c "$srcdir/c_hydro.c" -o "$work/c_hydro_cxx17.o"
echo "ok: equation_of_state.h ($EOSKIT_EOS) compiles as C99 and C++17 with -pedantic -Werror"
# A host's own warning flags: SWIFT builds with -Wall -Wextra -Wshadow
# -Wstrict-prototypes -Werror (C99); C++ hosts add -Wshadow.
swift_flags="-std=c99 -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Werror"
# shellcheck disable=SC2086
$CC $swift_flags -I"$top_builddir/src" -I"$top_srcdir/src" -c "$srcdir/c_hydro.c" \
  -o "$work/c_hydro_swift.o"
$CXX -std=c++17 -Wall -Wextra -Wshadow -Werror -x c++ -I"$top_builddir/src" \
  -I"$top_srcdir/src" -c "$srcdir/c_hydro.c" -o "$work/c_hydro_cxx_shadow.o"
echo "ok: it also compiles with SWIFT's flags ($swift_flags) and C++ -Wshadow"

echo "# 2. install into $stage and build a C program against it"
$MAKE -s -C "$top_builddir/src" install DESTDIR="$stage" >"$work/install.log" 2>&1 ||
  { cat "$work/install.log"; exit 1; }
$MAKE -s -C "$top_builddir" install-pkgconfigDATA DESTDIR="$stage" >>"$work/install.log" 2>&1 ||
  { cat "$work/install.log"; exit 1; }
pcdir=$(find "$stage" -name eoskit.pc -printf '%h\n' | head -n 1)
[ -n "$pcdir" ] || { echo "eoskit.pc was not installed"; exit 1; }
export PKG_CONFIG_PATH="$pcdir" PKG_CONFIG_SYSROOT_DIR="$stage"
cflags=$(pkg-config --cflags eoskit)
libs=$(pkg-config --libs eoskit)
libdir=$(pkg-config --variable=libdir eoskit)
# The installed header must be found through eoskit.pc alone.  The build's
# CFLAGS/LDFLAGS come along so that a sanitizer build links its runtime.
# shellcheck disable=SC2086
$CC $C99_STRICT_FLAGS ${CFLAGS:-} $cflags "$srcdir/c_hydro.c" ${LDFLAGS:-} $libs -lm -o "$work/c_hydro"
args=()
if [ "$EOSKIT_EOS" = isothermal-gas ]; then
  printf 'EoS:\n  isothermal_internal_energy: 20.26784\n' >"$work/params.yml"
  args=("$work/params.yml")
fi
LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$work/c_hydro" "${args[@]}"
echo "ok: the installed C program ran"
