# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: configure-time choice of the equation of state, SWIFT-style.
AC_PREREQ([2.69])
AC_INIT([eoskit], [0.1.0], [https://github.com/eoskit/eoskit/issues], [eoskit])
AC_CONFIG_SRCDIR([src/equation_of_state.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AM_INIT_AUTOMAKE([1.16 foreign subdir-objects parallel-tests color-tests -Wall -Werror])
AM_SILENT_RULES([yes])

AC_PROG_CC
AC_PROG_CXX
AM_PROG_AR
LT_INIT([shared static])
AC_LANG([C++])
EOSKIT_CXX17
AC_OPENMP
PKG_PROG_PKG_CONFIG

# ---------------------------------------------------------------------------
# The equation of state (exactly one; spelled as SWIFT spells it).
AC_ARG_WITH([equation-of-state],
  [AS_HELP_STRING([--with-equation-of-state=<EoS>],
    [equation of state: ideal-gas, isothermal-gas or planetary @<:@default: ideal-gas@:>@])],
  [with_eos="$withval"], [with_eos="ideal-gas"])
case "$with_eos" in
  ideal-gas)      EOS_MACRO=EOS_IDEAL_GAS;      EOS_DIR=ideal_gas ;;
  isothermal-gas) EOS_MACRO=EOS_ISOTHERMAL_GAS; EOS_DIR=isothermal ;;
  planetary)      EOS_MACRO=EOS_PLANETARY;      EOS_DIR=planetary ;;
  *) AC_MSG_ERROR([unknown equation of state '$with_eos': valid choices for --with-equation-of-state are ideal-gas, isothermal-gas, planetary]) ;;
esac
AC_SUBST([EOS_MACRO])
AC_SUBST([EOS_NAME], [$with_eos])
AM_CONDITIONAL([EOS_IS_IDEAL_GAS], [test "$with_eos" = ideal-gas])
AM_CONDITIONAL([EOS_IS_ISOTHERMAL_GAS], [test "$with_eos" = isothermal-gas])
AM_CONDITIONAL([EOS_IS_PLANETARY], [test "$with_eos" = planetary])

# The adiabatic index.
AC_ARG_WITH([adiabatic-index],
  [AS_HELP_STRING([--with-adiabatic-index=<gamma>],
    [adiabatic index of gases: 5/3, 7/5, 4/3 or 2 @<:@default: 5/3@:>@])],
  [with_gamma="$withval"], [with_gamma="5/3"])
case "$with_gamma" in
  5/3) GAMMA_MACRO=HYDRO_GAMMA_5_3 ;;
  7/5) GAMMA_MACRO=HYDRO_GAMMA_7_5 ;;
  4/3) GAMMA_MACRO=HYDRO_GAMMA_4_3 ;;
  2)   GAMMA_MACRO=HYDRO_GAMMA_2_1 ;;
  *) AC_MSG_ERROR([unknown adiabatic index '$with_gamma': valid choices for --with-adiabatic-index are 5/3, 7/5, 4/3, 2]) ;;
esac
AC_SUBST([GAMMA_MACRO])
AC_SUBST([GAMMA_NAME], [$with_gamma])

# The dimension of the SPH driver (the EoS itself does not depend on it).
AC_ARG_WITH([hydro-dimension],
  [AS_HELP_STRING([--with-hydro-dimension=<dim>],
    [dimension of the SPH driver: 1, 2 or 3 @<:@default: 3@:>@])],
  [with_dim="$withval"], [with_dim="3"])
case "$with_dim" in
  1|2|3) ;;
  *) AC_MSG_ERROR([unknown hydro dimension '$with_dim': valid choices for --with-hydro-dimension are 1, 2, 3]) ;;
esac
AC_SUBST([HYDRO_DIMENSION], [$with_dim])

# ---------------------------------------------------------------------------
# Libraries.  Each one is found through pkg-config (or an explicit prefix) and
# then checked by compiling and linking, so a broken install is caught here.
EOSKIT_FIND_LIBRARY([hdf5], [HDF5], [hdf5], [hdf5.h], [hdf5], [H5Fopen],
                    [libhdf5-dev], [h5cc])
EOSKIT_FIND_LIBRARY([gsl], [GSL], [gsl], [gsl/gsl_errno.h], [gsl], [gsl_strerror],
                    [libgsl-dev], [gsl-config])
