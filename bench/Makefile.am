# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit benchmarks: built and run only by `make bench` (never by `make all`
# or `make check`).  The accuracy benchmark needs the planetary build and the
# table mirror (EOSKIT_TABLE_MIRROR, default ../shared/eos_tables).
AM_CPPFLAGS = -I$(top_builddir)/src -I$(top_srcdir)/src -I$(top_srcdir)/reference
AM_CXXFLAGS = -Wall -Wextra $(EOSKIT_WERROR)

EXTRA_PROGRAMS = eoskit_bench_accuracy eoskit_speed_bench eoskit_error_bench eoskit_gravity_bench
eoskit_bench_accuracy_SOURCES = accuracy/accuracy.cpp accuracy/eval_counts.cpp \
  accuracy/eval_counts.hpp
eoskit_bench_accuracy_LDADD = $(top_builddir)/src/libeoskit.la
eoskit_bench_accuracy_LDFLAGS = -pthread
eoskit_speed_bench_SOURCES = speed/speed_bench.cpp
eoskit_speed_bench_LDADD = $(top_builddir)/src/libeoskit.la
eoskit_error_bench_SOURCES = error/error_bench.cpp
eoskit_error_bench_LDADD = $(top_builddir)/src/libeoskit.la
eoskit_gravity_bench_SOURCES = gravity/gravity_bench.cpp
eoskit_gravity_bench_CXXFLAGS = $(AM_CXXFLAGS) $(OPENMP_CXXFLAGS)
eoskit_gravity_bench_LDADD = $(top_builddir)/src/libeoskit_sph.la $(top_builddir)/src/libeoskit.la
eoskit_gravity_bench_LDFLAGS = $(OPENMP_CXXFLAGS)

CLEANFILES = $(EXTRA_PROGRAMS) benchmarks-accuracy.tsv benchmarks-error.tsv \
  benchmarks-error-*.png
EXTRA_DIST = error/plot_error.py

EOSKIT_TABLE_MIRROR ?= $(abs_top_srcdir)/../shared/eos_tables

if EOS_IS_PLANETARY
bench: eoskit_bench_accuracy$(EXEEXT) eoskit_speed_bench$(EXEEXT) eoskit_error_bench$(EXEEXT)
	./eoskit_speed_bench$(EXEEXT) --tables '$(EOSKIT_TABLE_MIRROR)'
	./eoskit_error_bench$(EXEEXT) --tables '$(EOSKIT_TABLE_MIRROR)' --tsv benchmarks-error.tsv
	-/usr/bin/python3 $(srcdir)/error/plot_error.py benchmarks-error.tsv .
	./eoskit_bench_accuracy$(EXEEXT) --tables '$(EOSKIT_TABLE_MIRROR)' --tsv benchmarks-accuracy.tsv
else
bench:
	@echo "make bench: the accuracy benchmark needs --with-equation-of-state=planetary"
endif
.PHONY: bench

# eoskit planet against WoMa and SEAGen on the same inputs, side by side
# (doc/planets.md): `make -C bench bench-planets WOMA=DIR SEAGEN=DIR`, with DIR
# the folders holding their public `woma` and `seagen` packages (fetched
# outside this tree; /usr/bin/python3 with numba, scipy, h5py).  Never part of check.
EXTRA_DIST += planets/compare_woma.py
bench-planets:
	@if test -z '$(WOMA)' || test -z '$(SEAGEN)'; then \
	  echo "make bench-planets WOMA=DIR SEAGEN=DIR (folders holding the woma and seagen packages)"; \
	  exit 2; fi
	/usr/bin/python3 $(srcdir)/planets/compare_woma.py --woma '$(WOMA)' --seagen '$(SEAGEN)' \
	  --eoskit $(top_builddir)/src/eoskit --tables '$(EOSKIT_TABLE_MIRROR)'
.PHONY: bench-planets

# Driver-level error against wall time (bench/driver/ladder.sh, doc/benchmarks-driver.md):
# `make -C bench bench-driver`, never part of check.  One build runs the ladders its
# dimension and EoS allow; give the others with EOSKIT_1D / EOSKIT_3D.
EXTRA_DIST += driver/ladder.sh driver/ladder.py
CLEANFILES += benchmarks-driver.tsv benchmarks-driver.png
bench-driver:
	EOSKIT_TABLE_MIRROR='$(EOSKIT_TABLE_MIRROR)' $(SHELL) $(srcdir)/driver/ladder.sh \
	  --eoskit '$(abs_top_builddir)/src/eoskit' \
	  $${EOSKIT_1D:+--eoskit "$$EOSKIT_1D"} $${EOSKIT_3D:+--eoskit "$$EOSKIT_3D"}
