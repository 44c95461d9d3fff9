# A swarm of a million particles (a typo for 1000?).
# expect: ^{FILE}:6:17: tuning\.pso\.swarm_size = 1000000: more than the limit limits\.max_swarm_size = 10000 \(raise it in the config's limits: section
tuning:
  gains: [{name: kp_z, lower: 1, upper: 50}]
  pso:
    swarm_size: 1000000
