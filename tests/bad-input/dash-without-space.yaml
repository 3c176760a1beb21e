# A list item without the space after its '-'.
name: bad input
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.0384615 /deg
  CD0: 0.015
  k: 0.4
  engine: subsonic_jet
condition:
  altitude: 0 m
  speed: 200 m/s
perturbations:
  -{dV: 2 m/s, dH: 10 m}
