# A SWIFT-style parameter file as SWIFT users write them: many sections eoskit
# does not read, SWIFT's number notation, comments everywhere.
MetaData:
  run_name:   eoskit_swift_compatibility

InternalUnitSystem:
  UnitMass_in_cgs:     1.98841e43    # 10^10 M_sun in grams
  UnitLength_in_cgs:   3.08567758e24 # Mpc in centimeters
  UnitVelocity_in_cgs: 1e5           # km/s in centimeters per second
  UnitCurrent_in_cgs:  1             # Amperes
  UnitTemp_in_cgs:     1             # Kelvin

Cosmology:
  h:              0.6777
  a_begin:        0.0078125
  a_end:          1.0
  Omega_cdm:      0.2587481
  Omega_lambda:   0.693
  Omega_b:        0.0482519

TimeIntegration:
  time_begin: 0.
  time_end:   1e-2
  dt_min:     1e-10
  dt_max:     1e-3

Snapshots:
  basename:            output
  time_first:          0.
  delta_time:          0.01
  compression:         1

SPH:
  resolution_eta:        1.2348
  CFL_condition:         0.1
  h_max:                 10.
  minimal_temperature:   100
  H_mass_fraction:       0.755

InitialConditions:
  file_name:  ./ics.hdf5
  periodic:   1
  cleanup_h_factors: 0
  shift:    [0.0, 0.0, 0.0]

EoS:
  isothermal_internal_energy: 20.26784      # Thermal energy per unit mass (internal units)
  barotropic_vacuum_sound_speed: 2e4        # read by other SWIFT EoS, ignored here
  barotropic_core_density:       1e-13
  planetary_use_idg_def:    1               # Default ideal gas, material ID 0
  planetary_use_Til_iron:   0
  planetary_use_SESAME_iron: 0
  planetary_SESAME_iron_table_file: ./EoSTables/SESAME_iron_2140.txt

Scheduler:
  max_top_level_cells: 16
  tasks_per_cell:      1.0

Restarts:
  enable:       1
  delta_hours:  6.0
