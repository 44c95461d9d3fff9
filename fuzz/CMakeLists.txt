# The libFuzzer build of the config loader: a separate project (clang only)
# that builds the quadtune libraries with coverage instrumentation,
# AddressSanitizer and UndefinedBehaviorSanitizer. fuzz/run builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(quadtune_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(QUADTUNE_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(QUADTUNE_BUILD_BENCH OFF CACHE BOOL "" FORCE)
# The Python module is not fuzzed (and a sanitized module could not load).
set(QUADTUNE_BUILD_PYTHON OFF CACHE BOOL "" FORCE)
set(QUADTUNE_NATIVE OFF CACHE BOOL "" FORCE)
# Sanitizers here, not through QUADTUNE_SANITIZE: libFuzzer's coverage
# instrumentation goes on every quadtune object, and UB aborts (a finding).
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)

add_subdirectory(.. quadtune)

add_executable(config_fuzzer config_fuzzer.cc)
target_link_libraries(config_fuzzer PRIVATE quadtune::config)
target_link_options(config_fuzzer PRIVATE -fsanitize=fuzzer)
