# Tests for problems/: the cost engine, the gain layout, TuningProblem and
# the run metrics (RunMetrics, StepStatistics) and the requirements.
# Links only the module (and, through it, core and optim).
quadtune_add_test(problems_tests
  SOURCES cost_evaluator_test.cc gains_test.cc tuning_problem_test.cc run_metrics_test.cc
          step_statistics_test.cc pd_so3_spec_test.cc requirement_test.cc
  LIBS quadtune::problems)

# Exact early stopping: the cost bound, stopped records, and bit-identical
# optimiser results with stopping on and off (the shipped configs).
quadtune_add_test(early_stop_tests
  SOURCES early_stop_test.cc
  LIBS quadtune::problems quadtune::config quadtune::optim)

# Gain tolerance in the objective: members, aggregation by hand,
# bit-identity over threads and lanes, exact early stopping.
quadtune_add_test(gain_tolerance_tests
  SOURCES gain_tolerance_test.cc
  LIBS quadtune::problems quadtune::config quadtune::optim)

# Scenario signal tables: the same bits with and without them, on the
# shipped configs' runs and lanes and on a PSO tuning.
quadtune_add_test(signal_table_tests
  SOURCES signal_table_tuning_test.cc
  LIBS quadtune::problems quadtune::config quadtune::optim)

# CMA-ES on a shipped tuning: bit-identical at any thread count and lane width.
quadtune_add_test(cmaes_tuning_tests
  SOURCES cmaes_tuning_test.cc
  LIBS quadtune::problems quadtune::config quadtune::optim)
