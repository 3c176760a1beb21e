# A word where a number is expected.
name: bad input
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.0384615 /deg
  CD0: 0.015
  k: small
  engine: subsonic_jet
condition:
  altitude: 0 m
  speed: 200 m/s
