# A requirement bounds a number the run reports; a near miss gets a did-you-mean.
# expect: ^{FILE}:7:16: tuning\.requirements\[0\]\.metric = overshot_pct\.z: 'overshot_pct\.z' is not a metric of this run \(did you mean 'overshoot_pct\.z'\?\); a requirement bounds a number metrics\.json holds
tuning:
  gains:
    - {name: kp_z, lower: 1, upper: 10}
  requirements:
    - {metric: overshot_pct.z, max: 5}
