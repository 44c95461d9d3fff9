# Parameter changes must come in time order.
# expect: ^{FILE}:6:14: plant\.changes\[1\]\.time = 2: must be > plant\.changes\[0\]\.time \(5\)$
plant:
  changes:
    - {time: 5, mass_factor: 1.5}
    - {time: 2, mass_factor: 2.0}
