# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: one library per layer.
#   libeoskit      the equation of state a host code links (installed): the
#                  kernels' cold path, parameters, units, tables, cache.
#   libeoskit_sph  the SPH driver, self-gravity, the HDF5 IC/snapshot code and
#                  (planetary build) the planets: profiles, particles, impact
#                  ICs (the eoskit program and the tests use it).
#   libeoskit_cli  the eoskit subcommands and the stress engine.
AM_CPPFLAGS = -I$(top_builddir)/src -I$(top_srcdir)/src \
  $(HDF5_CFLAGS) $(GSL_CFLAGS) $(YAML_CPP_CFLAGS)
AM_CXXFLAGS = -Wall -Wextra $(OPENMP_CXXFLAGS) $(EOSKIT_WERROR)

# The planetary families (families.def): kernel headers and builder files.
planetary_family_headers = \
  equation_of_state/planetary/ideal_gas.h equation_of_state/planetary/tillotson.h \
  equation_of_state/planetary/hm80.h equation_of_state/planetary/sesame.h \
  equation_of_state/planetary/scan_bisect.h
planetary_family_sources = \
  equation_of_state/planetary/ideal_gas_build.cpp \
  equation_of_state/planetary/tillotson_build.cpp \
  equation_of_state/planetary/tillotson_params.cpp \
  equation_of_state/planetary/tillotson_cold_curve.cpp \
  equation_of_state/planetary/tillotson_isentropes.cpp \
  equation_of_state/planetary/hm80_build.cpp \
  equation_of_state/planetary/sesame_build.cpp \
  equation_of_state/planetary/sesame_index.cpp \
  equation_of_state/planetary/sesame_resample.cpp \
  equation_of_state/planetary/table_repair.cpp \
  equation_of_state/planetary/table_build_cache.cpp
planetary_sources = equation_of_state/planetary/init.cpp \
  equation_of_state/planetary/locate_table.cpp \
  equation_of_state/planetary/swift_soundspeed.cpp $(planetary_family_sources)

lib_LTLIBRARIES = libeoskit.la
libeoskit_la_SOURCES = \
  eos/errors.cpp eos/units.cpp eos/parameters.cpp eos/eos_keys.cpp eos/eos_init.cpp \
  eos/ideal_gas_thermal.cpp eos/table_flags.cpp tables/table_reader.cpp tables/table_writer.cpp \
  tables/table_cache.cpp
# Exactly one module's C++ side is built: the configured one.
if EOS_IS_IDEAL_GAS
libeoskit_la_SOURCES += equation_of_state/ideal_gas/init.cpp
endif
if EOS_IS_ISOTHERMAL_GAS
libeoskit_la_SOURCES += equation_of_state/isothermal/init.cpp
endif
if EOS_IS_PLANETARY
libeoskit_la_SOURCES += $(planetary_sources)
endif
EXTRA_libeoskit_la_SOURCES = \
  equation_of_state/ideal_gas/init.cpp equation_of_state/isothermal/init.cpp \
  $(planetary_sources)
libeoskit_la_LIBADD = $(YAML_CPP_LIBS) $(GSL_LIBS) $(HDF5_LIBS)
libeoskit_la_LDFLAGS = -version-info 0:0:0 $(OPENMP_CXXFLAGS)

# The C-compatible headers, installed under $(includedir)/eoskit.
nobase_pkginclude_HEADERS = \
  equation_of_state.h eos.h eos_errno.h adiabatic_index.h inline.h \
  equation_of_state/ideal_gas/equation_of_state.h \
  equation_of_state/ideal_gas/ideal_gas_kernels.h \
  equation_of_state/isothermal/equation_of_state.h \
  equation_of_state/planetary/equation_of_state.h \
  equation_of_state/planetary/batch.h \
  equation_of_state/planetary/families.def \
  equation_of_state/planetary/materials.def \
  $(planetary_family_headers)
nodist_pkginclude_HEADERS = eoskit_config.h

noinst_HEADERS = \
  eos/error.hpp eos/report.hpp eos/module.hpp eos/state.hpp eos/units.hpp \
  eos/parameters.hpp eos/eos_keys.hpp eos/functions.hpp eos/ideal_gas_thermal.hpp eos/table_flags.hpp \
  tables/table_reader.hpp tables/table_writer.hpp \
  tables/table_cache.hpp tables/cache_schema.hpp \
  equation_of_state/planetary/registry.hpp equation_of_state/planetary/builders.hpp \
  equation_of_state/planetary/tillotson_build.hpp equation_of_state/planetary/table_build.hpp \
  equation_of_state/planetary/swift_soundspeed.hpp \
  io/hdf5_schema.hpp io/hdf5_util.hpp io/particles.hpp io/ic_reader.hpp io/snapshot_writer.hpp \
  sph/kernel.hpp sph/neighbours.hpp sph/hydro.hpp sph/driver.hpp sph/statistics.hpp sph/restart.hpp sph/scenes.hpp \
  gravity/gravity.hpp gravity/plummer.hpp \
  planet/profile.hpp planet/roots.hpp planet/eos_relation.hpp planet/particles.hpp \
  planet/impact.hpp planet/config.hpp planet/planet.h cli/planet_command.hpp \
  cli/commands.hpp cli/probe.hpp cli/sph_command.hpp cli/stress_command.hpp stress/stress.hpp

# The driver layer and the subcommands, shared by the program and the tests.
noinst_LTLIBRARIES = libeoskit_sph.la libeoskit_cli.la
libeoskit_sph_la_SOURCES = io/ic_reader.cpp io/snapshot_writer.cpp \
  sph/neighbours.cpp sph/hydro.cpp sph/driver.cpp sph/statistics.cpp sph/restart.cpp sph/scenes.cpp gravity/octree.cpp \
  gravity/plummer.cpp
# Planets need MaterialIDs: planetary builds only.
planet_sources = planet/profile.cpp planet/eos_relation.cpp planet/particles.cpp \
  planet/impact.cpp planet/config.cpp planet/planet_c.cpp
if EOS_IS_PLANETARY
libeoskit_sph_la_SOURCES += $(planet_sources)
endif
EXTRA_libeoskit_sph_la_SOURCES = $(planet_sources)
libeoskit_sph_la_LIBADD = libeoskit.la $(HDF5_LIBS) $(GSL_LIBS)
libeoskit_cli_la_SOURCES = cli/probe.cpp cli/eval.cpp cli/info.cpp cli/sph_command.cpp \
  cli/stress_command.cpp stress/stress.cpp cli/planet_command.cpp
libeoskit_cli_la_LIBADD = libeoskit_sph.la
# eoskit planet runs the plotting script: the installed one, else the source tree's.
libeoskit_cli_la_CPPFLAGS = $(AM_CPPFLAGS) -DEOSKIT_PKGDATADIR='"$(pkgdatadir)"' \
  -DEOSKIT_SRCDIR='"$(abs_top_srcdir)"' -DEOSKIT_PYTHON_DEFAULT='"$(PYTHON)"'
if EOS_IS_PLANETARY
pkgdata_SCRIPTS = planet/plot_planet.py
endif

# The program needs CLI11; configure --disable-program builds the libraries
# alone.
if EOSKIT_BUILD_PROGRAM
bin_PROGRAMS = eoskit
endif
eoskit_SOURCES = cli/eoskit.cpp
eoskit_LDADD = libeoskit_cli.la
eoskit_LDFLAGS = $(OPENMP_CXXFLAGS)

EXTRA_DIST = eoskit_config.h.in planet/plot_planet.py
DISTCLEANFILES = eoskit_config.h
