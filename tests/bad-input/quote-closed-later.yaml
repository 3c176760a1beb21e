# A quote not closed on its line: the next quote of the file, on line 13, closes it.
name: bad input
aircraft:
  mass: 7400 kg
  engine: "subsonic_jet
  wing_area: 36 m^2
  CL_alpha: 0.0384615 /deg
  CD0: 0.015
  k: 0.4
condition:
  altitude: 0 m
  speed: 200 m/s
  atmosphere: "isa"
