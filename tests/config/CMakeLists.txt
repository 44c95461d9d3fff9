# The config readers alone: they link quadtune::config (and what it links
# publicly), never the CLI.
quadtune_add_test(config_tests
  SOURCES config_tree_test.cc input_bounds_test.cc roac_config_test.cc gac_config_test.cc
          sweep_spec_test.cc compare_spec_test.cc controller_configs_test.cc validate_at_test.cc
  LIBS quadtune::config)
# The shipped configs (configs/*.yaml), read and run: the thesis cases in
# closed loop, SIMD lanes against the scalar path on them, and the
# controller metrics of their runs (problems/controller_metrics.h). A config
# becomes a scenario only through quadtune::config, so these link it (and,
# through it, problems and core), never the CLI.
quadtune_add_test(config_runs_tests
  SOURCES gac_simulation_test.cc roac_scenarios_test.cc roac_altitude_modes_test.cc lanes_test.cc
          cost_references_test.cc error_integrals_test.cc
  LIBS quadtune::config)
