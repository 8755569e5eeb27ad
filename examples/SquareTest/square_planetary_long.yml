# SPDX-License-Identifier: LGPL-3.0-or-later
# Square test, long run (hydro stability): Tillotson granite (101) in Tillotson water (102),
# equal pressure; t = 4e-3 s (~20 sound crossings of the square in granite, t_cross = 0.5 m /
# 2606 m/s = 1.92e-4 s), a snapshot every 2e-4 s.
# SI internal units.
InternalUnitSystem:
  UnitMass_in_cgs:     1000.
  UnitLength_in_cgs:   100.
  UnitVelocity_in_cgs: 100.
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   4e-3

Snapshots:
  basename:   square_planetary_long
  time_first: 0.
  delta_time: 2e-4

SPH:
  resolution_eta:   1.2348
  CFL_condition:    0.1
  viscosity_alpha:  1.5

InitialConditions:
  file_name: square_planetary.hdf5
  periodic:  1
