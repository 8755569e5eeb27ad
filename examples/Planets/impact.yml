# SPDX-License-Identifier: LGPL-3.0-or-later
# A giant impact: a 0.887 M_earth target and a 0.133 M_earth impactor, each a
# Tillotson iron core (30 % of the mass) under a Tillotson granite mantle (no
# tables needed), meeting at 45 degrees at the mutual escape speed, started
# 4 R_earth apart (the example of WoMa's tutorial).  The radii follow from the
# layer masses.  One SWIFT IC, centre-of-mass frame, equal-mass particles.
Target:
  name:                impact_target
  layer_1_material:    Til_iron
  layer_1_T_rho:       power=2
  layer_1_mass:        0.2661 M_earth
  layer_2_material:    Til_granite
  layer_2_T_rho:       power=2
  layer_2_mass:        0.6209 M_earth
  surface_pressure:    1e5
  surface_temperature: 500

Impactor:
  name:                impact_impactor
  layer_1_material:    Til_iron
  layer_1_T_rho:       power=2
  layer_1_mass:        0.0399 M_earth
  layer_2_material:    Til_granite
  layer_2_T_rho:       power=2
  layer_2_mass:        0.0931 M_earth
  surface_pressure:    1e5
  surface_temperature: 500

Impact:
  impact_angle:        45          # degrees (or impact_parameter: b = sin(angle))
  speed_at_contact:    1 v_esc     # or m/s, km/s; or speed_at_infinity
  separation:          4 R_earth   # between the centres; or R_contact = R_t + R_i
  number:              1e5         # particles in both bodies, all of one mass
  file:                impact.hdf5
  seed:                1
