# quadtune::jobs: what a user runs, as functions of typed options that return
# typed reports: simulate, tune (with resume and checkpoints), evaluate,
# sweep and compare, the robustness analysis of a tuning, and the files a
# job's result is written as (result.json, metrics.json, evaluate.json,
# checkpoint.json). The CLI (cli/), the Python module and the benchmarks call
# it; it knows no flags and no terminal. Work spread over processes enters
# as the Ranks interface (ranks.h), so MPI stays in the CLI.
add_library(quadtune_jobs
  batch_problem.cc checkpoint.cc compare.cc controller_metrics.cc digest.cc evaluate.cc
  metrics_json.cc numbers.cc ranks.cc robustness.cc simulate.cc sweep.cc tune.cc tune_result.cc
  tuning_progress.cc tuning_setup.cc version.cc work_queue.cc
)
add_library(quadtune::jobs ALIAS quadtune_jobs)
# Includes name the project first ("quadtune/jobs/...h"), here (the link
# folder of the top-level CMakeLists.txt) and once installed
# (P/include/quadtune/jobs/...h; cmake/quadtunePackage.cmake).
target_include_directories(quadtune_jobs PUBLIC
  $<BUILD_INTERFACE:${QUADTUNE_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(quadtune_jobs PROPERTIES EXPORT_NAME jobs)
# nlohmann_json is PUBLIC: the reports' file forms (result.json, ...) are
# JSON values in the headers.
target_link_libraries(quadtune_jobs PUBLIC quadtune::config nlohmann_json::nlohmann_json)
# The version is set on version.cc alone, so no consumer compiles with it.
set_source_files_properties(version.cc PROPERTIES
  COMPILE_DEFINITIONS "QUADTUNE_VERSION=\"${PROJECT_VERSION}\"")
