# scale: log searches the gain's log10, so its lower bound must be > 0 (the
# rule is optim::ScaleBoundRule's). Every other gain is refused at 0 by the
# positivity rule first; k_Delta may be 0 (it switches GAC's adaptation off),
# so it is the case that reaches this rule.
# expect: ^{FILE}:10:30: tuning\.gains\[0\]\.lower = 0: must be > 0 for scale: log$
controller:
  type: gac
tuning:
  gains:
    - {name: k_Delta, lower: 0, upper: 1, scale: log}
