# SPDX-License-Identifier: LGPL-3.0-or-later
# Layered shock tube: hot SESAME iron (300) | cold SESAME water (302), 3D thin tube.
# SI internal units.  Tables: --tables DIR (run.sh passes only the two needed).
InternalUnitSystem:
  UnitMass_in_cgs:     1000.
  UnitLength_in_cgs:   100.
  UnitVelocity_in_cgs: 100.
  UnitCurrent_in_cgs:  1.
  UnitTemp_in_cgs:     1.

TimeIntegration:
  time_begin: 0.
  time_end:   1e-4

Snapshots:
  basename:   layered
  time_first: 0.
  delta_time: 1e-4

SPH:
  resolution_eta:   1.2348
  CFL_condition:    0.1
  viscosity_alpha:  1.5

InitialConditions:
  file_name: layered.hdf5
  periodic:  1
