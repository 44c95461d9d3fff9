# A quoted scalar is a string in YAML, as !!str makes it: "0.5" is no number.
# expect: ^{FILE}:4:9: vehicle\.mass = 0\.5: quoted, so a string, not a number \(write it without the quotes\)$
vehicle:
  mass: "0.5"
