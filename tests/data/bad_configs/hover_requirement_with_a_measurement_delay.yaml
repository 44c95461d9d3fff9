# The linearisation at hover has no delay line: with 100 steps of delay it
# calls gains stable that diverge in the run (tests/config/numeric_ranges_test.cc).
# expect: ^{FILE}:10:16: tuning\.requirements\[0\]\.metric = hover\.unstable_modes: cannot be a requirement for this config: the controller reads states delayed by measurement\.delay_steps = 100 steps, a delay the linearisation at hover leaves out; gains it calls stable may diverge in the run\. Bound what the run shows instead: settling_time_s\.\*
measurement:
  delay_steps: 100
tuning:
  gains:
    - {name: kp_z, lower: 1, upper: 10}
  requirements:
    - {metric: hover.unstable_modes, max: 0}
