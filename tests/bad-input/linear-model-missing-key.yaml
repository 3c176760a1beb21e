# A linear model without Gamma_H.
name: bad input
linear_model:
  speed: 200 m/s
  U_V: -5.88707e-3
  U_H: 0
  U_gamma: -4.90333e-2
  Gamma_V: 9.74698e-2
