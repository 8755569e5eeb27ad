ACLOCAL_AMFLAGS = -I m4
SUBDIRS = src tests examples doc

pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = eoskit.pc

EXTRA_DIST = README.md check.sh run.sh tools/ensure-deps.sh .ci/run eoskit.pc.in m4/eoskit.m4
