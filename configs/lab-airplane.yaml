# A light coursework airplane (piston engine) at 3000 ft and 120 kt, with a simulate: section that
# makes a synthetic flight-test record of it (phugoid simulate-flight-test): the nonlinear free
# phugoid, 5 m/s of speed amplitude, 200 s at 10 Hz, with white sensor noise and a light AR(1)
# coloured noise. Its linear CG phugoid: wn 0.226326 rad/s, zeta 0.0594924, T 27.811 s.
name: lab airplane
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
simulate:
  model: nonlinear
  amplitude: 5 m/s
  duration: 200 s
  sample_interval: 0.1 s
  seed: 1
  noise:
    white: {speed: 0.2 m/s, altitude: 2 m, pitch: 0.05 deg}
    coloured: {speed: 0.1 m/s, altitude: 1 m, pitch: 0.02 deg, time_constant: 5 s}
  units: {speed: kt, altitude: ft, pitch: deg, alpha: deg, elevator: deg}
