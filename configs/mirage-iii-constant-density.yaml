# Mirage III at sea level, 200 m/s, in an atmosphere of constant density (rho_H = 0): the course
# notes' Application 2. A3 = 0, so s1 = 0: the aperiodic mode vanishes and the phugoid is more damped
# with a longer period (T = 92.05 s). Reference values: docs/model.md §3.2.
name: Mirage III, constant density
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  thrust_angle: 0 deg
  CL_alpha: 0.03846153846153846 /deg   # C_L = alpha/26, alpha in degrees
  CD0: 0.015
  k: 0.4
  alpha_max: 26 deg
  engine: subsonic_jet
condition:
  altitude: 0 m
  speed: 200 m/s
  atmosphere: constant_density
perturbations:
  - {dV: 2 m/s, dH: 0 m, gamma: 0 deg}
