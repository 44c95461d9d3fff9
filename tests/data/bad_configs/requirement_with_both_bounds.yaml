# Each requirement is one inequality: min or max, not both.
# expect: ^{FILE}:7:50: tuning\.requirements\[0\]\.max = 0\.9: give exactly one of min and max$
tuning:
  gains:
    - {name: kp_z, lower: 1, upper: 10}
  requirements:
    - {metric: hover.min_damping, min: 0.3, max: 0.9}
