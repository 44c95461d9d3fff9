# A normal distribution's standard deviation must be >= 0 (Distribution::Validate).
# expect: ^{FILE}:6:13: scenarios\.inertia_factor\.normal = \(a list\): standard deviation must be >= 0$
scenarios:
  samples: 2
  inertia_factor:
    normal: [1, -0.1]
