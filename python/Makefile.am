# SPDX-License-Identifier: LGPL-3.0-or-later
# The Python module eoskit (configure --enable-python; doc/python.md): the
# package eoskit/ with its extension _eoskit.so, installed into the
# interpreter's site-packages; make check runs its pytest suite.
pysources = eoskit/__init__.py eoskit/_tables.py eoskit/_planet.py
EXTRA_DIST = $(pysources) tests/test_eoskit.py tests/test_tables.py tests/test_planet.py \
  tests/test_example_phase_diagram.py py_shared.hpp \
  tests/conftest.py

if EOSKIT_BUILD_PYTHON
eoskitpydir = $(PYTHON_SITEDIR)/eoskit
eoskitpy_LTLIBRARIES = _eoskit.la
eoskitpy_DATA = $(pysources)
_eoskit_la_SOURCES = eoskit_module.cpp tables.cpp planet.cpp py_shared.hpp
_eoskit_la_CPPFLAGS = -I$(top_builddir)/src -I$(top_srcdir)/src $(PYTHON_CPPFLAGS)
# pybind11 asks for hidden symbols (only PyInit__eoskit is exported).
# -ffp-contract=off: the batch entry points are also built for CPUs with
# FMA (eoskit_module.cpp), where GCC would otherwise fuse a * b + c and
# round differently from the scalar functions of a baseline build.
_eoskit_la_CXXFLAGS = -Wall -Wextra -fvisibility=hidden -ffp-contract=off $(OPENMP_CXXFLAGS) \
  $(EOSKIT_WERROR)
_eoskit_la_LDFLAGS = -module -avoid-version -shared $(OPENMP_CXXFLAGS)
_eoskit_la_LIBADD = $(top_builddir)/src/libeoskit.la
# Planets (eoskit.planet) live in the driver layer, a convenience library
# whose objects the module takes in.
if EOS_IS_PLANETARY
_eoskit_la_LIBADD += $(top_builddir)/src/libeoskit_sph.la
endif

# The .la file is libtool's bookkeeping, not part of the Python package.
# Without the .la, libtool's uninstall does not know the .so: remove it here.
install-data-hook:
	rm -f $(DESTDIR)$(eoskitpydir)/_eoskit.la

uninstall-hook:
	rm -f $(DESTDIR)$(eoskitpydir)/_eoskit.so
	rm -rf $(DESTDIR)$(eoskitpydir)/__pycache__
	-rmdir $(DESTDIR)$(eoskitpydir) 2>/dev/null

TESTS = test_python.sh
endif

clean-local:
	rm -rf stage
