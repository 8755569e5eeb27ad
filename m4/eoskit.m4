# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit's configure helpers.

# EOSKIT_CXX17: make the C++ compiler use ISO C++17.
AC_DEFUN([EOSKIT_CXX17], [
  AC_LANG_PUSH([C++])
  AC_CACHE_CHECK([for the C++17 flag of $CXX], [eoskit_cv_cxx17], [
    eoskit_cv_cxx17=no
    eoskit_save_CXX="$CXX"
    for flag in "" -std=c++17 -std=gnu++17; do
      CXX="$eoskit_save_CXX $flag"
      AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[
#include <optional>
#include <string_view>
#if __cplusplus < 201703L
#error not C++17
#endif
]], [[std::optional<std::string_view> o; if constexpr (true) {} (void)o;]])],
        [eoskit_cv_cxx17="$flag"; CXX="$eoskit_save_CXX"; break])
      CXX="$eoskit_save_CXX"
    done
    test -z "$eoskit_cv_cxx17" && eoskit_cv_cxx17="(none needed)"
  ])
  AS_IF([test "x$eoskit_cv_cxx17" = xno],
    [AC_MSG_ERROR([$CXX does not compile C++17: install a newer compiler ('apt-get install g++')])])
  AS_IF([test "x$eoskit_cv_cxx17" != "x(none needed)"], [CXX="$CXX $eoskit_cv_cxx17"])
  AC_LANG_POP([C++])
])

# EOSKIT_FIND_LIBRARY(name, VAR, pkg-config-module, header, lib, function,
#                     debian-package, helper-tool)
# Finds a required C library: --with-NAME=PREFIX if given, else pkg-config,
# else the library's own helper tool (h5cc, gsl-config).  Sets VAR_CFLAGS and
# VAR_LIBS and checks that a program using FUNCTION compiles and links.
AC_DEFUN([EOSKIT_FIND_LIBRARY], [
  AC_ARG_WITH([$1],
    [AS_HELP_STRING([--with-$1=PREFIX], [prefix of the $2 installation (include/ and lib/ under it)])],
    [], [with_$1=yes])
  AS_IF([test "x$with_$1" = xno],
    [AC_MSG_ERROR([$2 is required and cannot be disabled (--without-$1)])])
  AS_IF([test "x$with_$1" != xyes], [
    AS_IF([test -d "$with_$1/include"], [],
      [AC_MSG_ERROR([$2 was not found: --with-$1=$with_$1 has no include/ folder; install it with 'apt-get install $7', or give the right prefix])])
    $2_CFLAGS="-I$with_$1/include"
    $2_LIBS="-L$with_$1/lib -l$5"
  ], [
    PKG_CHECK_MODULES([$2], [$3], [], [
      AC_PATH_PROG([EOSKIT_TOOL_$2], [$8], [no])
      AS_IF([test "x$EOSKIT_TOOL_$2" = xno],
        [AC_MSG_ERROR([$2 was not found (no pkg-config module '$3', no $8): install it with 'apt-get install $7', or give --with-$1=PREFIX])])
      AS_CASE([$8],
        [gsl-config], [$2_CFLAGS=`$EOSKIT_TOOL_$2 --cflags`; $2_LIBS=`$EOSKIT_TOOL_$2 --libs`],
        [eoskit_show=`$EOSKIT_TOOL_$2 -show`
         $2_CFLAGS=`for w in $eoskit_show; do case $w in -I*|-D*) printf '%s ' "$w";; esac; done`
         $2_LIBS=`for w in $eoskit_show; do case $w in -L*|-l*|-Wl*) printf '%s ' "$w";; esac; done`
         $2_LIBS="$$2_LIBS -l$5"])
    ])
  ])
  eoskit_save_CPPFLAGS="$CPPFLAGS"; eoskit_save_LIBS="$LIBS"
  CPPFLAGS="$CPPFLAGS $$2_CFLAGS"; LIBS="$$2_LIBS $LIBS"
  AC_MSG_CHECKING([whether $2 ($4, $6) compiles and links])
  AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <$4>]], [[(void)&$6;]])],
    [AC_MSG_RESULT([yes])],
    [AC_MSG_RESULT([no])
     AC_MSG_ERROR([$2 was found ($$2_CFLAGS $$2_LIBS) but a program using $6 from $4 does not build: install it with 'apt-get install $7', or give --with-$1=PREFIX])])
  CPPFLAGS="$eoskit_save_CPPFLAGS"; LIBS="$eoskit_save_LIBS"
  AC_SUBST([$2_CFLAGS])
  AC_SUBST([$2_LIBS])
])

# EOSKIT_CHECK_HEADER_ONLY(header, what, debian-package): a required
# header-only C++ library.
AC_DEFUN([EOSKIT_CHECK_HEADER_ONLY], [
  AC_LANG_PUSH([C++])
  AC_CHECK_HEADER([$1], [],
    [AC_MSG_ERROR([$2 was not found ($1): install it with 'apt-get install $3'])])
  AC_LANG_POP([C++])
])
