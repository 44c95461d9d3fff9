# quadtune::optim: the generic optimiser layer (Problem interface, batch
# evaluation on a thread pool, parameter transforms, PSO, CMA-ES, random search and
# the NLopt and Ipopt adapters behind one Minimize). Knows nothing about
# quadrotors. NLopt and Ipopt are linked PRIVATE: only nlopt_minimizer.cc and
# ipopt_minimizer.cc include their headers.
add_library(quadtune_optim
  benchmark_functions.cc cmaes.cc ipopt_minimizer.cc minimize.cc nlopt_minimizer.cc parallel_for.cc
  problem.cc pso.cc random_search.cc result.cc run_tracker.cc transform.cc
)
add_library(quadtune::optim ALIAS quadtune_optim)
# Includes name the project first ("quadtune/optim/...h"), here (the link
# folder of the top-level CMakeLists.txt) and once installed
# (P/include/quadtune/optim/...h; cmake/quadtunePackage.cmake).
target_include_directories(quadtune_optim PUBLIC
  $<BUILD_INTERFACE:${QUADTUNE_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(quadtune_optim PROPERTIES EXPORT_NAME optim)
target_link_libraries(quadtune_optim
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE NLopt::nlopt PkgConfig::QUADTUNE_IPOPT)
