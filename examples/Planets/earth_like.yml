# SPDX-License-Identifier: LGPL-3.0-or-later
# An Earth-like planet: Tillotson iron core, Tillotson granite mantle (no tables needed).
# eoskit planet earth_like.yml  ->  earth_like_profile.tsv, earth_like_profile.png, earth_like.hdf5
# Given M and R, eoskit finds the core radius R_1 (WoMa's gen_prof_L2_find_R1_given_M_R).
Planet:
  name:                earth_like
  layer_1_material:    Til_iron      # MaterialID 100, from the centre out
  layer_1_T_rho:       power=2       # T = K rho^2, K from the core-mantle boundary
  layer_2_material:    Til_granite   # MaterialID 101
  layer_2_T_rho:       power=2
  surface_pressure:    1e5           # Pa
  surface_temperature: 500           # K
  mass:                1 M_earth     # 5.9724e24 kg
  radius:              1 R_earth     # 6.371e6 m

Particles:
  number:              1e5
  file:                earth_like.hdf5
  seed:                1
