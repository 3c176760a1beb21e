# Mirage III at 12 000 m, 200 m/s: the course notes' last application ("MIRAGE; 12km, 200m/s"),
# free response to dV = 10 m/s, dH = 30 m, gamma = 0. The notes' printed coefficients contain a
# units slip (dV_hat0 = 10 instead of 0.05, errata #14) and roots from an unknown atmosphere
# (errata #15); with ISA the tool gives docs/model.md §3.4.
name: Mirage III, 12 km
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  thrust_angle: 0 deg
  CL_alpha: 0.03846153846153846 /deg
  CD0: 0.015
  k: 0.4
  alpha_max: 26 deg
  engine: subsonic_jet
condition:
  altitude: 12000 m
  speed: 200 m/s
perturbations:
  - {dV: 10 m/s, dH: 30 m, gamma: 0 deg}