PKG_CHECK_MODULES([YAML_CPP], [yaml-cpp >= 0.6], [],
  [AC_MSG_ERROR([yaml-cpp (the YAML parameter-file parser) was not found: install it with 'apt-get install libyaml-cpp-dev'])])
# The eoskit program (and only it) needs CLI11; the libraries a host links
# need neither CLI11 nor GoogleTest.
AC_ARG_ENABLE([program],
  [AS_HELP_STRING([--disable-program],
    [build only the libraries, not the eoskit program (then CLI11 is not needed)])],
  [], [enable_program=yes])
AS_IF([test "x$enable_program" != xno],
  [EOSKIT_CHECK_HEADER_ONLY([CLI/CLI.hpp],
    [CLI11 (the command-line parser of the eoskit program; --disable-program builds the libraries without it)],
    [libcli11-dev])])
AM_CONDITIONAL([EOSKIT_BUILD_PROGRAM], [test "x$enable_program" != xno])
# GoogleTest: without it the library still builds; make check then skips
# the unit tests, saying why.
PKG_CHECK_MODULES([GTEST], [gtest_main >= 1.10], [have_gtest=yes],
  [have_gtest=no
   AC_MSG_WARN([GoogleTest was not found: make check will skip the unit tests (install it with 'apt-get install libgtest-dev')])])
AM_CONDITIONAL([EOSKIT_HAVE_GTEST], [test "x$have_gtest" = xyes])

# The Python module (python/): pybind11 and NumPy's headers for the
# interpreter PYTHON (default: the system python3, for which Debian's
# python3-numpy and python3-pybind11 install).  Auto: built when they are
# found; --enable-python without them is an error naming what is missing.
AC_ARG_ENABLE([python],
  [AS_HELP_STRING([--enable-python],
    [build the Python module eoskit (pybind11, NumPy) @<:@default: when found@:>@])],
  [], [enable_python=auto])
