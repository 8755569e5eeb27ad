InternalUnitSystem:
  UnitMass_in_cgs: 1.98848e43
  UnitLength_in_cgs: 3.08567758e24
  UnitVelocity_in_cgs: 1e5
  UnitCurrent_in_cgs: 1
  UnitTemp_in_cgs: 1
EoS:
  planetary_use_Til_iron: 1
  planetary_HM80_HHe_table_file: ./HM80_HHe.txt
  isothermal_internal_energy: 3.5e4
  list: [1, 2, {a: b}]
