# SPDX-License-Identifier: LGPL-3.0-or-later
# Square test, long run (hydro stability): ideal gas (MaterialID 0), rho 4 in 1, P = 2.5;
# t = 10 (~20 sound crossings of the square, t_cross = 0.5 / 1.02 = 0.49), a snapshot every 0.5.
# SI internal units.
InternalUnitSystem:
  UnitMass_in_cgs:     1000.
  UnitLength_in_cgs:   100.
  UnitVelocity_in_cgs: 100.
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   10.

Snapshots:
  basename:   square_ideal_long
  time_first: 0.
  delta_time: 0.5

SPH:
  resolution_eta:   1.2348
  CFL_condition:    0.1
  viscosity_alpha:  1.5

InitialConditions:
  file_name: square_ideal.hdf5
  periodic:  1
