# The initial step is a fraction of each bound's width (NloptOptions::Validate).
# expect: ^{FILE}:7:28: tuning\.nlopt\.initial_step_fraction = 2: must be in \[0, 1\]$
tuning:
  optimizer: nlopt:LN_SBPLX
  gains: [{name: kp_z, lower: 1, upper: 50}]
  nlopt:
    initial_step_fraction: 2
