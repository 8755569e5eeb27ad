# SPDX-License-Identifier: LGPL-3.0-or-later
# Planar impact of two slabs of SESAME iron 2140 (MaterialID 300, table SESAME_iron_2140.txt) at +-500 m/s.
# SI internal units; the run ends when each shock has crossed ~1/4 of its slab.
InternalUnitSystem:
  UnitMass_in_cgs:     1000.
  UnitLength_in_cgs:   100.
  UnitVelocity_in_cgs: 100.
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   6.5e-5
  dt_min:     1e-12
  dt_max:     1e-5

Snapshots:
  basename:   planarImpact_iron
  time_first: 0.
  delta_time: 6.5e-5

SPH:
  resolution_eta:   1.2348
  CFL_condition:    0.1
  h_tolerance:      1e-4
  viscosity_alpha:  1.5

InitialConditions:
  file_name: planarImpact_iron.hdf5
  periodic:  1
EoS:
  table_directory: ../EoSTables   # --tables wins (run.sh passes it)
