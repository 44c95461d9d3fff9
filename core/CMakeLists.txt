# quadtune::core: the plant, SO(3), integrators, controllers and the cost.
# Knows nothing of optimisers or files.
add_library(quadtune_core
  concepts.cc cost.cc cvode_integrator.cc design_model_plant.cc disturbance.cc format.cc
  gac_lyapunov_bound.cc measurement_model.cc parameter_schedule.cc plant_base.cc
  quadrotor_plant.cc rigid_body_plant.cc roac_controller.cc rotors.cc scenario.cc
  scenario_set.cc signal.cc signal_table.cc simulation_options.cc vehicle.cc
)
add_library(quadtune::core ALIAS quadtune_core)
# Includes name the project first ("quadtune/core/...h"), here (the link
# folder of the top-level CMakeLists.txt) and once installed
# (P/include/quadtune/core/...h; cmake/quadtunePackage.cmake).
target_include_directories(quadtune_core PUBLIC
  $<BUILD_INTERFACE:${QUADTUNE_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(quadtune_core PROPERTIES EXPORT_NAME core)
target_link_libraries(quadtune_core
  PUBLIC Eigen3::Eigen xsimd
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
