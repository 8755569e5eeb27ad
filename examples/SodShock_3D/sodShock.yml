# SPDX-License-Identifier: LGPL-3.0-or-later
# Sod shock tube in 3D (SWIFT's examples/HydroTests/SodShock_3D, eoskit version).
# eta = 1.487 (~93 neighbours with Wendland C2): the set-up of SWIFT's reference runs.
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

Statistics:                # SWIFT requires it; eoskit writes statistics.txt too
  delta_time: 0.05

SPH:
  resolution_eta:   1.487
  CFL_condition:    0.1
  h_tolerance:      1e-4
  viscosity_alpha:  1.5
  kernel:           wendland_C2

Scheduler:                 # SWIFT: 3 cells across the thin box of run.sh --large
  max_top_level_cells: 48

InitialConditions:
  file_name: sodShock.hdf5
  periodic:  1

EoS:                       # SWIFT's planetary build: material 0 is its ideal gas
  planetary_use_idg_def: 1
