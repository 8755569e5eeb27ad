#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: the C-compatibility test and the README's examples.
#  1. The selected header (and all it includes) compiles as strict C99
#     (-std=c99 -Wall -Wextra -pedantic -Werror) and as strict C++17, and
#     with SWIFT's warning flags (-Wshadow -Wstrict-prototypes ...).
#  2. The library and headers are installed into a staging folder, and a C
#     "hydro" program is built against them with the flags of the installed
#     eoskit.pc alone (no -lm or anything else added), then run; the same
#     program also links statically (pkg-config --static).
#  3. The README's C example of this build (planetary, or single gas) and
#     its Python example are extracted from README.md, built with the
#     README's own command line and run; their numbers must equal
#     `eoskit eval`'s.
# One "PASS:/FAIL:/SKIP:/N/A:" line per case (tests/case_driver.sh counts them).
set -uo pipefail
: "${top_builddir:?}" "${top_srcdir:?}" "${srcdir:?}" "${CC:=cc}" "${CXX:=c++}"
: "${C99_STRICT_FLAGS:=-std=c99 -Wall -Wextra -pedantic -Werror}" "${MAKE:=make}"
# shellcheck disable=SC1091  # tests/tables.sh
. "$srcdir/tables.sh"
work="$top_builddir/tests/c-compat-work"
stage="$top_builddir/tests/stage"
rm -rf "$work" "$stage"
mkdir -p "$work"
fails=0
pass() { echo "PASS: $1"; }
fail() { echo "FAIL: $1"; fails=$((fails + 1)); [ -f "$work/log" ] && sed 's/^/    | /' "$work/log" | tail -n 30; }
# The build's CFLAGS/LDFLAGS come along so that a sanitizer build links its
# runtime; `cc` in the README's command lines means this compiler.
# shellcheck disable=SC2086
cc() { command $CC ${CFLAGS:-} "$@" ${LDFLAGS:-}; }

# shellcheck disable=SC2086
if $CC $C99_STRICT_FLAGS -I"$top_builddir/src" -I"$top_srcdir/src" -c "$srcdir/c_hydro.c" \
    -o "$work/c_hydro_c99.o" >"$work/log" 2>&1 &&
  $CXX -std=c++17 -Wall -Wextra -pedantic -Werror -x c++ -I"$top_builddir/src" \
    -I"$top_srcdir/src" -c "$srcdir/c_hydro.c" -o "$work/c_hydro_cxx17.o" >>"$work/log" 2>&1; then
  pass "equation_of_state.h ($EOSKIT_EOS) compiles as C99 and C++17 with -pedantic -Werror"
else fail "equation_of_state.h as strict C99 and C++17"; fi
# A host's own warning flags: SWIFT builds with -Wall -Wextra -Wshadow
# -Wstrict-prototypes -Werror (C99); C++ hosts add -Wshadow.
swift_flags="-std=c99 -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Werror"
# shellcheck disable=SC2086
if $CC $swift_flags -I"$top_builddir/src" -I"$top_srcdir/src" -c "$srcdir/c_hydro.c" \
    -o "$work/c_hydro_swift.o" >"$work/log" 2>&1 &&
  $CXX -std=c++17 -Wall -Wextra -Wshadow -Werror -x c++ -I"$top_builddir/src" \
    -I"$top_srcdir/src" -c "$srcdir/c_hydro.c" -o "$work/c_hydro_cxx_shadow.o" >>"$work/log" 2>&1; then
  pass "it also compiles with SWIFT's flags ($swift_flags) and C++ -Wshadow"
else fail "equation_of_state.h with SWIFT's flags ($swift_flags) and C++ -Wshadow"; fi

# 2. Install into the stage; pkg-config must then be all a C program needs.
if ! { $MAKE -s -C "$top_builddir/src" install DESTDIR="$stage" &&
       $MAKE -s -C "$top_builddir" install-pkgconfigDATA DESTDIR="$stage"; } >"$work/log" 2>&1; then
  fail "make install into $stage"
  exit 1