AC_ARG_VAR([PYTHON], [the Python interpreter the module is built for])
AC_ARG_WITH([python-sitedir],
  [AS_HELP_STRING([--with-python-sitedir=DIR],
    [where make install puts the Python module @<:@default: the interpreter's site-packages for the prefix@:>@])],
  [PYTHON_SITEDIR="$withval"], [PYTHON_SITEDIR=])
python_missing=
AS_IF([test "x$enable_python" != xno], [
  AS_IF([test "x$PYTHON" = x],
    [AC_PATH_PROGS([PYTHON], [python3], [], [/usr/bin$PATH_SEPARATOR$PATH])])
  AS_IF([test "x$PYTHON" = x],
    [python_missing="python3 (apt-get install python3-dev)"],
    [AC_MSG_CHECKING([for the Python headers of $PYTHON])
     python_inc=`$PYTHON -c "import sysconfig; print(sysconfig.get_paths()[['include']])" 2>/dev/null`
     AS_IF([test -f "$python_inc/Python.h"], [AC_MSG_RESULT([$python_inc])],
       [AC_MSG_RESULT([no]); python_missing="Python.h of $PYTHON (apt-get install python3-dev)"])
     AC_MSG_CHECKING([for NumPy's headers])
     numpy_inc=`$PYTHON -c "import numpy; print(numpy.get_include())" 2>/dev/null`
     AS_IF([test -n "$numpy_inc" && test -f "$numpy_inc/numpy/arrayobject.h"], [AC_MSG_RESULT([$numpy_inc])],
       [AC_MSG_RESULT([no]); python_missing="$python_missing${python_missing:+, }NumPy for $PYTHON (apt-get install python3-numpy)"])
     AC_MSG_CHECKING([for pybind11])
     pybind11_inc=`$PYTHON -c "import pybind11; print(pybind11.get_include())" 2>/dev/null`
     AS_IF([test -n "$pybind11_inc" && test -f "$pybind11_inc/pybind11/numpy.h"], [AC_MSG_RESULT([$pybind11_inc])],
       [AC_MSG_RESULT([no]); python_missing="$python_missing${python_missing:+, }pybind11 for $PYTHON (apt-get install python3-pybind11 pybind11-dev)"])])
  AS_IF([test -z "$python_missing"], [
    PYTHON_CPPFLAGS="-I$pybind11_inc -I$python_inc -I$numpy_inc"
    AC_MSG_CHECKING([whether a pybind11 module compiles])
    AC_LANG_PUSH([C++])
    save_CPPFLAGS="$CPPFLAGS"; CPPFLAGS="$CPPFLAGS $PYTHON_CPPFLAGS"
    AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[#include <pybind11/numpy.h>]], [[pybind11::array_t<float> a;]])],
      [AC_MSG_RESULT([yes])],
      [AC_MSG_RESULT([no]); python_missing="a compiling pybind11 (see config.log)"])
    CPPFLAGS="$save_CPPFLAGS"
    AC_LANG_POP([C++])])
  AS_IF([test -n "$python_missing"],
    [AS_IF([test "x$enable_python" = xyes],
       [AC_MSG_ERROR([--enable-python: missing $python_missing])],
       [AC_MSG_WARN([the Python module is not built: missing $python_missing]); enable_python=no])],
    [enable_python=yes])
])
AS_IF([test "x$enable_python" = xyes && test "x$PYTHON_SITEDIR" = x], [
  # The site-packages the interpreter searches for this prefix (Debian:
  # dist-packages under /usr/local, its deb_system scheme under /usr).
  python_prefix="$prefix"; test "x$python_prefix" = xNONE && python_prefix="$ac_default_prefix"
  PYTHON_SITEDIR=`$PYTHON -c "
import sys, sysconfig
p = sys.argv[[1]]
schemes = sysconfig.get_scheme_names()
if p == '/usr/local' and sysconfig.get_default_scheme() == 'posix_local':
    print(sysconfig.get_path('platlib'))
elif p == '/usr' and 'deb_system' in schemes:
    print(sysconfig.get_path('platlib', 'deb_system'))
else:
    print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': p, 'platbase': p}))
" "$python_prefix"`
  AS_IF([test "x$PYTHON_SITEDIR" = x], [AC_MSG_ERROR([$PYTHON did not report its site-packages: set --with-python-sitedir])])
])
AS_IF([test "x$enable_python" = xyes],
  [AC_MSG_CHECKING([for pytest (make check of the Python module)])
   AS_IF([$PYTHON -c "import pytest" 2>/dev/null], [have_pytest=yes], [have_pytest=no])
   AC_MSG_RESULT([$have_pytest])])
AC_SUBST([PYTHON_CPPFLAGS])
AC_SUBST([PYTHON_SITEDIR])
AC_SUBST([have_pytest])
AM_CONDITIONAL([EOSKIT_BUILD_PYTHON], [test "x$enable_python" = xyes])

# Developer mode: warnings are errors (check.sh --werror).
AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors (developers)])],
  [], [enable_werror=no])
AS_IF([test "x$enable_werror" = xyes], [EOSKIT_WERROR=-Werror], [EOSKIT_WERROR=])
AC_SUBST([EOSKIT_WERROR])

# The Python that `eoskit planet` runs its plotting script with (matplotlib):
# PYTHON if set, else Debian's /usr/bin/python3, else python3 on PATH.
AC_ARG_VAR([PYTHON], [Python 3 with matplotlib, for the plots of eoskit planet])
AS_IF([test -z "$PYTHON"],
  [AS_IF([test -x /usr/bin/python3], [PYTHON=/usr/bin/python3], [PYTHON=python3])])
AC_SUBST([PYTHON])

# The C compiler used by the C-compatibility test (strict C99).
AC_SUBST([C99_STRICT_FLAGS], ["-std=c99 -Wall -Wextra -pedantic -Werror"])

AC_CONFIG_HEADERS([config.h])
AC_CONFIG_FILES([
  Makefile
  src/Makefile
  src/eoskit_config.h
  src/swift/Makefile
  tests/Makefile
  python/Makefile
  examples/Makefile
  doc/Makefile
  bench/Makefile
  eoskit.pc
])
AC_CONFIG_FILES([python/test_python.sh], [chmod +x python/test_python.sh])
AC_OUTPUT

AC_MSG_NOTICE([
  eoskit $PACKAGE_VERSION configured:
    equation of state : $with_eos ($EOS_MACRO)
    adiabatic index   : $with_gamma
    hydro dimension   : $with_dim
    HDF5              : $HDF5_CFLAGS $HDF5_LIBS
    GSL               : $GSL_CFLAGS $GSL_LIBS
    yaml-cpp          : $YAML_CPP_LIBS
    eoskit program    : $enable_program
    GoogleTest        : $have_gtest
    Python module     : $enable_python${PYTHON_SITEDIR:+ ($PYTHON, into $PYTHON_SITEDIR)}
    warnings as errors: $enable_werror
])
