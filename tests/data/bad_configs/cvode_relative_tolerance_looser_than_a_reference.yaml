# The SUNDIALS guide's advice: no looser than 1e-3.
# expect: ^{FILE}:6:25: simulation\.cvode\.relative_tolerance = 0\.1: must be in \[1e-14, 0\.001\]: looser is no reference solution
simulation:
  integrator: cvode
  cvode:
    relative_tolerance: 0.1
