# CMA-ES selects mu = lambda / 2 points: a population of 1 selects none.
# expect: ^{FILE}:7:17: tuning\.cmaes\.population = 1: must be 0 \(default\) or >= 2$
tuning:
  optimizer: cmaes
  gains: [{name: kp_z, lower: 1, upper: 50}]
  cmaes:
    population: 1
