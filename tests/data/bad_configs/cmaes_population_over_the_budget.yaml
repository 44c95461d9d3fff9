# The first generation alone would exceed the evaluation budget.
# expect: ^{FILE}:8:17: tuning\.cmaes\.population = 40: larger than max_evaluations = 30
tuning:
  optimizer: cmaes
  max_evaluations: 30
  gains: [{name: kp_z, lower: 1, upper: 50}]
  cmaes:
    population: 40
