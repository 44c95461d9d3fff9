# quadtune::problems: scenarios + controllers + gain layouts + bounds +
# constraints, as things an optimiser can minimise.
add_library(quadtune_problems
  controller_metrics.cc cost_evaluator.cc gac_gains.cc gains.cc pd_so3.cc roac_gains.cc
  run_metrics.cc simulate_gac.cc simulate_roac.cc simulate_scenario.cc step_statistics.cc
  tuning_problem.cc
)
add_library(quadtune::problems ALIAS quadtune_problems)
target_include_directories(quadtune_problems PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(quadtune_problems PUBLIC quadtune::core quadtune::optim)
