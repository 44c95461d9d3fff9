# The CVODE section is checked even when rk4 integrates (CvodeOptions::Validate's rule).
# expect: ^{FILE}:6:25: simulation\.cvode\.relative_tolerance = 0: must be > 0$
simulation:
  integrator: rk4
  cvode:
    relative_tolerance: 0
