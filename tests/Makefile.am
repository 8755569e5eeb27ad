# SPDX-License-Identifier: LGPL-3.0-or-later
# make check: unit tests of the configured EoS, the parameter reader, the CLI,
# and the C-compatibility programs.
AM_CPPFLAGS = -I$(top_builddir)/src -I$(top_srcdir)/src -I$(top_srcdir)/reference $(GTEST_CFLAGS) $(YAML_CPP_CFLAGS) \
  -DEOSKIT_TEST_DATA_DIR='"$(abs_srcdir)/data"' -DEOSKIT_SOURCE_DIR='"$(abs_top_srcdir)"'
AM_CXXFLAGS = -Wall -Wextra $(OPENMP_CXXFLAGS) $(EOSKIT_WERROR)
AM_LDFLAGS = $(OPENMP_CXXFLAGS)
LDADD = $(top_builddir)/src/libeoskit_cli.la $(top_builddir)/src/libeoskit_sph.la \
  $(top_builddir)/src/libeoskit.la $(GTEST_LIBS)

# The unit tests (GoogleTest); without GoogleTest one skipped test says why.
unit_tests = test_gas_eos test_parameters test_cli test_table_reader test_table_inspect test_table_writer test_hdf5_io test_hdf5_ic_errors test_sph \
  test_sph_errors test_hdf5_ic_compat test_gravity test_sph_gravity test_sph_restart test_init_threads \
  test_nan_inputs test_out_of_table test_swift_compat test_derivatives
planetary_unit_tests = test_tillotson test_tillotson_custom test_table_families test_speed_paths test_table_cache \
  test_table_refusals test_planet test_planet_settle
check_PROGRAMS =
if EOSKIT_HAVE_GTEST
check_PROGRAMS += $(unit_tests)
if EOS_IS_PLANETARY
check_PROGRAMS += $(planetary_unit_tests)
endif
else
check_SCRIPTS_NO_GTEST = test_unit_tests_need_gtest.sh
endif
# The planets' C entry points (planet.h) from a strict C99 program.
if EOS_IS_PLANETARY
check_PROGRAMS += c_planet
endif
EXTRA_PROGRAMS = $(unit_tests) $(planetary_unit_tests) c_planet
c_planet_SOURCES = c_planet.c
c_planet_CFLAGS = $(C99_STRICT_FLAGS)
c_planet_LDADD = $(top_builddir)/src/libeoskit_sph.la $(top_builddir)/src/libeoskit.la
c_planet_LINK = $(CXXLINK)
test_gas_eos_SOURCES = test_gas_eos.cc test_util.hpp
test_parameters_SOURCES = test_parameters.cc test_util.hpp
test_cli_SOURCES = test_cli.cc test_util.hpp
test_table_reader_SOURCES = test_table_reader.cc test_util.hpp
test_table_inspect_SOURCES = test_table_inspect.cc test_util.hpp
test_table_writer_SOURCES = test_table_writer.cc test_util.hpp
test_hdf5_io_SOURCES = test_hdf5_io.cc test_util.hpp hdf5_test_util.hpp
test_hdf5_ic_errors_SOURCES = test_hdf5_ic_errors.cc test_util.hpp hdf5_test_util.hpp
test_sph_SOURCES = test_sph.cc test_util.hpp sph_test_util.hpp
test_sph_errors_SOURCES = test_sph_errors.cc test_util.hpp sph_test_util.hpp
test_gravity_SOURCES = test_gravity.cc
test_sph_gravity_SOURCES = test_sph_gravity.cc test_util.hpp sph_test_util.hpp
test_sph_restart_SOURCES = test_sph_restart.cc test_util.hpp sph_test_util.hpp
test_sph_restart_CPPFLAGS = $(AM_CPPFLAGS) $(HDF5_CFLAGS)
test_sph_restart_LDADD = $(LDADD) $(HDF5_LIBS)
test_planet_SOURCES = test_planet.cc test_util.hpp
test_planet_CPPFLAGS = $(AM_CPPFLAGS) $(GSL_CFLAGS)
test_planet_LDADD = $(LDADD) $(GSL_LIBS)
test_planet_settle_SOURCES = test_planet_settle.cc
test_swift_compat_SOURCES = test_swift_compat.cc test_util.hpp
test_hdf5_io_CPPFLAGS = $(AM_CPPFLAGS) $(HDF5_CFLAGS)
test_hdf5_io_LDADD = $(LDADD) $(HDF5_LIBS)
test_hdf5_ic_errors_CPPFLAGS = $(AM_CPPFLAGS) $(HDF5_CFLAGS)
test_hdf5_ic_errors_LDADD = $(LDADD) $(HDF5_LIBS)
test_hdf5_ic_compat_SOURCES = test_hdf5_ic_compat.cc test_util.hpp sph_test_util.hpp
test_hdf5_ic_compat_CPPFLAGS = $(AM_CPPFLAGS) $(HDF5_CFLAGS)
test_hdf5_ic_compat_LDADD = $(LDADD) $(HDF5_LIBS)
test_init_threads_SOURCES = test_init_threads.cc test_util.hpp
test_nan_inputs_SOURCES = test_nan_inputs.cc test_util.hpp
test_out_of_table_SOURCES = test_out_of_table.cc test_util.hpp
test_table_cache_SOURCES = test_table_cache.cc test_util.hpp
test_speed_paths_SOURCES = test_speed_paths.cc test_util.hpp
test_tillotson_SOURCES = test_tillotson.cc test_util.hpp
test_tillotson_custom_SOURCES = test_tillotson_custom.cc test_util.hpp
test_table_families_SOURCES = test_table_families.cc test_util.hpp
test_table_refusals_SOURCES = test_table_refusals.cc test_util.hpp
test_derivatives_SOURCES = test_derivatives.cc test_util.hpp

