# With references: auto, J at the start is the sum of the weights: at the
# cap on a finished run's cost (1e6) every candidate costs the cap.
# expect: ^{FILE}:7:10: cost\.weights\.sst = 1e308: with references: auto, J at the initial gains is sivcl \+ sst \+ slrs = 1e\+308, not below the cap on a finished run's cost \(1000000\): every candidate would cost the cap
cost:
  references: auto
  weights:
    sst: 1e308
