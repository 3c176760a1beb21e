# The Airbus of the course notes ("Aplicacao: Airbus"), as an airplane rather than a matrix: 9000 m,
# 200 m/s, 120 000 kg, C_D = 0.0175 + 0.06 C_L^2, C_L = alpha/11.5 (alpha in degrees), with the
# notes' pitch data (chord l = 6.61 m, I_y = 9.72e6 kg m^2, C_malpha, C_mq, C_malpha_dot, C_Lq,
# C_Lalpha_dot, C_Ldelta, C_mdelta, C_m0). The notes give no wing area: 260 m^2 is assumed, the
# A300's reference area. The notes' own A matrix (configs/airbus-linear.yaml) is not that of this
# polar (its U_V needs E' = 16.7, above the polar's maximum), so the CG rows here differ from it.
# Their C_Lq = -0.7 and C_Lalpha_dot = -3 have unusual signs; they are used as given. The notes'
# C_Lalpha = 4.982 /rad is their alpha/11.5 deg rounded. Model: the full-model section of docs/model.md.
#   published (the notes' worked example, CG model from their A matrix): s^3 + 0.58871e-2 s^2
#             + 0.59606e-2 s + 0.69543e-5 (printed e-6, a misprint); s1 -1.1678e-3, a -2.35963e-3,
#             b 7.71328e-2 (7.71329e-2 rounded), T = 2 pi/b = 81.459 s; configs/airbus-linear.yaml
#             reproduces them
#   computed, this file (CG model): A1 6.35601e-3, A2 5.95955e-3, A3 7.50829e-6; s1 -1.26124e-3,
#             a -2.54738e-3, b 0.0771144, T 81.4787 s, zeta 0.0330158
#   computed, this file (full model): phugoid omega_n 0.0735113 rad/s, zeta 0.0238187, T 85.4966 s
#             (MIL-F-8785C Level 2); short period 1.50832 rad/s, zeta 0.350261; height root -1.26122e-3
name: Airbus (notes, with pitch data)
aircraft:
  mass: 120000 kg
  wing_area: 260 m^2
  chord: 6.61 m
  pitch_inertia: 9.72e6 kg m^2
  thrust_angle: 0 deg
  CL0: 0
  CL_alpha: 0.08695652173913043 /deg   # C_L = alpha/11.5, alpha in degrees
  CD0: 0.0175
  k: 0.06
  engine: subsonic_jet
  Cm0: -0.025
  Cm_alpha: -1.246 /rad
  Cm_q: -15
  Cm_alpha_dot: -5
  CL_q: -0.7
  CL_alpha_dot: -3
  CL_delta: 0.435 /rad
  Cm_delta: -1.46 /rad
condition:
  altitude: 9000 m
  speed: 200 m/s
perturbations:
  - {dV_hat: 0.01, dH: 0 m, gamma: 0 deg}
