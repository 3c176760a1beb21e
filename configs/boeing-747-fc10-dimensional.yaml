# The Boeing 747 at 40 000 ft, M 0.9 (flight condition 10 of Heffley & Jewell, "Aircraft Handling
# Qualities Data", NASA CR-2144 (1972)), as the report prints its dimensional derivatives (Table IX-4,
# body axes, per unit mass and pitch inertia; M_u includes thrust). CR-2144 Table IX-5 publishes
# phugoid omega_n 0.0311, zeta 0.304; short period 1.35, 0.351. Computed here: phugoid 0.0310378,
# 0.303762; short period 1.34579, 0.350960; n/alpha 10.0696 g/rad, CAP 0.179865.
name: Boeing 747 FC10 (CR-2144), 40 000 ft, M 0.9
dimensional_derivatives:
  axes: body
  speed: 871 ft/s
  alpha0: 2.4 deg          # theta0 defaults to alpha0 (level flight)
  X_u: -0.0200 1/s
  X_w: 0.0159 1/s
  Z_u: -0.0424 1/s
  Z_w: -0.401 1/s
  Z_wdot: 0.00614
  Z_q: -6.71 ft/rad
  M_u: -0.623e-4 1/(ft s)
  M_w: -0.00190 1/(ft s)
  M_wdot: -0.000160 1/ft
  M_q: -0.401 1/s
  X_de: 0.781 ft/s^2
  Z_de: -18.6 ft/s^2
  M_de: -1.22 1/s^2
condition:
  gravity: 32.174 ft/s^2
