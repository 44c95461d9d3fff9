# Test helpers shared by every suite (tests/testing/).
add_library(quadtune_testing INTERFACE)
target_include_directories(quadtune_testing INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(quadtune_testing INTERFACE GTest::gtest GTest::gmock GTest::gtest_main Eigen3::Eigen)

# quadtune_add_test(NAME SOURCES... LIBS ...): one executable per suite,
# discovered test by test so ctest reports each.
function(quadtune_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE quadtune_testing ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE QUADTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             QUADTUNE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "QUADTUNE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(core)
add_subdirectory(optim)
add_subdirectory(problems)
add_subdirectory(config)
add_subdirectory(bench)
add_subdirectory(cli)
add_subdirectory(package)
