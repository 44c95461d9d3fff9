# Every step of 2e6 recorded: 2e6 trajectory rows, gigabytes of CSV.
# expect: ^{FILE}:6:17: simulation\.record_every = 1: records 2000000 trajectory rows \(steps / record_every\), more than the limit limits\.max_recorded_rows = 1000000 \(raise it
simulation:
  time_step: 0.0005
  horizon: 1000
  record_every: 1
