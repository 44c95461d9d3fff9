# CMake generated Testfile for 
# Source directory: /work/main/tests/core
# Build directory: /work/main/build2/tests/core
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build2/tests/core/core_tests[1]_include.cmake")
include("/work/main/build2/tests/core/gac_tests[1]_include.cmake")
include("/work/main/build2/tests/core/roac_tests[1]_include.cmake")
include("/work/main/build2/tests/core/roac_config_tests[1]_include.cmake")
include("/work/main/build2/tests/core/lanes_tests[1]_include.cmake")
include("/work/main/build2/tests/core/gac_simulation_tests[1]_include.cmake")
include("/work/main/build2/tests/core/roac_scenarios_tests[1]_include.cmake")
include("/work/main/build2/tests/core/metrics_record_tests[1]_include.cmake")
include("/work/main/build2/tests/core/pd_so3_tests[1]_include.cmake")
