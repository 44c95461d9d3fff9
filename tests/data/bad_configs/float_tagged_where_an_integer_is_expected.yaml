# !!float 10 is a float, though its text reads as an integer.
# expect: ^{FILE}:4:17: simulation\.record_every = 10: tagged !!float: a float, not an integer$
simulation:
  record_every: !!float 10
