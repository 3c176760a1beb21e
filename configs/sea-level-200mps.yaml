# A flight condition (trim) file: level flight at sea level, ISA, 200 m/s, the condition of the
# notes' Application 1, with its 2 m/s speed perturbation. Use it after an aircraft file.
condition:
  altitude: 0 m
  speed: 200 m/s
  atmosphere: isa
perturbations:
  - {dV: 2 m/s}
