# CMake generated Testfile for 
# Source directory: /work/main/tests/cli
# Build directory: /work/main/build2/tests/cli
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build2/tests/cli/cli_tests[1]_include.cmake")
include("/work/main/build2/tests/cli/cli_io_tests[1]_include.cmake")
add_test([=[mpi.sweep]=] "bash" "/work/main/tests/cli/mpi_test.sh" "sweep" "/work/main/build2/quadtune" "/work/main" "/work/main/build2/tests/cli/mpi_sweep" "/usr/bin/mpiexec")
set_tests_properties([=[mpi.sweep]=] PROPERTIES  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:detect_stack_use_after_return=1" RUN_SERIAL "ON" SKIP_RETURN_CODE "77" TIMEOUT "600" _BACKTRACE_TRIPLES "/work/main/tests/cli/CMakeLists.txt;18;add_test;/work/main/tests/cli/CMakeLists.txt;0;")
add_test([=[mpi.tune]=] "bash" "/work/main/tests/cli/mpi_test.sh" "tune" "/work/main/build2/quadtune" "/work/main" "/work/main/build2/tests/cli/mpi_tune" "/usr/bin/mpiexec")
set_tests_properties([=[mpi.tune]=] PROPERTIES  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:detect_stack_use_after_return=1" RUN_SERIAL "ON" SKIP_RETURN_CODE "77" TIMEOUT "600" _BACKTRACE_TRIPLES "/work/main/tests/cli/CMakeLists.txt;18;add_test;/work/main/tests/cli/CMakeLists.txt;0;")
add_test([=[mpi.rank-dies]=] "bash" "/work/main/tests/cli/mpi_test.sh" "rank-dies" "/work/main/build2/quadtune" "/work/main" "/work/main/build2/tests/cli/mpi_rank-dies" "/usr/bin/mpiexec")
set_tests_properties([=[mpi.rank-dies]=] PROPERTIES  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:detect_stack_use_after_return=1" RUN_SERIAL "ON" SKIP_RETURN_CODE "77" TIMEOUT "600" _BACKTRACE_TRIPLES "/work/main/tests/cli/CMakeLists.txt;18;add_test;/work/main/tests/cli/CMakeLists.txt;0;")
