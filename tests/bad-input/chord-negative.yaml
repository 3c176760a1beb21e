# A chord must be > 0.
name: bad input
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.0384615 /deg
  CD0: 0.015
  k: 0.4
  engine: subsonic_jet
  chord: -5 m
  pitch_inertia: 60000 kg m^2
  Cm_alpha: -0.5 /rad
  Cm_q: -10
condition:
  altitude: 0 m
  speed: 200 m/s
