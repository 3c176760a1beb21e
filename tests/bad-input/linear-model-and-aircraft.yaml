# Either aircraft and condition, or linear_model, not both.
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
linear_model:
  speed: 200 m/s
  U_V: -5.88707e-3
  U_H: 0
  U_gamma: -4.90333e-2
  Gamma_V: 9.74698e-2
  Gamma_H: -5.90646e-6
