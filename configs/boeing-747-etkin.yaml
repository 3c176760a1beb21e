# The Boeing 747 of Etkin & Reid, "Dynamics of Flight: Stability and Control" (3rd ed., 1996),
# Example 6.2 / Table 6.1: 40 000 ft, 774 ft/s (M 0.8), given by its nondimensional stability
# derivatives in stability axes. Etkin's units: g = 32.2 ft/s^2, m = W/g = 636 636/32.2 slug.
#   published (Etkin & Reid): phugoid -0.0033 +- 0.0672i, short period -0.3719 +- 0.8875i
#   computed: phugoid -0.00329056 +- 0.0672346i (omega_n 0.0673151, zeta 0.0488829, T 93.452 s),
#             short period -0.371885 +- 0.887178i; quasi-static omega_n 0.0672043, zeta 0.0628769;
#             first-order quasi-static 0.0673373, 0.0490539; Phillips 0.0575059, 0.0434732;
#             Lanchester period 106.795 s
# Etkin's printed A differs from Table 6.1's derivatives in three entries by up to 8.1e-4 relative
# (A(3,2) -1.02517e-3 from the table, -1.026e-3 printed; A(1,1) -0.0068703, -0.006868 printed): it
# came from less-rounded derivatives.
name: Boeing 747, 40 000 ft (Etkin & Reid)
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
  # Control derivatives, for phugoid step --model etkin. Elevator (per rad, Etkin & Reid's 747 at this
  # flight condition; Heffley & Jewell's condition 9 gives C_Ldelta_e 0.367, C_mdelta_e -1.45):
  Cx_delta_e: -3.818e-6
  Cz_delta_e: -0.3648
  Cm_delta_e: -1.444
  # Throttle, per unit of delta_p = dF/F_e: not published; thrust along x through the CG, so
  # Cx_delta_p = T_e/(q S) = C_D = 0.043 (T_e = D_e in level flight) and no Cz or Cm.
  Cx_delta_p: 0.043
  Cz_delta_p: 0
  Cm_delta_p: 0
condition:
  gravity: 32.2 ft/s^2
