# jobs/: the config fingerprint against published test vectors, the tuning
# set-up every caller shares, the sweep and compare jobs through their
# callbacks.
quadtune_add_test(jobs_tests SOURCES digest_test.cc tuning_setup_test.cc sweep_test.cc
  compare_test.cc evaluate_test.cc LIBS quadtune::jobs)
