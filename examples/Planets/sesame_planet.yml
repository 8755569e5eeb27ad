# SPDX-License-Identifier: LGPL-3.0-or-later
# A SESAME iron core and SESAME basalt mantle (tables SESAME_iron_2140.txt and
# SESAME_basalt_7530.txt; see ../EoSTables/get_eos_tables.sh), both adiabatic.
# Given M and R, eoskit finds the core radius.
Planet:
  name:                sesame_planet
  layer_1_material:    SESAME_iron   # MaterialID 300
  layer_1_T_rho:       adiabatic
  layer_2_material:    SESAME_basalt # MaterialID 301
  layer_2_T_rho:       adiabatic
  surface_pressure:    1e5           # Pa
  surface_temperature: 1000          # K
  mass:                1 M_earth
  radius:              1 R_earth

Particles:
  number:              1e5
  file:                sesame_planet.hdf5
