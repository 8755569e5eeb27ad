# SPDX-License-Identifier: LGPL-3.0-or-later
# Settled slab, stability run: 10 t_cross (t_cross = 0.5 m / 2612 m/s = 1.91e-4 s, the granite
# layer's sound crossing), a snapshot every 1e-4 s.
# Layers along x, periodic in every direction (makeIC.py); SI internal units.
InternalUnitSystem:
  UnitMass_in_cgs:     1000.
  UnitLength_in_cgs:   100.
  UnitVelocity_in_cgs: 100.
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   2e-3

Snapshots:
  basename:   slab
  time_first: 0.
  delta_time: 1e-4

SPH:
  resolution_eta:   1.2348
  CFL_condition:    0.1
  viscosity_alpha:  1.5

InitialConditions:
  file_name: slab_in.hdf5
  periodic:  1
