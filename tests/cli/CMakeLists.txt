quadtune_add_test(cli_tests
  SOURCES simulate_command_test.cc tune_command_test.cc sweep_command_test.cc
          compare_command_test.cc plot_command_test.cc bad_configs_test.cc bench_command_test.cc
          reliability_test.cc reports_test.cc refusals_test.cc checkpoint_test.cc
          round_trip_test.cc input_bounds_test.cc metrics_record_test.cc requirements_test.cc
          early_stop_cli_test.cc
  LIBS quadtune::cli
  # Its tests run tunings, sweeps and comparisons: the suite's longest, first.
  COST 10)
# The binary tests run the executable.
add_dependencies(cli_tests quadtune)

# The command line's values (paths, names, counts, --threads 0) through the executable.
quadtune_add_test(cli_command_line_tests SOURCES command_line_test.cc LIBS quadtune::cli)
add_dependencies(cli_command_line_tests quadtune)

# quadtune sweep and tune under `mpirun -n 2` against one process, and a rank
# that dies (mpi_test.sh); skipped, with a message, without MPI.
if(QUADTUNE_WITH_MPI)
  set(quadtune_mpiexec ${MPIEXEC_EXECUTABLE})
else()
  set(quadtune_mpiexec "")
endif()
foreach(mode sweep tune rank-dies)
  add_test(NAME mpi.${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.sh ${mode} $<TARGET_FILE:quadtune> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_${mode} "${quadtune_mpiexec}")
  # Open MPI keeps allocations to process exit by design; LeakSanitizer
  # would report them under the debug preset, so leak checking is off for
  # these runs only (address and UB checks stay on).
  set_tests_properties(mpi.${mode} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL ON
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:detect_stack_use_after_return=1")
endforeach()

# cli/io: the config fingerprint against published test vectors, the Table
# behind every report table, the number formats.
quadtune_add_test(cli_io_tests SOURCES table_test.cc tune_summary_test.cc
  sweep_report_test.cc compare_report_test.cc
  LIBS quadtune::cli)

# Output folders through the executable: one writer per folder (a real race
# of two runs), the checks of every write target before the work, the order
# and messages of writes on a full disk; the flag of a first generation that
# is all capped costs.
quadtune_add_test(cli_output_tests SOURCES output_folder_test.cc flat_search_test.cc
  LIBS quadtune::cli COST 5)
add_dependencies(cli_output_tests quadtune)
