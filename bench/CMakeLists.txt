# The benchmark harness of `quadtune bench` and pagmo_bench (harness.h):
# built always, since the CLI's bench command runs it.
add_library(quadtune_bench_harness harness.cc scaling.cc stop_limit.cc)
add_library(quadtune::bench_harness ALIAS quadtune_bench_harness)
target_include_directories(quadtune_bench_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(quadtune_bench_harness PUBLIC quadtune::jobs)

if(NOT QUADTUNE_BUILD_BENCH)
  return()
endif()
find_package(benchmark CONFIG REQUIRED)

# Benchmarks (Google Benchmark). `quadtune bench` reports the headline
# figures as ratios in one run; these programs profile one at a time.
add_executable(simulation_bench simulation_bench.cc)
target_link_libraries(simulation_bench PRIVATE quadtune::config benchmark::benchmark)
target_compile_definitions(simulation_bench PRIVATE QUADTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# pagmo2 is optional and for benchmarking only: its pso_gen with thread_bfe
# on the same cost is compared only where libpagmo-dev is installed.
find_package(Pagmo QUIET)
if(Pagmo_FOUND)
  message(STATUS "pagmo2 found: building pagmo_bench")
  add_executable(pagmo_bench pagmo_bench.cc)
  # bench/harness.h: the reference tuning of `quadtune bench`.
  target_link_libraries(pagmo_bench PRIVATE quadtune::bench_harness Pagmo::pagmo)
  target_compile_definitions(pagmo_bench PRIVATE QUADTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # quadtune's CMA-ES beside pagmo's cmaes on test functions
  # (scripts/cmaes_peer.py, results/cmaes_peer/).
  add_executable(cmaes_peer cmaes_peer.cc cmaes_peer_pagmo.cc)
  target_include_directories(cmaes_peer PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(cmaes_peer PRIVATE quadtune::optim Pagmo::pagmo)
  # pagmo's Eigen members must be allocated as the library frees them
  # (cmaes_peer_pagmo.cc): that file is built for generic x86-64.
  set_source_files_properties(cmaes_peer_pagmo.cc PROPERTIES COMPILE_OPTIONS "-march=x86-64;-mtune=generic")
else()
  message(STATUS "pagmo2 not found: no pagmo comparison (bench reports pagmo_ratio: null)")
endif()

# Flops per closed-loop step, counted on an instrumented scalar type (no
# hardware counters needed); `quadtune bench` runs it as a child.
add_executable(flop_count flop_count.cc)
target_link_libraries(flop_count PRIVATE quadtune::config)
target_compile_definitions(flop_count PRIVATE QUADTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
