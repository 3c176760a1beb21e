# The North American Navion of Nelson, "Flight Stability and Automatic Control" (2nd ed., 1998),
# Example 4.2 / Appendix B, as it flies: sea level, 176 ft/s, 2750 lb, ISA density gradient, a
# piston engine (n_V = -1, n_rho = 1), thrust along the path, C_L0 set so that lift equals weight,
# Nelson's C_Lq = 3.8. (configs/navion-nelson.yaml has Nelson's simplified model and roots.)
#   computed: phugoid -0.0274685 +- 0.214155i (omega_n 0.215909 rad/s, zeta 0.127222),
#             short period -2.49604 +- 2.55647i, height root -9.33684e-4 1/s;
#             quasi-static omega_n 0.216103, zeta 0.132910; CG model omega_n 0.260224;
#             Phillips omega_n 0.212029, zeta 0.0768090
name: Navion
aircraft:
  mass: 2750 lb
  wing_area: 184 ft^2
  chord: 5.7 ft
  pitch_inertia: 3000 slug ft^2
  thrust_angle: 0 deg
  CL0: 0.405985012
  CL_alpha: 4.44 /rad
  CD0: 0.0347635135
  k: 0.0906394199
  engine: piston
  Cm_alpha: -0.683 /rad
  Cm_alpha_dot: -4.36
  Cm_q: -9.96
  CL_q: 3.8
  CL_delta: 0.355 /rad
  Cm_delta: -0.923 /rad
condition:
  altitude: 0 m
  speed: 176 ft/s
perturbations:
  - {dV: 2 ft/s}
