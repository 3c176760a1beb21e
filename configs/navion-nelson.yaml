# The North American Navion of Nelson, "Flight Stability and Automatic Control" (2nd ed., 1998),
# Example 4.2 / Appendix B: sea level, 176 ft/s, 2750 lb, with Nelson's simplifications: constant
# density, thrust independent of speed (rocket law), no C_Lq or C_Lalpha_dot. Nelson uses C_L = 0.41
# although W/(qS) = 0.40599 at 176 ft/s: the equilibrium that has C_L = 0.41 is one whose thrust
# points 4.590986 deg below the path (thrust_angle), which this file uses so that the roots are his.
#   published (Nelson): phugoid -0.017 +- 0.213i, short period -2.51 +- 2.59i
#   computed:           phugoid -0.0170999 +- 0.212881i, short period -2.50847 +- 2.59149i
# Polar through C_D = 0.05 and C_Dalpha = 0.33 at C_L = 0.41 with C_Lalpha = 4.44:
# k = 0.33/(2 0.41 4.44), C_D0 = 0.05 - k 0.41^2.
name: Navion (Nelson's simplifications)
aircraft:
  mass: 2750 lb
  wing_area: 184 ft^2
  chord: 5.7 ft
  pitch_inertia: 3000 slug ft^2
  thrust_angle: -4.590986 deg
  CL0: 0.41
  CL_alpha: 4.44 /rad
  CD0: 0.0347635135
  k: 0.0906394199
  engine: rocket
  Cm_alpha: -0.683 /rad
  Cm_alpha_dot: -4.36
  Cm_q: -9.96
  CL_delta: 0.355 /rad
  Cm_delta: -0.923 /rad
condition:
  altitude: 0 m
  speed: 176 ft/s
  atmosphere: constant_density
perturbations:
  - {dV: 2 ft/s}
