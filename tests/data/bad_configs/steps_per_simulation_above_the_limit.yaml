# A time step of a nanosecond over 100 s: 1e11 steps, hours of work for one
# simulation. The message names the limit and how to raise it.
# expect: ^{FILE}:6:12: simulation\.horizon = 100: gives 100000000000 steps \(horizon / time_step = 1e-09\), more than the limit limits\.max_steps_per_simulation = 10000000 \(raise it in the config's limits: section, or with --set limits\.max_steps_per_simulation=N
simulation:
  time_step: 1.0e-9
  horizon: 100
