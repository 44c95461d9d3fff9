# A program of one's own on the installed quadtune package: build quadtune,
# `cmake --install build --prefix P`, then
#
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=P -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-example
#
# Nothing here refers to quadtune's source tree: the headers, the libraries
# and the flags they need all come from find_package (README.md).
cmake_minimum_required(VERSION 3.25)
project(quadtune_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(quadtune 0.1 CONFIG REQUIRED)

# Loads a run config and tunes its gains through the tuning job (jobs -> config
# -> problems -> optim).
add_executable(tune_config tune_config.cc)
target_link_libraries(tune_config PRIVATE quadtune::jobs)

# An optim::Problem of its own, minimised with PSO and then Nelder-Mead.
add_executable(custom_problem custom_problem.cc)
target_link_libraries(custom_problem PRIVATE quadtune::optim)
