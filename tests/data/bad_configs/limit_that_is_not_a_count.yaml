# A limit is a whole number of at least one.
# expect: ^{FILE}:4:29: limits\.max_steps_per_simulation = 0: must be >= 1$
limits:
  max_steps_per_simulation: 0
