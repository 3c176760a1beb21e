# The aircraft must be a mapping.
name: bad input
aircraft: Mirage III
condition:
  altitude: 0 m
  speed: 200 m/s
