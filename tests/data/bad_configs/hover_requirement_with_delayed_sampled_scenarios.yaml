# The scenario set's variants carry a delay of their own (the nominal has none).
# expect: ^{FILE}:11:16: tuning\.requirements\[0\]\.metric = hover\.min_damping: cannot be a requirement for this config: the sampled scenarios read states delayed by scenarios\.noise\.delay_steps = 5 steps
scenarios:
  samples: 2
  noise:
    delay_steps: 5
tuning:
  gains:
    - {name: kp_z, lower: 1, upper: 10}
  requirements:
    - {metric: hover.min_damping, min: 0.3}
