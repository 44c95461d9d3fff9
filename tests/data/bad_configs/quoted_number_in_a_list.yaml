# Each element of a list of numbers is a number: a quoted one is a string.
# expect: ^{FILE}:4:21: initial\.euler_deg\[1\] = 5: quoted, so a string, not a number \(write it without the quotes\)$
initial:
  euler_deg: [10.0, '5', 0.0]
