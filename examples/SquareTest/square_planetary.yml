# SPDX-License-Identifier: LGPL-3.0-or-later
# Square test: Tillotson granite (101) in Tillotson water (102), equal pressure; t = 2e-4 s (~1 sound crossing of the square in granite).
# SI internal units.
InternalUnitSystem:
  UnitMass_in_cgs:     1000.
  UnitLength_in_cgs:   100.
  UnitVelocity_in_cgs: 100.
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   2e-4

Snapshots:
  basename:   square_planetary
  time_first: 0.
  delta_time: 2e-4

SPH:
  resolution_eta:   1.2348
  CFL_condition:    0.1
  viscosity_alpha:  1.5

InitialConditions:
  file_name: square_planetary.hdf5
  periodic:  1
