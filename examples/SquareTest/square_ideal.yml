# SPDX-License-Identifier: LGPL-3.0-or-later
# Square test: ideal gas (MaterialID 0), rho 4 in 1, P = 2.5; t = 0.5 (~2 sound crossings of the square).
# SI internal units.
InternalUnitSystem:
  UnitMass_in_cgs:     1000.
  UnitLength_in_cgs:   100.
  UnitVelocity_in_cgs: 100.
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   0.5

Snapshots:
  basename:   square_ideal
  time_first: 0.
  delta_time: 0.5

SPH:
  resolution_eta:   1.2348
  CFL_condition:    0.1
  viscosity_alpha:  1.5

InitialConditions:
  file_name: square_ideal.hdf5
  periodic:  1
