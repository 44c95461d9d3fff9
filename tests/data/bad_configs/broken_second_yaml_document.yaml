# Every document is parsed: a broken second one is an error at its line.
# expect: ^{FILE}:7:1: YAML syntax error: end of sequence flow not found
vehicle:
  mass: 0.5
---
vehicle: [
