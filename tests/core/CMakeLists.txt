quadtune_add_test(core_tests
  SOURCES so3_test.cc rotors_test.cc plant_test.cc simulator_test.cc settling_test.cc cost_test.cc linearize_test.cc
  LIBS quadtune::core)
quadtune_add_test(gac_tests
  SOURCES gac_test.cc gac_bound_test.cc gac_simulation_test.cc
  LIBS quadtune::cli)
quadtune_add_test(roac_tests
  SOURCES roac_test.cc roac_scenarios_test.cc roac_projection_test.cc roac_altitude_modes_test.cc
  LIBS quadtune::cli)
quadtune_add_test(lanes_tests
  SOURCES lanes_test.cc
  LIBS quadtune::cli)
# metrics.json is a property of the run, whatever simulation.record_every is.
quadtune_add_test(metrics_record_tests
  SOURCES metrics_record_test.cc
  LIBS quadtune::cli)
# The worked example of docs/extending.md: the PD-on-SO(3) controller.
quadtune_add_test(pd_so3_tests
  SOURCES pd_so3_test.cc
  LIBS quadtune::problems)
