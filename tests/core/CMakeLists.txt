# Core suites link quadtune::core only. Closed-loop runs built from the
# shipped configs are tests/config (config_runs_tests).
quadtune_add_test(core_tests
  SOURCES check_test.cc so3_test.cc rotors_test.cc aerodynamics_test.cc plant_test.cc simulator_test.cc settling_test.cc cost_test.cc linearize_test.cc
          math_kernels_test.cc signal_table_test.cc
  LIBS quadtune::core)
quadtune_add_test(gac_tests
  SOURCES gac_test.cc gac_bound_test.cc gac_closed_loop_test.cc
  LIBS quadtune::core)
quadtune_add_test(roac_tests
  SOURCES roac_test.cc roac_projection_test.cc
  LIBS quadtune::core)
# The worked example of docs/extending.md: the PD-on-SO(3) controller (its
# spec is tests/problems/pd_so3_spec_test.cc).
quadtune_add_test(pd_so3_tests
  SOURCES pd_so3_test.cc
  LIBS quadtune::core)
