# A zero-order hold is dynamics the continuous linearisation at hover leaves out.
# expect: ^{FILE}:12:16: tuning\.requirements\[0\]\.metric = hover\.min_damping: cannot be a requirement for this config: the controller is sampled \(simulation\.control\.mode: sampled, a zero-order hold\)
simulation:
  horizon: 1.0
  control:
    mode: sampled
    rate_hz: 100
tuning:
  gains:
    - {name: kp_z, lower: 1, upper: 10}
  requirements:
    - {metric: hover.min_damping, min: 0.3}
