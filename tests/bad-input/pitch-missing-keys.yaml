# Pitch data without all four of chord, pitch_inertia, Cm_alpha and Cm_q: the message names the
# missing ones.
name: bad input
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.0384615 /deg
  CD0: 0.015
  k: 0.4
  engine: subsonic_jet
  chord: 5 m
  Cm_alpha: -0.5 /rad
  CL_q: 3
condition:
  altitude: 0 m
  speed: 200 m/s
