# Test helpers shared by every suite (tests/testing/).
add_library(quadtune_testing INTERFACE)
target_include_directories(quadtune_testing INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(quadtune_testing INTERFACE GTest::gtest GTest::gmock GTest::gtest_main Eigen3::Eigen)

# quadtune_add_test(NAME SOURCES... LIBS ... [COST C]): one executable per
# suite, discovered test by test so ctest reports each. COST (default 0) is
# ctest's scheduling hint for a tree that has not run its tests yet (a clean
# clone, CI): under --parallel the costlier tests start first, so that one
# long test does not start last and leave the other cores idle; once
# Testing/Temporary/CTestCostData.txt exists, ctest uses measured times.
function(quadtune_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;LIBS" ${ARGN})
  if(NOT DEFINED ARG_COST)
    set(ARG_COST 0)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE quadtune_testing ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE QUADTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             QUADTUNE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "QUADTUNE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" COST ${ARG_COST})
endfunction()

add_subdirectory(core)
add_subdirectory(optim)
add_subdirectory(problems)
add_subdirectory(config)
add_subdirectory(jobs)
add_subdirectory(bench)
add_subdirectory(cli)
add_subdirectory(package)
