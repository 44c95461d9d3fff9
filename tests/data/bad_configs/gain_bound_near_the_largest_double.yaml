# An optimiser moves by up to the interval's width: from 1e308 that is inf
# (tune used to fail with kp_z = -nan and no location).
# expect: ^{FILE}:7:39: tuning\.gains\[0\]\.upper = 1e308: \[lower, upper\] is no search interval: the interval widened by its width on either side must stay finite
# expect: \(a gain spanning that many decades is searched with scale: log\)$
tuning:
  gains:
    - {name: kp_z, lower: 0.1, upper: 1e308}
