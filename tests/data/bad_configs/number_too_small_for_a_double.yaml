# Every finite double reads as itself, subnormals included (5e-324 is one);
# a nonzero text below them all would silently read as 0.
# expect: ^{FILE}:5:25: initial\.position\[2\] = 1e-400: is nonzero but below the smallest double \(4\.9e-324\), so it would read as 0
initial:
  position: [5e-324, 0, 1e-400]
