# eoskit benchmarks: built and run only by `make bench` (never by `make all`
# or `make check`).  The accuracy benchmark needs the planetary build and the
# table mirror (EOSKIT_TABLE_MIRROR, default ../shared/eos_tables).
AM_CPPFLAGS = -I$(top_builddir)/src -I$(top_srcdir)/src -I$(srcdir) -I$(top_srcdir)/tests
AM_CXXFLAGS = -Wall -Wextra

EXTRA_PROGRAMS = eoskit_bench_accuracy eoskit_speed_bench eoskit_error_bench
eoskit_bench_accuracy_SOURCES = accuracy.cpp eval_counts.cpp eval_counts.hpp
eoskit_bench_accuracy_LDADD = $(top_builddir)/src/libeoskit.la
eoskit_bench_accuracy_LDFLAGS = -pthread
eoskit_speed_bench_SOURCES = speed/speed_bench.cpp
eoskit_speed_bench_LDADD = $(top_builddir)/src/libeoskit.la
eoskit_error_bench_SOURCES = error/error_bench.cpp
eoskit_error_bench_LDADD = $(top_builddir)/src/libeoskit.la

CLEANFILES = $(EXTRA_PROGRAMS) benchmarks-accuracy.tsv benchmarks-error.tsv \
  benchmarks-error-*.png
EXTRA_DIST = plot_error.py

EOSKIT_TABLE_MIRROR ?= $(abs_top_srcdir)/../shared/eos_tables

if EOS_IS_PLANETARY
bench: eoskit_bench_accuracy$(EXEEXT) eoskit_speed_bench$(EXEEXT) eoskit_error_bench$(EXEEXT)
	./eoskit_speed_bench$(EXEEXT) --tables '$(EOSKIT_TABLE_MIRROR)'
	./eoskit_error_bench$(EXEEXT) --tables '$(EOSKIT_TABLE_MIRROR)' --tsv benchmarks-error.tsv
	-/usr/bin/python3 $(srcdir)/plot_error.py benchmarks-error.tsv .
	./eoskit_bench_accuracy$(EXEEXT) --tables '$(EOSKIT_TABLE_MIRROR)' --tsv benchmarks-accuracy.tsv
else
bench:
	@echo "make bench: the accuracy benchmark needs --with-equation-of-state=planetary"
endif
.PHONY: bench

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
