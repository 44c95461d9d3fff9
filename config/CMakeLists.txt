# quadtune::config: every config reader. YAML text plus `extends:` plus
# `--set` overrides become typed specs (RunConfig and what it holds), with
# errors located at file, line, column and key.
add_library(quadtune_config
  config_tree.cc
  cost_config.cc
  gac_config.cc
  pd_config.cc
  roac_config.cc
  run_config.cc
  tuning_config.cc
)
add_library(quadtune::config ALIAS quadtune_config)
target_include_directories(quadtune_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(quadtune_config PUBLIC quadtune::problems yaml-cpp)
