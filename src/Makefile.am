# eoskit library, headers and the eoskit program.
AM_CPPFLAGS = -I$(top_builddir)/src -I$(top_srcdir)/src \
  $(HDF5_CFLAGS) $(GSL_CFLAGS) $(YAML_CPP_CFLAGS)
AM_CXXFLAGS = -Wall -Wextra $(OPENMP_CXXFLAGS)

lib_LTLIBRARIES = libeoskit.la
libeoskit_la_SOURCES = \
  eos/errors.cpp eos/units.cpp eos/parameters.cpp eos/eos_init.cpp \
  eos/ideal_gas_thermal.cpp tables/table_reader.cpp tables/table_cache.cpp \
  io/ic_reader.cpp io/snapshot_writer.cpp \
  sph/neighbours.cpp sph/hydro.cpp sph/driver.cpp sph/scenes.cpp
# Exactly one module's C++ side is built: the configured one.
if EOS_IS_IDEAL_GAS
libeoskit_la_SOURCES += equation_of_state/ideal_gas/init.cpp
endif
if EOS_IS_ISOTHERMAL_GAS
libeoskit_la_SOURCES += equation_of_state/isothermal/init.cpp
endif
if EOS_IS_PLANETARY
libeoskit_la_SOURCES += equation_of_state/planetary/init.cpp \
  equation_of_state/planetary/locate_table.cpp \
  equation_of_state/planetary/tillotson_build.cpp \
  equation_of_state/planetary/table_build.cpp \
  equation_of_state/planetary/swift_soundspeed.cpp
endif
EXTRA_libeoskit_la_SOURCES = \
  equation_of_state/ideal_gas/init.cpp equation_of_state/isothermal/init.cpp \
  equation_of_state/planetary/init.cpp equation_of_state/planetary/locate_table.cpp \
  equation_of_state/planetary/tillotson_build.cpp equation_of_state/planetary/table_build.cpp \
  equation_of_state/planetary/swift_soundspeed.cpp
libeoskit_la_LIBADD = $(YAML_CPP_LIBS) $(GSL_LIBS) $(HDF5_LIBS)
libeoskit_la_LDFLAGS = -version-info 0:0:0 $(OPENMP_CXXFLAGS)

# The C-compatible headers, installed under $(includedir)/eoskit.
nobase_pkginclude_HEADERS = \
  equation_of_state.h eos.h eos_errno.h adiabatic_index.h inline.h \
  equation_of_state/ideal_gas/equation_of_state.h \
  equation_of_state/ideal_gas/ideal_gas_kernels.h \
  equation_of_state/isothermal/equation_of_state.h \
  equation_of_state/planetary/equation_of_state.h \
  equation_of_state/planetary/ideal_gas.h \
  equation_of_state/planetary/tillotson.h \
  equation_of_state/planetary/hm80.h equation_of_state/planetary/sesame.h \
  equation_of_state/planetary/batch.h \
  equation_of_state/planetary/materials.def
nodist_pkginclude_HEADERS = eoskit_config.h

noinst_HEADERS = \
  eos/error.hpp eos/report.hpp eos/module.hpp eos/state.hpp eos/units.hpp \
  eos/parameters.hpp eos/functions.hpp eos/ideal_gas_thermal.hpp tables/table_reader.hpp \
  tables/table_cache.hpp tables/cache_schema.hpp \
  equation_of_state/planetary/registry.hpp equation_of_state/planetary/builders.hpp \
  equation_of_state/planetary/swift_soundspeed.hpp \
  io/hdf5_schema.hpp io/hdf5_util.hpp io/particles.hpp io/ic_reader.hpp io/snapshot_writer.hpp \
  sph/kernel.hpp sph/neighbours.hpp sph/hydro.hpp sph/driver.hpp sph/scenes.hpp \
  cli/commands.hpp cli/probe.hpp cli/sph_command.hpp cli/stress_command.hpp stress/stress.hpp

# The subcommands, shared by the program and the tests.
noinst_LTLIBRARIES = libeoskit_cli.la
libeoskit_cli_la_SOURCES = cli/probe.cpp cli/eval.cpp cli/info.cpp cli/sph_command.cpp \
  cli/stress_command.cpp stress/stress.cpp

bin_PROGRAMS = eoskit
eoskit_SOURCES = cli/eoskit.cpp
eoskit_LDADD = libeoskit_cli.la libeoskit.la
eoskit_LDFLAGS = $(OPENMP_CXXFLAGS)

EXTRA_DIST = eoskit_config.h.in
DISTCLEANFILES = eoskit_config.h
