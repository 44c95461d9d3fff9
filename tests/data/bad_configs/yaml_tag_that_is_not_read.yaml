# A tag no reader honours would be silently ignored: refused where written.
# expect: ^{FILE}:4:9: vehicle\.mass = 0\.5: the YAML tag !metres is not read
vehicle:
  mass: !metres 0.5
