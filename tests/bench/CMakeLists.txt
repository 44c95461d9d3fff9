# bench/loglog_fit.h, header-only: this suite links nothing of quadtune's.
quadtune_add_test(bench_tests SOURCES loglog_fit_test.cc)

# bench/stop_limit.h: the replay of a short tuning under other stop rules.
quadtune_add_test(stop_limit_tests SOURCES stop_limit_test.cc LIBS quadtune::bench_harness)
