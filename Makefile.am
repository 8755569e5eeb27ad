# SPDX-License-Identifier: LGPL-3.0-or-later
ACLOCAL_AMFLAGS = -I m4
SUBDIRS = src src/swift tests python examples doc bench

# The benchmarks (bench/Makefile.am): never part of all or check.
bench: all
	cd bench && $(MAKE) $(AM_MAKEFLAGS) bench
.PHONY: bench

pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = eoskit.pc

EXTRA_DIST = README.md LICENSE COPYING check.sh run.sh tools/ensure-deps.sh tools/sanitize.sh tools/fuzz.sh \
  tools/swift-check.sh tools/swift_check.py tools/swift_snapshot_check.c tools/h5_layout.py \
  .ci/run eoskit.pc.in m4/eoskit.m4 reference/swift_reference.hpp \
  fuzz/README.md \
  fuzz/corpus/hm80_table/crlf_2x2.txt \
  fuzz/corpus/hm80_table/truncated.txt \
  fuzz/corpus/hm80_table/valid_3x3.txt \
  fuzz/corpus/ic_reader/ic_4_particles.hdf5 \
  fuzz/corpus/ic_reader/ic_4_particles_units.hdf5 \
  fuzz/corpus/parameters/anchors.yml \
  fuzz/corpus/parameters/swift_example.yml \
  fuzz/corpus/parameters/units_eos.yml \
  fuzz/corpus/sesame_table/defects_2x2.txt \
  fuzz/corpus/sesame_table/valid_3x3.txt \
  fuzz/findings/ic_reader-hdf5-H5Aexists-heap-overflow.bin \
  fuzz/fuzz_hm80_table.cc \
  fuzz/fuzz_ic_reader.cc \
  fuzz/fuzz_parameters.cc \
  fuzz/fuzz_sesame_table.cc \
  fuzz/fuzz_util.hpp
