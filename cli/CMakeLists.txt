# The quadtune executable and the library behind it (commands, writers,
# MPI), which the CLI tests link.
add_library(quadtune_cli
  bench_command.cc
  reference_tuning.cc
  robustness.cc
  checkpoint.cc
  compare_command.cc
  interrupt.cc
  mpi_context.cc
  mpi_batch_problem.cc
  mpi_work_queue.cc
  plot_command.cc
  progress.cc
  sha256.cc
  sweep_command.cc
  tune_command.cc
  evaluate_command.cc
  gac_metrics.cc
  metrics_json.cc
  roac_metrics.cc
  output.cc
  simulate_command.cc
)
add_library(quadtune::cli ALIAS quadtune_cli)
target_include_directories(quadtune_cli PUBLIC ${PROJECT_SOURCE_DIR})
set_source_files_properties(bench_command.cc PROPERTIES
  COMPILE_DEFINITIONS "QUADTUNE_DEFAULT_CONFIG_DIR=\"${PROJECT_SOURCE_DIR}/configs\"")
target_link_libraries(quadtune_cli PUBLIC quadtune::config nlohmann_json::nlohmann_json)
# MPI stays inside mpi_context.cc: only that file sees mpi.h.
if(QUADTUNE_WITH_MPI)
  target_link_libraries(quadtune_cli PRIVATE MPI::MPI_CXX)
  set_source_files_properties(mpi_context.cc PROPERTIES COMPILE_DEFINITIONS QUADTUNE_WITH_MPI)
endif()

add_executable(quadtune main.cc)
if(QUADTUNE_WITH_MPI)
  # MPI first on the link line: Ipopt pulls in MUMPS's sequential build, which
  # exports stub MPI_Init, MPI_Comm_rank and MPI_Finalize, and the library
  # loaded first wins (mpi_context.cc checks the ranks at start).
  target_link_libraries(quadtune PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(quadtune PRIVATE quadtune_cli CLI11::CLI11)
set_target_properties(quadtune PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS quadtune RUNTIME DESTINATION bin)