fi
pcdir=$(find "$stage" -name eoskit.pc -printf '%h\n' | head -n 1)
[ -n "$pcdir" ] || { echo "FAIL: eoskit.pc was not installed"; exit 1; }
export PKG_CONFIG_PATH="$pcdir" PKG_CONFIG_SYSROOT_DIR="$stage"
libdir="$stage$(PKG_CONFIG_SYSROOT_DIR='' pkg-config --variable=libdir eoskit)"
export LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
args=()
if [ "$EOSKIT_EOS" = isothermal-gas ]; then
  printf 'EoS:\n  isothermal_internal_energy: 20.26784\n' >"$work/params.yml"
  args=("$work/params.yml")
fi
# shellcheck disable=SC2046,SC2086
if cc $C99_STRICT_FLAGS "$srcdir/c_hydro.c" $(pkg-config --cflags --libs eoskit) \
    -o "$work/c_hydro" >"$work/log" 2>&1 && "$work/c_hydro" "${args[@]}" >>"$work/log" 2>&1; then
  pass "a C program builds with \$(pkg-config --cflags --libs eoskit) alone, and runs"
else fail "a C program with \$(pkg-config --cflags --libs eoskit) alone"; fi
# Static: only libeoskit.a in the library folder, so the linker must take it
# and needs Libs.private for everything libeoskit uses.
mkdir -p "$work/static"
cp "$libdir/libeoskit.a" "$work/static/"
sed "s|^libdir=.*|libdir=$work/static|" "$pcdir/eoskit.pc" >"$work/static/eoskit.pc"
# shellcheck disable=SC2046,SC2086
if cc $C99_STRICT_FLAGS "$srcdir/c_hydro.c" $(pkg-config --cflags eoskit) \
    $(PKG_CONFIG_PATH="$work/static" PKG_CONFIG_SYSROOT_DIR='' pkg-config --static --libs eoskit) \
    -o "$work/c_hydro_static" >"$work/log" 2>&1 &&
  ! ldd "$work/c_hydro_static" 2>/dev/null | grep -q libeoskit &&
  "$work/c_hydro_static" "${args[@]}" >>"$work/log" 2>&1; then
  pass "it links statically with \$(pkg-config --static --libs eoskit) alone, and runs"
else fail "a static link with \$(pkg-config --static --libs eoskit)"; fi

