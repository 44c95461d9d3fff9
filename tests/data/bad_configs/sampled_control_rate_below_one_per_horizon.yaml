# A period as long as the run samples only at t = 0 (an open loop); at
# 1e-17 Hz the step count had no long and the continuous controller ran.
# expect: ^{FILE}:9:14: simulation\.control\.rate_hz = 1e-17: must be in \(1 / horizon, 1 / time_step\] = \(0\.5, 1000\] Hz: at a period of the horizon or longer the controller samples only at t = 0 and holds that output for the whole run$
simulation:
  horizon: 2.0
  time_step: 0.001
  control:
    mode: sampled
    rate_hz: 1e-17
