# SPDX-License-Identifier: LGPL-3.0-or-later
EXTRA_DIST = EoSTables/get_eos_tables.sh EoSTables/README.md EoSTables/materials.list \
  .gitignore \
  README.md \
  tools/swift_ic.py \
  python/phase_diagram.py \
  tools/riemann.py \
  tools/sod.py \
  tools/sod_check.py \
  tools/eoskit_eval.py \
  tools/hugoniot.py \
  tools/common.sh \
  tools/stability.py \
  SodShock_1D/README.md \
  SodShock_1D/sodShock.yml \
  SodShock_1D/makeIC.py \
  SodShock_1D/check.py \
  SodShock_1D/plotSolution.py \
  SodShock_1D/run.sh \
  SodShock_3D/README.md \
  SodShock_3D/sodShock.yml \
  SodShock_3D/makeIC.py \
  SodShock_3D/check.py \
  SodShock_3D/plotSolution.py \
  SodShock_3D/run.sh \
  SodShock_3D/bench.sh \
  PlanarImpact/README.md \
  PlanarImpact/makeIC.py \
  PlanarImpact/check.py \
  PlanarImpact/run.sh \
  PlanarImpact/planarImpact_granite.yml \
  PlanarImpact/planarImpact_iron.yml \
  SquareTest/README.md \
  SquareTest/makeIC.py \
  SquareTest/check.py \
  SquareTest/run.sh \
  SquareTest/square_ideal.yml \
  SquareTest/square_planetary.yml \
  SquareTest/square_ideal_long.yml \
  SquareTest/square_planetary_long.yml \
  SettledSlab/README.md \
  SettledSlab/makeIC.py \
  SettledSlab/run.sh \
  SettledSlab/slab_settle.yml \
  SettledSlab/slab.yml \
  SettledSlab/slab_long.yml \
  LayeredShockTube/README.md \
  LayeredShockTube/makeIC.py \
  LayeredShockTube/check.py \
  LayeredShockTube/run.sh \
  LayeredShockTube/layered.yml \
  Planets/README.md \
  Planets/run.sh \
  Planets/check.py \
  Planets/earth_like.yml \
  Planets/sesame_planet.yml \
  Planets/ice_giant.yml \
  Planets/impact.yml \
  GiantImpact/README.md \
  GiantImpact/run.sh \
  GiantImpact/impact.yml \
  GiantImpact/giant_impact.yml \
  GiantImpact/check.py \
  GiantImpact/plot.py

# The planetary build installs the table fetcher as eoskit-get-tables, with the
# registry's table list (materials.list) in $(pkgdatadir): the installed copy
# reads that list and fetches into the current directory by default.
if EOS_IS_PLANETARY
pkgdata_DATA = EoSTables/materials.list

install-exec-local:
	$(MKDIR_P) '$(DESTDIR)$(bindir)'
	sed -e "s|^MATERIALS_LIST=.*|MATERIALS_LIST='$(pkgdatadir)/materials.list'|" \
	    -e 's|^DEFAULT_DEST=.*|DEFAULT_DEST=.|' \
	    '$(srcdir)/EoSTables/get_eos_tables.sh' > '$(DESTDIR)$(bindir)/eoskit-get-tables.tmp'
	chmod 755 '$(DESTDIR)$(bindir)/eoskit-get-tables.tmp'
	mv -f '$(DESTDIR)$(bindir)/eoskit-get-tables.tmp' '$(DESTDIR)$(bindir)/eoskit-get-tables'

uninstall-local:
	rm -f '$(DESTDIR)$(bindir)/eoskit-get-tables'
endif
