# The installed package, from the outside: install this build tree to a
# prefix under the build directory, then configure, build and run
# examples/cpp against it with find_package(quadtune CONFIG REQUIRED)
# (install_and_consume.cmake says what is checked). Label `package`:
# `ctest -LE package` leaves it out; it runs by default.
#
# Not under the sanitizers (the debug preset): it checks the installation,
# the exported flags and the consumer's numbers, which the Release suite
# already does, and the sanitizers would only rerun the libraries' code that
# the other suites cover under them.
if(QUADTUNE_SANITIZE)
  return()
endif()

add_test(NAME package.install_and_consume
         COMMAND ${CMAKE_COMMAND}
                 -DQUADTUNE_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DQUADTUNE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_and_consume
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DNATIVE=${QUADTUNE_NATIVE}
                 "-DPREFIX_PATH=${CMAKE_PREFIX_PATH}"
                 "-DPYTHON=$<$<BOOL:${QUADTUNE_BUILD_PYTHON}>:${Python_EXECUTABLE}>"
                 "-DPYTHON_INSTALL_DIR=${QUADTUNE_PYTHON_INSTALL_DIR}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
# It installs what the whole tree built: the four libraries, quadtune and
# the Python package.
set_tests_properties(package.install_and_consume PROPERTIES LABELS package TIMEOUT 600)
