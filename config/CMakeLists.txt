# quadtune::config: every config reader. YAML text plus `extends:` plus
# `--set` overrides become typed specs (RunConfig and what it holds,
# SweepSpec, CompareSpec), with errors located at file, line, column and key.
# config_tree.h is implemented by job: config_bytes.cc (a file's bytes,
# UTF-8), config_yaml.cc (YAML text to values: tags, aliases, one document),
# config_load.cc (the extends: chain), config_overrides.cc (--set),
# config_value.cc (the value tree, merging), closest_match.cc (did you mean),
# config_map.cc (the typed view) and resolved_tree.cc (config.resolved.yaml).
# Their shared helpers are declared in internal/ (namespace detail), which is
# not installed.
add_library(quadtune_config
  baseline_config.cc closest_match.cc compare_spec.cc config_bytes.cc config_load.cc config_map.cc
  config_overrides.cc config_value.cc config_yaml.cc controller_configs.cc cost_config.cc
  cost_references.cc gac_config.cc pd_config.cc resolved_tree.cc roac_config.cc run_config.cc
  sweep_spec.cc tuning_config.cc
)
add_library(quadtune::config ALIAS quadtune_config)
# Includes name the project first ("quadtune/config/...h"), here (the link
# folder of the top-level CMakeLists.txt) and once installed
# (P/include/quadtune/config/...h; cmake/quadtunePackage.cmake).
target_include_directories(quadtune_config PUBLIC
  $<BUILD_INTERFACE:${QUADTUNE_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(quadtune_config PROPERTIES EXPORT_NAME config)
# yaml-cpp is PRIVATE: only config_yaml.cc, config_map.cc, resolved_tree.cc
# and internal/resolved_tree.h include it, and no installed header names a
# YAML type, so consumers build without its headers.
target_link_libraries(quadtune_config PUBLIC quadtune::problems PRIVATE yaml-cpp)