# 3. The README's examples, exactly as printed.  Each is the fenced block
# after a "<!-- test_c_compat.sh: FILE -->" line in README.md.
readme_block() { # readme_block FILE: prints the block, or nothing
  awk -v want="<!-- test_c_compat.sh: $1 -->" '
    $0 == want { armed = 1; next }
    armed && /^```/ { if (inside) exit; inside = 1; next }
    inside { print }' "$top_srcdir/README.md"
}
# The examples run in $work/readme as from the source top: examples/tools
# is the source's, examples/EoSTables the table folder (tests/tables.sh).
mkdir -p "$work/readme/examples"
ln -sfn "$top_srcdir/examples/tools" "$work/readme/examples/tools"
[ -n "${EOSKIT_TABLE_MIRROR:-}" ] && ln -sfn "$EOSKIT_TABLE_MIRROR" "$work/readme/examples/EoSTables"
extract() { # extract FILE...: writes each block into $work/readme; 1 if one is missing
  local f
  for f in "$@"; do
    readme_block "$f" >"$work/readme/$f"
    [ -s "$work/readme/$f" ] || { echo "FAIL: README.md has no block marked '<!-- test_c_compat.sh: $f -->'"; fails=$((fails + 1)); return 1; }
  done
}
eoskit="$top_builddir/src/eoskit"
# P and c_s of the README's two planetary states, from eoskit eval.
planetary_want() {
  printf '101 2700 1e6\n300 8000 1e6\n' |
    "$eoskit" eval --tables "$EOSKIT_TABLE_MIRROR" 2>/dev/null | awk '{ print $4, $5 }' >"$work/want"
}
# same_numbers OUT WANT: the numbers of two texts agree to 1e-5.
same_numbers() {
  awk 'NR == FNR { for (i = 1; i <= NF; ++i) if ($i + 0 == $i) a[n++] = $i + 0; next }
       { for (i = 1; i <= NF; ++i) if ($i + 0 == $i) b[m++] = $i + 0 }
       END { if (n == 0 || n != m) exit 1
             for (k = 0; k < n; ++k) { d = a[k] - b[k]; s = a[k] < 0 ? -a[k] : a[k]
               if (d * d > 1e-10 * s * s) exit 1 } }' "$1" "$2"
}
if [ "$EOSKIT_EOS" = planetary ]; then
  echo "N/A: README's single-gas C example: a gas build's"
  if extract params.yml planet.c build-planet.sh; then
    # shellcheck disable=SC1091
    if (cd "$work/readme" && . ./build-planet.sh) >"$work/log" 2>&1; then
      pass "README's planetary C example builds with the README's command line"
    else fail "README's planetary C example does not build with the README's command line"; fi
    missing=$(eoskit_missing_tables "${EOSKIT_TABLE_MIRROR:-}" SESAME_iron_2140.txt)
    if [ -n "$missing" ] && ! eoskit_tables_required; then
      echo "SKIP: README's planetary C example, run: $missing"
    elif [ -n "$missing" ]; then
      fail "README's planetary C example, run: $missing (EOSKIT_REQUIRE_TABLES=1)"
    else
      planetary_want
      if (cd "$work/readme" && ./planet) >"$work/out" 2>"$work/log" && same_numbers "$work/out" "$work/want"; then
        pass "README's planetary C example runs and gives eoskit eval's P and c_s: $(tr '\n' ' ' <"$work/out")"
      else cat "$work/out" >>"$work/log"; fail "README's planetary C example, run"; fi
    fi
  fi
else
  echo "N/A: README's planetary C example: the planetary build's"
  if extract gas.c build-gas.sh; then
    # The isothermal build runs ./gas with its parameter file (README), below.
    if [ "$EOSKIT_EOS" = isothermal-gas ]; then
      sed 's/ && \.\/gas .*$//; s/ && \.\/gas$//' "$work/readme/build-gas.sh" >"$work/readme/build-gas-only.sh"
    else
      cp "$work/readme/build-gas.sh" "$work/readme/build-gas-only.sh"
    fi
    # shellcheck disable=SC1091
    if (cd "$work/readme" && . ./build-gas-only.sh) >"$work/log" 2>&1; then
      pass "README's single-gas C example builds with the README's command line"
      echo "0 1 100" | "$eoskit" eval "${args[@]/#/--params=}" 2>/dev/null | awk '{ print $4, $5 }' >"$work/want"
      if (cd "$work/readme" && ./gas "${args[@]}") >"$work/out" 2>"$work/log" && same_numbers "$work/out" "$work/want"; then
        pass "README's single-gas C example runs and gives eoskit eval's P and c_s: $(tr '\n' ' ' <"$work/out")"
      else cat "$work/out" >>"$work/log"; fail "README's single-gas C example, run"; fi
    else fail "README's single-gas C example does not build with the README's command line"; fi
  fi
fi
# The Python bridge (examples/tools/eoskit_eval.py).
PY=""
for py in ${PYTHON:-} python3 /usr/bin/python3; do
  if command -v "$py" >/dev/null 2>&1 && "$py" -c 'import numpy' 2>/dev/null; then PY=$py; break; fi
done
if [ "$EOSKIT_EOS" != planetary ]; then
  echo "N/A: README's Python example: it uses planetary materials"
elif [ -z "$PY" ]; then
  echo "SKIP: README's Python example: no python3 with numpy (apt-get install -y python3-numpy)"
elif extract example.py; then
  missing=$(eoskit_missing_tables "${EOSKIT_TABLE_MIRROR:-}" SESAME_iron_2140.txt)
  if [ -n "$missing" ] && ! eoskit_tables_required; then
    echo "SKIP: README's Python example: $missing"
  elif [ -n "$missing" ]; then
    fail "README's Python example: $missing (EOSKIT_REQUIRE_TABLES=1)"
  elif planetary_want && (cd "$work/readme" && EOSKIT="$eoskit" "$PY" example.py) >"$work/out" \
    2>"$work/log" && same_numbers "$work/out" "$work/want"; then
    pass "README's Python example gives eoskit eval's P and c_s: $(tr '\n' ' ' <"$work/out")"
  else cat "$work/out" >>"$work/log"; fail "README's Python example"; fi
fi
[ "$fails" -eq 0 ]
