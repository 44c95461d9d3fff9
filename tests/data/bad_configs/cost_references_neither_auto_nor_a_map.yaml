# references is `auto` or a map of numbers; a near miss names both forms.
# expect: ^{FILE}:4:15: cost\.references = automatic: must be auto \(each term divided by its value at the initial gains\) or a map \{sivcl, sst, slrs\} of numbers > 0$
cost:
  references: automatic
