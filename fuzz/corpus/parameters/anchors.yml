EoS: &a
  x: *a
  y: !!binary aGVsbG8=
  "z": ~
