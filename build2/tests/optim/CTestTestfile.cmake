# CMake generated Testfile for 
# Source directory: /work/main/tests/optim
# Build directory: /work/main/build2/tests/optim
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build2/tests/optim/quadtune_optim_test[1]_include.cmake")
