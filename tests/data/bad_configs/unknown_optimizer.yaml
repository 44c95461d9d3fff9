# A misspelt optimiser name.
# expect: ^{FILE}:5:14: tuning\.optimizer = pos: must be one of: pso, cmaes, random, ipopt, nlopt:
# expect: \(did you mean 'pso'\?\)$
tuning:
  optimizer: pos
  gains: [{name: kp_z, lower: 1, upper: 50}]
