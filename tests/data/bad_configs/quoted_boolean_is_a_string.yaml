# A quoted 'true' is the string true, not a boolean.
# expect: ^{FILE}:4:20: scenarios\.include_nominal = true: quoted, so a string, not true or false \(write it without the quotes\)$
scenarios:
  include_nominal: 'true'
