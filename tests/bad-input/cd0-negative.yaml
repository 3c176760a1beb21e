# CD0 may be 0 (an inviscid polar, C_D = k C_L^2), never below.
name: bad input
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.0384615 /deg
  CD0: -0.01
  k: 0.4
  engine: subsonic_jet
condition:
  altitude: 0 m
  speed: 200 m/s
