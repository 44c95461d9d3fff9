# initial_sigma is a fraction of the box width, in (0, 1].
# expect: ^{FILE}:7:20: tuning\.cmaes\.initial_sigma = 1\.5: must be in \(0, 1\]$
tuning:
  optimizer: cmaes
  gains: [{name: kp_z, lower: 1, upper: 50}]
  cmaes:
    initial_sigma: 1.5
