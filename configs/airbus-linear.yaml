# Airbus at 9000 m, 200 m/s, given directly by its A matrix: the course notes' "Aplicação: Airbus"
# (§10.3). Gamma_H is the corrected value (g/V_e) rho_H(9000 m) = -5.90646e-6 that the printed roots
# belong to; the notes' matrix prints -5.190645e-6 (errata #10). The three initial conditions are the
# notes' cases (a), (b) and (c). Reference values: docs/model.md §3.3.
#   published (the notes): A1 0.58871e-2, A2 0.59606e-2, A3 0.69543e-5 (printed e-6, a misprint);
#             s1 -1.1678e-3, a -2.35963e-3, b 7.71328e-2
#   computed, this file: A1 5.88707e-3, A2 5.96056e-3, A3 6.95435e-6; s1 -1.16781e-3, a -2.35963e-3,
#             b 7.71329e-2 (the notes cut the last digit), T 81.4592 s
name: Airbus (linear model)
linear_model:
  speed: 200 m/s
  U_V: -5.88707e-3        # 1/s
  U_H: 0                  # 1/(m s)
  U_gamma: -4.90333e-2    # 1/s, -g/V_e
  Gamma_V: 9.74698e-2     # 1/s
  Gamma_H: -5.90646e-6    # 1/(m s)
perturbations:
  - {dV_hat: 0.01, dH: 0 m, gamma: 0 rad}          # (a) dV = 2 m/s
  - {dV_hat: 0, dH: 100 m, gamma: 0 rad}           # (b)
  - {dV_hat: 0.01, dH: 10 m, gamma: 0.01745 rad}   # (c) gamma = 1 deg as the notes round it
