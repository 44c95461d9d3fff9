# CVODE would ask a state near 0 for an error no double arithmetic attains:
# every run ended in a convergence failure, reported as a divergence.
# expect: ^{FILE}:8:25: simulation\.cvode\.absolute_tolerance = 1e-300: must be in \[1e-16, 0\.001\]: the error allowed on a state near 0
simulation:
  horizon: 1.0
  integrator: cvode
  cvode:
    absolute_tolerance: 1e-300
