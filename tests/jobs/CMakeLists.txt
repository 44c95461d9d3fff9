# jobs/: the config fingerprint against published test vectors, the tuning
# set-up every caller shares.
quadtune_add_test(jobs_tests SOURCES digest_test.cc tuning_setup_test.cc LIBS quadtune::jobs)
