# SPDX-License-Identifier: LGPL-3.0-or-later
# The README's main job: eoskit sph on the ICs of impact.yml (eoskit planet).
# The layout and units of SWIFT's examples/Planetary parameter files: a SWIFT
# user can run these ICs with this file in SWIFT too (doc/gravity.md lists
# what eoskit sph reads of Gravity:, Statistics: and Restarts:).

# Earth masses, Earth radii and seconds (SWIFT's planetary units).
InternalUnitSystem:
  UnitMass_in_cgs:     5.9724e27   # g: 1 M_earth
  UnitLength_in_cgs:   6.371e8     # cm: 1 R_earth
  UnitVelocity_in_cgs: 6.371e8     # cm/s: time unit 1 s
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   4000.                # s: contact at 458 s
  dt_min:     1e-4
  dt_max:     100.

Snapshots:
  subdir:     snapshots
  basename:   giant_impact
  time_first: 0.
  delta_time: 500.

Statistics:
  time_first: 0.
  delta_time: 100.

Restarts:
  enable:      1
  onexit:      1                   # a checkpoint at the end: --restart with a later time_end continues
  subdir:      restart
  basename:    giant_impact
  delta_hours: 0.05                # 3 minutes of wall time

SPH:
  resolution_eta:  1.2348
  CFL_condition:   0.2
  h_max:           0.5             # R_earth
  viscosity_alpha: 1.5

Gravity:
  eta:                           0.025
  MAC:                           geometric
  theta_cr:                      0.5
  max_physical_baryon_softening: 0.02   # R_earth (127 km)

InitialConditions:
  file_name: giant_impact.hdf5
  periodic:  0

EoS:
  planetary_use_Til_iron:    1
  planetary_use_Til_granite: 1
