# quadtune::problems: scenarios + controllers + gain layouts + bounds +
# constraints, as things an optimiser can minimise.
add_library(quadtune_problems
  controller_metrics.cc cost_evaluator.cc gac_gains.cc gain_tolerance.cc gains.cc pd_so3.cc roac_gains.cc
  run_metrics.cc simulate_gac.cc simulate_roac.cc simulate_scenario.cc step_statistics.cc
  requirement.cc tuning_problem.cc
)
add_library(quadtune::problems ALIAS quadtune_problems)
# Includes name the project first ("quadtune/problems/...h"), here (the link
# folder of the top-level CMakeLists.txt) and once installed
# (P/include/quadtune/problems/...h; cmake/quadtunePackage.cmake).
target_include_directories(quadtune_problems PUBLIC
  $<BUILD_INTERFACE:${QUADTUNE_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(quadtune_problems PROPERTIES EXPORT_NAME problems)
target_link_libraries(quadtune_problems PUBLIC quadtune::core quadtune::optim)
