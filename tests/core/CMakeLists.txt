# Core suites link quadtune::core only. Those that build their scenario
# from a shipped config (configs/*.yaml) link quadtune::config; those that
# measure with the CLI's controller metrics (cli/io/controller_metrics.h) or
# run a command link quadtune::cli, until those metrics move out of cli/.
quadtune_add_test(core_tests
  SOURCES check_test.cc so3_test.cc rotors_test.cc plant_test.cc simulator_test.cc settling_test.cc cost_test.cc linearize_test.cc
  LIBS quadtune::core)
quadtune_add_test(gac_tests
  SOURCES gac_test.cc gac_bound_test.cc
  LIBS quadtune::core)
quadtune_add_test(roac_tests
  SOURCES roac_test.cc
  LIBS quadtune::core)
# Closed-loop runs on the shipped configs (configs/roac_setpoint.yaml, ...).
quadtune_add_test(roac_config_tests
  SOURCES roac_projection_test.cc roac_altitude_modes_test.cc
  LIBS quadtune::config)
quadtune_add_test(lanes_tests
  SOURCES lanes_test.cc
  LIBS quadtune::config)
# Need cli/io/controller_metrics.h (RoacMetrics, GacMetrics).
quadtune_add_test(gac_simulation_tests
  SOURCES gac_simulation_test.cc
  LIBS quadtune::cli)
quadtune_add_test(roac_scenarios_tests
  SOURCES roac_scenarios_test.cc
  LIBS quadtune::cli)
# metrics.json is a property of the run, whatever simulation.record_every is
# (runs the simulate command).
quadtune_add_test(metrics_record_tests
  SOURCES metrics_record_test.cc
  LIBS quadtune::cli)
# The worked example of docs/extending.md: the PD-on-SO(3) controller.
quadtune_add_test(pd_so3_tests
  SOURCES pd_so3_test.cc
  LIBS quadtune::problems)
