# SPDX-License-Identifier: LGPL-3.0-or-later
# An ice giant (Uranus-like) of Hubbard & MacFarlane (1980) materials, three layers:
# HM80 rock core, HM80 H2O-CH4-NH3 ice mantle, HM80 H-He atmosphere (tables needed:
# HM80_rock.txt, HM80_ice.txt, HM80_HHe.txt; see ../EoSTables/get_eos_tables.sh).
# Given M, R and the outer radius of the ice, eoskit finds the core radius
# (WoMa's gen_prof_L3_find_R1_given_M_R_R2, the inputs of WoMa's tutorial).
Planet:
  name:                ice_giant
  layer_1_material:    HM80_rock     # MaterialID 202
  layer_1_T_rho:       isothermal
  layer_2_material:    HM80_ice      # MaterialID 201
  layer_2_T_rho:       power=0.9
  layer_2_radius:      3 R_earth
  layer_3_material:    HM80_HHe      # MaterialID 200
  layer_3_T_rho:       adiabatic
  surface_pressure:    1e5           # Pa
  surface_temperature: 70            # K
  mass:                14.5 M_earth
  radius:              4 R_earth

Particles:
  number:              1e5
  file:                ice_giant.hdf5
