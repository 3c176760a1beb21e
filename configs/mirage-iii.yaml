# Mirage III at sea level, 200 m/s: the course notes' Application 1 (§10.2) and the free response
# to a 2 m/s speed perturbation. Reference values: docs/model.md §3.1.
name: Mirage III
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  thrust_angle: 0 deg
  CL0: 0
  CL_alpha: 0.03846153846153846 /deg   # C_L = alpha/26, alpha in degrees
  CD0: 0.015
  k: 0.4                               # C_D = 0.015 + 0.4 C_L^2
  alpha_max: 26 deg                    # the notes' §10.4 A.2 limit
  engine: subsonic_jet                 # n_V = 0, n_rho = 1 ("avião a jato", low speed)
condition:
  altitude: 0 m
  speed: 200 m/s
  atmosphere: isa
perturbations:
  - {dV: 2 m/s, dH: 0 m, gamma: 0 deg}
