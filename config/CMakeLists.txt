# quadtune::config: every config reader. YAML text plus `extends:` plus
# `--set` overrides become typed specs (RunConfig and what it holds,
# SweepSpec, CompareSpec), with errors located at file, line, column and key.
add_library(quadtune_config
  baseline_config.cc compare_spec.cc config_tree.cc controller_configs.cc cost_config.cc cost_references.cc
  gac_config.cc pd_config.cc roac_config.cc run_config.cc sweep_spec.cc tuning_config.cc
)
add_library(quadtune::config ALIAS quadtune_config)
# Includes name the project first ("quadtune/config/...h"), here (the link
# folder of the top-level CMakeLists.txt) and once installed
# (P/include/quadtune/config/...h; cmake/quadtunePackage.cmake).
target_include_directories(quadtune_config PUBLIC
  $<BUILD_INTERFACE:${QUADTUNE_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(quadtune_config PROPERTIES EXPORT_NAME config)
# yaml-cpp is PRIVATE: only config_tree.cc includes it, and no header here
# names a YAML type, so consumers build without its headers.
target_link_libraries(quadtune_config PUBLIC quadtune::problems PRIVATE yaml-cpp)
