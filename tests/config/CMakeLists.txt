# The config readers alone: they link quadtune::config (and what it links
# publicly), never the CLI.
quadtune_add_test(config_tests
  SOURCES config_tree_test.cc input_bounds_test.cc roac_config_test.cc gac_config_test.cc
          sweep_spec_test.cc compare_spec_test.cc controller_configs_test.cc validate_at_test.cc
  LIBS quadtune::config)
