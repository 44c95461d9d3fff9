# An NLopt algorithm that does not exist (or needs derivatives).
# expect: ^{FILE}:4:14: tuning\.optimizer = nlopt:LD_MMA: must be one of: pso, cmaes, random, ipopt, nlopt:
tuning:
  optimizer: nlopt:LD_MMA
  gains: [{name: kp_z, lower: 1, upper: 50}]