dist_check_SCRIPTS = test_c_compat.sh test_eoskit_program.sh test_get_eos_tables.sh \
  test_configure_errors.sh test_hdf5_snapshot_h5py.sh test_examples.sh test_stress.sh \
  test_planet_cli.sh test_swift_adapter.sh test_swift_check.sh
TESTS = $(check_PROGRAMS) $(check_SCRIPTS_NO_GTEST) $(dist_check_SCRIPTS)

# One result per case (case_driver.sh): a GoogleTest case or a script's
# "PASS:/FAIL:/SKIP:" line, so that a skipped case is counted as a skip.
TEST_EXTENSIONS = .sh
LOG_DRIVER = $(SHELL) $(srcdir)/case_driver.sh
AM_LOG_DRIVER_FLAGS = --format gtest
SH_LOG_DRIVER = $(SHELL) $(srcdir)/case_driver.sh
AM_SH_LOG_DRIVER_FLAGS = --format lines

EXTRA_DIST = c_hydro.c c_planet.c data/swift_parameter_example.yml check_snapshot_h5py.py \
  test_unit_tests_need_gtest.sh case_driver.sh tables.sh \
  swift_host.c data/fake_swift/src/adiabatic_index.h data/fake_swift/src/clocks.h \
  data/fake_swift/src/common_io.h data/fake_swift/src/equation_of_state.c \
  data/fake_swift/src/equation_of_state.h data/fake_swift/src/error.h \
  data/fake_swift/src/fake_swift.c data/fake_swift/src/inline.h data/fake_swift/src/parser.h \
  data/fake_swift/src/physical_constants.h data/fake_swift/src/restart.h \
  data/fake_swift/src/units.h data/fake_swift/src/equation_of_state/planetary/equation_of_state.h

AM_TESTS_ENVIRONMENT = \
  top_builddir='$(abs_top_builddir)'; top_srcdir='$(abs_top_srcdir)'; \
  srcdir='$(abs_srcdir)'; CC='$(CC)'; CXX='$(CXX)'; \
  CFLAGS='$(CFLAGS)'; LDFLAGS='$(LDFLAGS)'; \
  C99_STRICT_FLAGS='$(C99_STRICT_FLAGS)'; MAKE='$(MAKE)'; \
  EOSKIT_EOS='$(EOS_NAME)'; EOSKIT_GAMMA='$(GAMMA_NAME)'; \
  EOSKIT_HYDRO_DIMENSION='$(HYDRO_DIMENSION)'; SWIFT_SOURCE_DIR="$${SWIFT_SOURCE_DIR:-}"; \
  . '$(abs_srcdir)/tables.sh'; EOSKIT_TABLE_MIRROR=$$(eoskit_table_dir '$(abs_top_srcdir)'); \
  export top_builddir top_srcdir srcdir CC CXX CFLAGS LDFLAGS C99_STRICT_FLAGS MAKE EOSKIT_EOS \
    EOSKIT_GAMMA EOSKIT_HYDRO_DIMENSION EOSKIT_TABLE_MIRROR SWIFT_SOURCE_DIR;

clean-local:
	rm -rf stage c-compat-work stress-short.log swift-adapter-work swift-check-work
