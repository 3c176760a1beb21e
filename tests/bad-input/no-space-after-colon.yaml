# No space after a key's ':' (YAML then reads "mass:7400 kg" as one word).
name: bad input
aircraft:
  mass:7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.0384615 /deg
  CD0: 0.015
  k: 0.4
  engine: subsonic_jet
condition:
  altitude: 0 m
  speed: 200 m/s
