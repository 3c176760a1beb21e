# The Mirage III of configs/mirage-iii.yaml without its alpha_max, for the plausibility checks of a
# trim (tests/test_plausibility.cpp, tests/cli/plausibility.cmake): nothing makes a trim above
# 30 deg infeasible, so phugoid warns of one (an error under --strict).
name: Mirage III (no alpha_max)
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.03846153846153846 /deg
  CD0: 0.015
  k: 0.4
  engine: subsonic_jet
condition:
  altitude: 0 m
  speed: 200 m/s
perturbations:
  - {dV: 2 m/s}