.PHONY: bench-driver

# The driver's rate and memory per particle against N (doc/sph.md, "Cost as N
# grows"): `make -C bench bench-scaling`, Sod 3D and the granite planar impact at
# N ~ 1e4, 1e5, 1e6 on 1 and 2 threads.  Never part of check.
EXTRA_DIST += driver/scaling.py
CLEANFILES += driver-scaling.tsv driver-scaling.png
bench-scaling:
	/usr/bin/python3 $(srcdir)/driver/scaling.py --eoskit '$(abs_top_builddir)/src/eoskit' \
	  --tsv driver-scaling.tsv --plot driver-scaling.png
.PHONY: bench-scaling

# Self-gravity cost and accuracy against N (doc/gravity.md): `make -C bench
# bench-gravity`, on 1 thread and on all threads, never part of check.
EXTRA_DIST += gravity/plot_gravity.py
CLEANFILES += benchmarks-gravity-1.tsv benchmarks-gravity-all.tsv benchmarks-gravity.png
bench-gravity: eoskit_gravity_bench$(EXEEXT)
	OMP_NUM_THREADS=1 ./eoskit_gravity_bench$(EXEEXT) --tsv benchmarks-gravity-1.tsv
	./eoskit_gravity_bench$(EXEEXT) --tsv benchmarks-gravity-all.tsv
	-/usr/bin/python3 $(srcdir)/gravity/plot_gravity.py benchmarks-gravity-1.tsv \
	  benchmarks-gravity-all.tsv benchmarks-gravity.png
.PHONY: bench-gravity

# The giant impact in eoskit sph and in SWIFT, side by side (doc/sph.md):
# `make -C bench bench-impact SWIFT=PATH [PARTICLES=N] [TIME_END=T] [THREADS=K]
# [TOGETHER=1]`, PATH a
# SWIFT binary built with planetary hydro and EoS.  Never part of check.
EXTRA_DIST += impact/compare_swift.sh impact/remnant.py examples/compare_swift.sh swift_common.sh
bench-impact:
	@if test -z '$(SWIFT)'; then \
	  echo "make bench-impact SWIFT=PATH (a SWIFT binary built --with-hydro=planetary --with-equation-of-state=planetary)"; \
	  exit 2; fi
	$(SHELL) $(srcdir)/impact/compare_swift.sh --swift '$(SWIFT)' --eoskit $(abs_top_builddir)/src/eoskit \
	  $${PARTICLES:+--particles $$PARTICLES} $${TIME_END:+--time-end $$TIME_END} \
	  $${THREADS:+--threads $$THREADS} $${TOGETHER:+--together}
.PHONY: bench-impact

# The examples as shipped in SWIFT and in eoskit sph, side by side (each example's
# README): `make -C bench bench-examples SWIFT=PATH [THREADS=K]`, PATH a SWIFT
# binary built with planetary hydro and EoS and --with-kernel=wendland-C2.
bench-examples:
	@if test -z '$(SWIFT)'; then \
	  echo "make bench-examples SWIFT=PATH (SWIFT built --with-hydro=planetary --with-equation-of-state=planetary --with-kernel=wendland-C2)"; \
	  exit 2; fi
	$(SHELL) $(srcdir)/examples/compare_swift.sh --swift '$(SWIFT)' \
	  --eoskit $(abs_top_builddir)/src/eoskit $${THREADS:+--threads $$THREADS}
.PHONY: bench-examples

# eoskit.pressure against a pure-NumPy Tillotson and WoMa's numba functions,
# side by side (doc/python.md): `make -C bench bench-python [WOMA=DIR]`, DIR
# the folder holding WoMa's public `woma` package (fetched outside this
# tree), on the Python module just built.  Never part of check.
EXTRA_DIST += python/tillotson_speed.py
if EOSKIT_BUILD_PYTHON
bench-python:
	rm -rf py-stage && mkdir -p py-stage/eoskit
	cp $(top_srcdir)/python/eoskit/*.py $(top_builddir)/python/.libs/_eoskit.so py-stage/eoskit/
	woma='$(WOMA)'; PYTHONPATH=py-stage LD_LIBRARY_PATH=$(top_builddir)/src/.libs \
	  $(PYTHON) $(srcdir)/python/tillotson_speed.py $${woma:+--woma "$$woma"}
else
bench-python:
	@echo "make bench-python: configure --enable-python (the eoskit module) first"; exit 2
endif
clean-local:
	rm -rf py-stage
.PHONY: bench-python
