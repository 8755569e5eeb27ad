# SPDX-License-Identifier: LGPL-3.0-or-later
# Planar impact of two slabs of Tillotson granite (MaterialID 101) at +-500 m/s.
# SI internal units; the run ends when each shock has crossed ~1/4 of its slab.
InternalUnitSystem:
  UnitMass_in_cgs:     1000.
  UnitLength_in_cgs:   100.
  UnitVelocity_in_cgs: 100.
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   8.8e-5
  dt_min:     1e-12
  dt_max:     1e-5

Snapshots:
  basename:   planarImpact_granite
  time_first: 0.
  delta_time: 8.8e-5

Statistics:                # SWIFT requires it; eoskit writes statistics.txt too
  delta_time: 8.8e-6

SPH:
  resolution_eta:   1.2348
  CFL_condition:    0.1
  h_tolerance:      1e-4
  viscosity_alpha:  1.5

InitialConditions:
  file_name: planarImpact_granite.hdf5
  periodic:  1

Scheduler:                 # SWIFT: 3 cells across the 8-particle-wide periodic box
  max_top_level_cells: 200

EoS:                       # SWIFT loads only the materials it is told to
  planetary_use_Til_granite: 1
