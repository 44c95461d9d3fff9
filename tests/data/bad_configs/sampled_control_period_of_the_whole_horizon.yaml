# The bound is the sampler's own: a period of exactly the horizon is one sample.
# expect: ^{FILE}:8:14: simulation\.control\.rate_hz = 0\.5: must be in \(1 / horizon, 1 / time_step\]
simulation:
  horizon: 2.0
  time_step: 0.001
  control:
    mode: sampled
    rate_hz: 0.5
