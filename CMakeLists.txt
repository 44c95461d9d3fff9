cmake_minimum_required(VERSION 3.25)
project(quadtune VERSION 0.1.0 LANGUAGES CXX)

# quadtune: offline gain tuning for nonlinear quadrotor attitude controllers.
# Targets, one per module (dependencies point one way):
#   quadtune::core      plant, SO(3), integrators, controllers, cost (no optimisers, no files)
#   quadtune::optim     Minimize interface, PSO, NLopt and Ipopt adapters (no quadrotors)
#   quadtune::problems  tuning problems tying a scenario and a controller to optim
#   quadtune::config    the config readers: YAML, extends and --set to typed specs
#   quadtune            the CLI executable (commands, writers, MPI)
# `cmake --install` installs the executable and, as the package
# find_package(quadtune CONFIG), the first four (cmake/quadtunePackage.cmake).

option(QUADTUNE_NATIVE "Compile with -march=native (off for portable binaries)" ON)
option(QUADTUNE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUADTUNE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(QUADTUNE_BUILD_BENCH "Build the Google Benchmark programs" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# Bit-for-bit reproducibility: no fused multiply-add contraction chosen by the
# compiler, so the scalar path and SIMD lanes round identically.
add_compile_options(-ffp-contract=off -Wall -Wextra -Wno-unused-parameter)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation.
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(QUADTUNE_NATIVE)
  add_compile_options(-march=native)
endif()
if(QUADTUNE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED CONFIG)
# core/simd.h includes <xsimd/xsimd.hpp>: a public dependency of quadtune::core.
find_package(xsimd 8 REQUIRED CONFIG)
include(${PROJECT_SOURCE_DIR}/cmake/quadtuneXtlShim.cmake)
find_package(NLopt 2.7 REQUIRED CONFIG)
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(yaml-cpp 0.7 REQUIRED CONFIG)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# The prefix is quadtune's own, so that the package config (which recreates
# this target for consumers' link lines) sets no IPOPT_* variables of theirs.
pkg_check_modules(QUADTUNE_IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)
# Sweeps and tunings spread over ranks under mpirun (docs/scaling.md). On when
# MPI is found; off, the same commands run in one process.
find_package(MPI COMPONENTS CXX)
option(QUADTUNE_WITH_MPI "Run sweeps and tunings on several ranks under mpirun" ${MPI_CXX_FOUND})
if(QUADTUNE_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "QUADTUNE_WITH_MPI is ON but no MPI (C++) was found: install libopenmpi-dev or turn it OFF")
endif()

# The Python module (python/, docs/python.md), for Debian's own interpreter
# unless Python_EXECUTABLE names another: on when pybind11 and that
# interpreter's headers are found.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG)
endif()
if(pybind11_FOUND AND Python_FOUND AND NOT QUADTUNE_SANITIZE)
  set(quadtune_python_default ON)
else()
  set(quadtune_python_default OFF)
endif()
option(QUADTUNE_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev)" ${quadtune_python_default})
if(QUADTUNE_BUILD_PYTHON)
  if(NOT pybind11_FOUND OR NOT Python_FOUND)
    message(FATAL_ERROR "QUADTUNE_BUILD_PYTHON is ON but pybind11 or the Python headers were not found: install pybind11-dev and python3-dev, or turn it OFF")
  endif()
  # The libraries are static and end up inside the module, a shared object.
  # -fno-semantic-interposition keeps GCC inlining across functions as it
  # does without -fPIC (nothing here is meant to be interposed).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
  # The interpreter's own package folder, relative to the install prefix, so
  # that `cmake --install` with the default prefix (/usr/local) puts the
  # package where that interpreter looks: on Debian (scheme posix_local)
  # lib/python3.X/dist-packages, which /usr/bin/python3 has on sys.path; for
  # another interpreter its lib/python3.X/site-packages. Under another prefix
  # P, PYTHONPATH=P/<this> imports it.
  if(NOT DEFINED QUADTUNE_PYTHON_INSTALL_DIR)
    execute_process(
      COMMAND ${Python_EXECUTABLE} -c
        "import os, sys, sysconfig; s = sysconfig.get_default_scheme(); p = sysconfig.get_path('platlib', s); b = sys.prefix + '/local' if s == 'posix_local' else sysconfig.get_config_var('platbase'); print(os.path.relpath(p, b))"
      OUTPUT_VARIABLE quadtune_site OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(QUADTUNE_PYTHON_INSTALL_DIR ${quadtune_site} CACHE STRING
      "Where cmake --install puts the quadtune package, relative to the prefix")
  endif()
endif()

# The library modules' headers are included as "quadtune/<module>/...",
# in the tree as they are from an installed prefix (P/include/quadtune/...),
# so that a consumer's include path holds the project's name, not generic
# top-level names (core/, config/). In the build tree the name is a folder
# of links, one per module, to the source folders.
set(QUADTUNE_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
set(QUADTUNE_LIBRARY_MODULES core optim problems config jobs)
file(MAKE_DIRECTORY ${QUADTUNE_INCLUDE_DIR}/quadtune)
foreach(module ${QUADTUNE_LIBRARY_MODULES})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${module} ${QUADTUNE_INCLUDE_DIR}/quadtune/${module}
       SYMBOLIC)
endforeach()

add_subdirectory(core)
add_subdirectory(optim)
add_subdirectory(problems)
add_subdirectory(config)
add_subdirectory(jobs)
# The installable CMake package: the four libraries, their headers and
# quadtuneConfig.cmake (docs/architecture.md, examples/cpp/).
include(${PROJECT_SOURCE_DIR}/cmake/quadtunePackage.cmake)
add_subdirectory(bench)
add_subdirectory(cli)

if(QUADTUNE_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()

# After tests/, so that enable_testing() is in force for its pytest ctest.
if(QUADTUNE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
