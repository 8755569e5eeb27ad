# SPDX-License-Identifier: LGPL-3.0-or-later
# Sod shock tube in 1D (SWIFT's examples/HydroTests/SodShock_1D, eoskit version).
# SI internal units (the ICs carry /Units in SI too).
InternalUnitSystem:
  UnitMass_in_cgs:     1000.
  UnitLength_in_cgs:   100.
  UnitVelocity_in_cgs: 100.
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   0.2
  dt_min:     1e-7
  dt_max:     1e-2

Snapshots:
  basename:   sodShock
  time_first: 0.
  delta_time: 0.2

SPH:
  resolution_eta:   1.2348
  CFL_condition:    0.1
  h_tolerance:      1e-4
  viscosity_alpha:  1.5
  kernel:           wendland_C2

InitialConditions:
  file_name: sodShock.hdf5
  periodic:  1
