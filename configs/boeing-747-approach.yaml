# The Boeing 747 in power approach, flight condition 2 of Heffley & Jewell, "Aircraft Handling
# Qualities Data", NASA CR-2144 (1972), Tables IX-2/IX-3: sea level, 165 kt (M 0.249), 564 032 lb,
# flaps 30, gear down. The polar passes through C_L 1.11, C_D 0.102, C_Dalpha 0.66 with C_Lalpha
# 5.70; C_L0 puts alpha_e at 5.7 deg, and the thrust line 4.228994 deg below the path makes C_L =
# 1.11 at trim with W/(qS) = 1.112619. Here as it flies (ISA gradient, subsonic jet law).
#   published (CR-2144 Table IX-5, from Table IX-4's derivatives): phugoid omega_n 0.127, zeta 0.0228;
#             short period 0.910, 0.629
#   computed, this file:    phugoid omega_n 0.139637 rad/s, zeta 0.0124211 (MIL-F-8785C Level 2;
#             the CG model says Level 1); short period 0.909418, 0.629786; height root -8.31785e-4
#   computed with CR-2144's assumptions (--set condition.atmosphere=constant_density
#             --set aircraft.engine=rocket): phugoid 0.137465, 0.0164906; short period 0.909057, 0.629908
#   and with Cm_M = -0.0304 (the M_u of Table IX-4): 0.126764, 0.0228993; 0.909815, 0.628684,
#             which is Table IX-5. Table IX-2's Cm_M = 0.27 and Table IX-4's M_u disagree.
# Elevator: C_Ldelta_e = 0.338 and C_mdelta_e = -1.34 per rad, CR-2144's condition 2 as summarized in
# Caughey's course notes "Introduction to Aircraft Stability and Control" (Cornell), Table 5.3,
# beside this file's C_Lalpha, C_malpha, C_mq and C_malpha_dot (5.70, -1.26, -20.8, -3.2). Without
# a published Cm0 the moment at alpha = 0 is taken as zero, so the trim elevator is
# -(C_malpha alpha_e)/C_mdelta_e = -5.36 deg (trailing edge up), and `phugoid step --model full
# --delevator` steps it.
name: Boeing 747, power approach (NASA CR-2144 FC2)
aircraft:
  mass: 564032 lb
  wing_area: 5500 ft^2
  chord: 27.31 ft
  pitch_inertia: 32.3e6 slug ft^2
  thrust_angle: -4.228993851 deg
  CL0: 0.542942526
  CL_alpha: 5.70 /rad
  CD0: 0.0377368421
  k: 0.0521574206
  engine: subsonic_jet
  Cm_alpha: -1.26 /rad
  Cm_alpha_dot: -3.2
  Cm_q: -20.8
  CL_q: 5.4
  CL_alpha_dot: -6.7
  CL_M: -0.81
  Cm_M: 0.27
  CD_M: 0
  CL_delta: 0.338 /rad
  Cm_delta: -1.34 /rad
condition:
  altitude: 0 m
  speed: 165 kt
perturbations:
  - {dV: 5 kt}
