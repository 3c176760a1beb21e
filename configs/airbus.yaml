# The Airbus of the course notes ("Aplicacao: Airbus"), as an airplane rather than a matrix: 9000 m,
# 200 m/s, 120 000 kg, C_D = 0.0175 + 0.06 C_L^2, C_L = alpha/11.5 (alpha in degrees), with the
# notes' pitch data (chord l = 6.61 m, I_y = 9.72e6 kg m^2, C_malpha, C_mq, C_malpha_dot, C_Lq,
# C_Lalpha_dot, C_Ldelta, C_mdelta, C_m0). The notes give no wing area: 260 m^2 is assumed, the
# A300's reference area. The notes' own A matrix (configs/airbus-linear.yaml) is not that of this
# polar (its U_V needs E' = 16.7, above the polar's maximum), so the CG rows here differ from it.
# Their C_Lq = -0.7 and C_Lalpha_dot = -3 have unusual signs; they are used as given. The notes'
# C_Lalpha = 4.982 /rad is their alpha/11.5 deg rounded. Model: the full-model section of docs/model.md.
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
