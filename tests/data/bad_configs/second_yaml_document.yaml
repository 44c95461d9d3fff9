# A second document used to be dropped without a word, however wrong.
# expect: ^{FILE}:6:1: config: a second YAML document \(after '---'\); a config text holds one document
vehicle:
  mass: 0.5
---
vehicle:
  mass: -1
