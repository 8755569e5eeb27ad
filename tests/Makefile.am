# make check: unit tests of the configured EoS, the parameter reader, the CLI,
# and the C-compatibility programs.
AM_CPPFLAGS = -I$(top_builddir)/src -I$(top_srcdir)/src -I$(top_srcdir)/reference $(GTEST_CFLAGS) $(YAML_CPP_CFLAGS) \
  -DEOSKIT_TEST_DATA_DIR='"$(abs_srcdir)/data"' -DEOSKIT_SOURCE_DIR='"$(abs_top_srcdir)"'
AM_CXXFLAGS = -Wall -Wextra $(OPENMP_CXXFLAGS) $(EOSKIT_WERROR)
AM_LDFLAGS = $(OPENMP_CXXFLAGS)
LDADD = $(top_builddir)/src/libeoskit_cli.la $(top_builddir)/src/libeoskit_sph.la \
  $(top_builddir)/src/libeoskit.la $(GTEST_LIBS)

# The unit tests (GoogleTest); without GoogleTest one skipped test says why.
unit_tests = test_gas_eos test_parameters test_cli test_table_reader test_hdf5_io test_sph \
  test_gravity test_derivatives
planetary_unit_tests = test_tillotson test_table_families test_speed_paths test_table_cache
if EOSKIT_HAVE_GTEST
check_PROGRAMS = $(unit_tests)
if EOS_IS_PLANETARY
check_PROGRAMS += $(planetary_unit_tests)
endif
else
check_SCRIPTS_NO_GTEST = test_unit_tests_need_gtest.sh
endif
EXTRA_PROGRAMS = $(unit_tests) $(planetary_unit_tests)
test_gas_eos_SOURCES = test_gas_eos.cc test_util.hpp
test_parameters_SOURCES = test_parameters.cc test_util.hpp
test_cli_SOURCES = test_cli.cc test_util.hpp
test_table_reader_SOURCES = test_table_reader.cc test_util.hpp
test_hdf5_io_SOURCES = test_hdf5_io.cc test_util.hpp
test_sph_SOURCES = test_sph.cc test_util.hpp
test_gravity_SOURCES = test_gravity.cc
test_hdf5_io_CPPFLAGS = $(AM_CPPFLAGS) $(HDF5_CFLAGS)
test_hdf5_io_LDADD = $(LDADD) $(HDF5_LIBS)
test_table_cache_SOURCES = test_table_cache.cc test_util.hpp
test_speed_paths_SOURCES = test_speed_paths.cc test_util.hpp
test_tillotson_SOURCES = test_tillotson.cc test_util.hpp
test_table_families_SOURCES = test_table_families.cc test_util.hpp
test_derivatives_SOURCES = test_derivatives.cc test_util.hpp

dist_check_SCRIPTS = test_c_compat.sh test_eoskit_program.sh test_get_eos_tables.sh \
  test_configure_errors.sh test_hdf5_snapshot_h5py.sh test_examples.sh test_stress.sh
TESTS = $(check_PROGRAMS) $(check_SCRIPTS_NO_GTEST) $(dist_check_SCRIPTS)

EXTRA_DIST = c_hydro.c data/swift_parameter_example.yml check_snapshot_h5py.py \
  test_unit_tests_need_gtest.sh

AM_TESTS_ENVIRONMENT = \
  top_builddir='$(abs_top_builddir)'; top_srcdir='$(abs_top_srcdir)'; \
  srcdir='$(abs_srcdir)'; CC='$(CC)'; CXX='$(CXX)'; \
  CFLAGS='$(CFLAGS)'; LDFLAGS='$(LDFLAGS)'; \
  C99_STRICT_FLAGS='$(C99_STRICT_FLAGS)'; MAKE='$(MAKE)'; \
  EOSKIT_EOS='$(EOS_NAME)'; EOSKIT_GAMMA='$(GAMMA_NAME)'; \
  EOSKIT_HYDRO_DIMENSION='$(HYDRO_DIMENSION)'; \
  EOSKIT_TABLE_MIRROR="$${EOSKIT_TABLE_MIRROR:-$(abs_top_srcdir)/../shared/eos_tables}"; \
  export top_builddir top_srcdir srcdir CC CXX CFLAGS LDFLAGS C99_STRICT_FLAGS MAKE EOSKIT_EOS \
    EOSKIT_GAMMA EOSKIT_HYDRO_DIMENSION EOSKIT_TABLE_MIRROR;

clean-local:
	rm -rf stage c-compat-work stress-short.log
