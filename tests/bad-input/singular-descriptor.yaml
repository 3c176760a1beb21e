# CL_alpha_dot = -2mu = -4m/(rho S c) (ISA rho at sea level,
# 101325/(287.05287 288.15) kg/m^3): det E = 0, the pitch
# equations do not determine alpha_dot.
name: bad input
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.0384615 /deg
  CD0: 0.015
  k: 0.4
  engine: subsonic_jet
  chord: 5 m
  pitch_inertia: 60000 kg m^2
  Cm_alpha: -0.5 /rad
  Cm_q: -10
  CL_alpha_dot: -134.24036082566
condition:
  altitude: 0 m
  speed: 200 m/s
