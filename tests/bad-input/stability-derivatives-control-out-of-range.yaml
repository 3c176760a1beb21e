# A control derivative far out of range: -1444 /deg is -82 737 per rad (meant -1.444 per rad).
name: bad input
stability_derivatives:
  mass: 19771.304347826084 slug
  wing_area: 5500 ft^2
  chord: 27.31 ft
  pitch_inertia: 0.331e8 slug ft^2
  speed: 774 ft/s
  density: 0.0005909 slug/ft^3
  theta0: 0 deg
  Cx_u: -0.1080
  Cx_alpha: 0.2193
  Cz_u: -0.1060
  Cz_alpha: -4.920
  Cz_q: -5.921
  Cz_alpha_dot: 5.896
  Cm_u: 0.1043
  Cm_alpha: -1.023
  Cm_q: -23.92
  Cm_alpha_dot: -6.314
  Cx_delta_e: -3.818e-6
  Cz_delta_e: -0.3648
  Cm_delta_e: -1444 /deg
  Cx_delta_p: 0.043
  Cz_delta_p: 0
  Cm_delta_p: 0
condition:
  gravity: 32.2 ft/s^2
