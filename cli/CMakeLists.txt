# The quadtune executable and the library behind it (commands, writers,
# MPI), which the CLI tests link.
add_library(quadtune_cli
  commands/bench.cc commands/check.cc commands/compare.cc commands/evaluate.cc commands/plot.cc
  commands/simulate.cc commands/sweep.cc commands/tune.cc interrupt.cc
  io/compare_report.cc io/evaluate_report.cc
  io/output.cc io/process.cc io/progress.cc io/sweep_report.cc io/table.cc io/tune_report.cc
  mpi/context.cc
)
add_library(quadtune::cli ALIAS quadtune_cli)
target_include_directories(quadtune_cli PUBLIC ${PROJECT_SOURCE_DIR})
# io/process.cc starts a program in another working directory through
# posix_spawn where the C library can (glibc >= 2.29), with fork otherwise.
include(CheckCXXSymbolExists)
set(CMAKE_REQUIRED_DEFINITIONS -D_GNU_SOURCE)
check_cxx_symbol_exists(posix_spawn_file_actions_addchdir_np spawn.h QUADTUNE_HAVE_SPAWN_CHDIR)
unset(CMAKE_REQUIRED_DEFINITIONS)
set_source_files_properties(io/process.cc PROPERTIES
  COMPILE_DEFINITIONS "QUADTUNE_HAVE_SPAWN_CHDIR=$<BOOL:${QUADTUNE_HAVE_SPAWN_CHDIR}>")
set_source_files_properties(commands/bench.cc PROPERTIES
  COMPILE_DEFINITIONS "QUADTUNE_DEFAULT_CONFIG_DIR=\"${PROJECT_SOURCE_DIR}/configs\"")
target_link_libraries(quadtune_cli PUBLIC quadtune::jobs PRIVATE quadtune::bench_harness)
# MPI stays inside mpi/context.cc: only that file sees mpi.h.
if(QUADTUNE_WITH_MPI)
  target_link_libraries(quadtune_cli PRIVATE MPI::MPI_CXX)
  set_source_files_properties(mpi/context.cc PROPERTIES COMPILE_DEFINITIONS QUADTUNE_WITH_MPI)
endif()

add_executable(quadtune main.cc)
if(QUADTUNE_WITH_MPI)
  # MPI first on the link line: Ipopt pulls in MUMPS's sequential build, which
  # exports stub MPI_Init, MPI_Comm_rank and MPI_Finalize, and the library
  # loaded first wins (mpi/context.cc checks the ranks at start).
  target_link_libraries(quadtune PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(quadtune PRIVATE quadtune_cli CLI11::CLI11)
set_target_properties(quadtune PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS quadtune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
