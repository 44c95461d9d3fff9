# bench/loglog_fit.h, header-only: the suite links nothing of quadtune's.
quadtune_add_test(bench_tests SOURCES loglog_fit_test.cc)
