# A wall-clock time is no result of the config and the seed: the same seed
# would tune differently, and an early divergence is the fastest run of all.
# expect: ^{FILE}:9:16: tuning\.requirements\[0\]\.metric = wall_time_s: cannot be a requirement: the run's wall-clock time is not a result of the config and the seed
# expect: a requirement bounds what a run determines$
tuning:
  gains:
    - {name: kp_z, lower: 1, upper: 10}
  requirements:
    - {metric: wall_time_s, max: 0.01}
