# The Mirage III of the course notes (Application 1), aircraft only: combine it with a flight
# condition file, e.g.
#   phugoid analyze configs/mirage-iii-aircraft.yaml configs/sea-level-200mps.yaml
name: Mirage III
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  thrust_angle: 0 deg
  CL0: 0
  CL_alpha: 0.03846153846153846 /deg   # C_L = alpha/26, alpha in degrees
  CD0: 0.015
  k: 0.4
  alpha_max: 26 deg
  engine: subsonic_jet
