# A YAML tag is a type the file asks for: !!str 0.5 is a string.
# expect: ^{FILE}:4:9: vehicle\.mass = 0\.5: tagged !!str: a string, not a number$
vehicle:
  mass: !!str 0.5
