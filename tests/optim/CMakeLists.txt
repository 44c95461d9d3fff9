# Tests for optim/: one executable for the module, each test discovered.
quadtune_add_test(quadtune_optim_test
  SOURCES
    benchmark_functions_test.cc
    budget_test.cc
    cmaes_test.cc
    ipopt_minimizer_test.cc
    minimize_test.cc
    nlopt_minimizer_test.cc
    parallel_for_test.cc
    problem_test.cc
    pso_test.cc
    random_search_test.cc
    transform_test.cc
  LIBS quadtune::optim)
