# SPDX-License-Identifier: LGPL-3.0-or-later
# The README's main job: a small giant impact that needs no tables.
# eoskit planet input (doc/planets.md): a 0.887 M_earth target and a
# 0.133 M_earth impactor, each a Tillotson iron core (30 % of the mass) under
# a Tillotson granite mantle, at 45 degrees and the mutual escape speed: the
# bodies of examples/Planets/impact.yml (WoMa's tutorial), started 2 R_earth
# apart (contact after 458 s) so that a few thousand seconds show the
# collision.  1e4 particles in all, of one mass.
Target:
  name:                target
  layer_1_material:    Til_iron
  layer_1_T_rho:       power=2
  layer_1_mass:        0.2661 M_earth
  layer_2_material:    Til_granite
  layer_2_T_rho:       power=2
  layer_2_mass:        0.6209 M_earth
  surface_pressure:    1e5
  surface_temperature: 500
  plot:                none

Impactor:
  name:                impactor
  layer_1_material:    Til_iron
  layer_1_T_rho:       power=2
  layer_1_mass:        0.0399 M_earth
  layer_2_material:    Til_granite
  layer_2_T_rho:       power=2
  layer_2_mass:        0.0931 M_earth
  surface_pressure:    1e5
  surface_temperature: 500
  plot:                none

Impact:
  impact_angle:        45          # degrees
  speed_at_contact:    1 v_esc
  separation:          2 R_earth   # between the centres (contact at R_t + R_i = 1.53 R_earth)
  number:              1e4         # particles in both bodies
  file:                giant_impact.hdf5
  seed:                1
