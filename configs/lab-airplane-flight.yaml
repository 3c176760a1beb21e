# A flight test of the lab airplane (configs/lab-airplane.yaml): the synthetic record
# lab-airplane-run1.csv, written by
#   phugoid simulate-flight-test configs/lab-airplane.yaml --output configs/lab-airplane-run1.csv
# (the nonlinear free phugoid with white and coloured sensor noise), identified by
#   phugoid identify configs/lab-airplane-flight.yaml
# The airplane and its condition add the predictions beside the measurement.
name: lab airplane, synthetic flight test
aircraft:
  mass: 2000 kg
  wing_area: 19.39 m^2
  CL0: 0.25
  CL_alpha: 5.0 /rad
  CD0: 0.015
  k: 0.055
  alpha_max: 15 deg
  engine: piston
condition:
  altitude: 3000 ft
  speed: 120 kt
flight_test:
  file: lab-airplane-run1.csv
  columns: {time: time_s, speed: speed_kt, altitude: altitude_ft, pitch: pitch_deg, alpha: alpha_deg, elevator: elevator_deg}
  units: {time: s, speed: kt, altitude: ft, pitch: deg, alpha: deg, elevator: deg}
  window: [0 s, 200 s]
  channels: [speed, altitude, pitch]
  drift: linear
