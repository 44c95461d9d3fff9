# The Python module `quadtune` (docs/python.md): pybind11 bindings over the
# same libraries the CLI links, built into build/python/quadtune/ next to
# the package's pure-Python files, so that PYTHONPATH=build/python imports
# it from the build tree, and installed into the interpreter's site-packages.
#
# The interpreter is Debian's own (/usr/bin/python3), the one python3-numpy
# and python3-pytest serve: another python3 may come first on PATH (a
# pyenv build without numpy), and a module built for it would not import.
# Set Python_EXECUTABLE to build for another interpreter.

# A sanitizer build cannot be loaded into an uninstrumented interpreter.
if(QUADTUNE_SANITIZE)
  message(STATUS "quadtune: the Python module is not built with QUADTUNE_SANITIZE")
  return()
endif()

set(QUADTUNE_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/quadtune)
file(GLOB quadtune_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/quadtune/*.py)

pybind11_add_module(quadtune_python MODULE bindings.cc)
set_target_properties(quadtune_python PROPERTIES
  OUTPUT_NAME _quadtune
  LIBRARY_OUTPUT_DIRECTORY ${QUADTUNE_PYTHON_PACKAGE_DIR})
target_link_libraries(quadtune_python PRIVATE quadtune::jobs)
# The package's .py files beside the extension, copied whenever they change.
add_custom_target(quadtune_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${QUADTUNE_PYTHON_PACKAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${quadtune_python_sources} ${QUADTUNE_PYTHON_PACKAGE_DIR}
  DEPENDS ${quadtune_python_sources}
  COMMENT "quadtune: Python package files")
add_dependencies(quadtune_python quadtune_python_files)

# QUADTUNE_PYTHON_INSTALL_DIR: set in the top-level CMakeLists.txt.
install(TARGETS quadtune_python LIBRARY DESTINATION ${QUADTUNE_PYTHON_INSTALL_DIR}/quadtune)
install(FILES ${quadtune_python_sources} DESTINATION ${QUADTUNE_PYTHON_INSTALL_DIR}/quadtune)

# tests/python (pytest) as one ctest, so scripts/test runs it: pytest exits 5
# when it collects no test, which ctest counts as a failure like any other.
if(QUADTUNE_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_tests PROPERTIES
    LABELS python TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;QUADTUNE_SOURCE_DIR=${PROJECT_SOURCE_DIR};QUADTUNE_BINARY=$<TARGET_FILE:quadtune>")
endif()
