# CMake generated Testfile for 
# Source directory: /work/main/tests/problems
# Build directory: /work/main/build2/tests/problems
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build2/tests/problems/problems_tests[1]_include.cmake")
