// Runs one scenario with one controller: builds the plant and the controller
// from their specs and calls the simulator with the right template arguments.
#pragma once

#include <Eigen/Core>

#include "quadtune/core/scenario.h"
#include "quadtune/core/simulation_options.h"
#include "quadtune/problems/controller_spec.h"

namespace quadtune {

class StepObserver;  // core/simulator.h

// `options` replaces scenario.simulation (so a caller can turn recording on
// or shorten the horizon without copying the scenario). `observer`, when
// given, sees every step's trajectory row (core/simulator.h StepObserver).
SimulationResult SimulateScenario(const Scenario& scenario, const ControllerSpec& controller,
                                  const SimulationOptions& options,
                                  StepObserver* observer = nullptr);
// The closed-loop Jacobian (plant + controller states) at `at`, the
// scenario with its initial condition replaced: hover at the z reference with
// level attitude and no disturbance, for gain tables (core/linearize.h).
Eigen::MatrixXd LinearizeAtHover(const Scenario& scenario, const ControllerSpec& controller);

inline SimulationResult SimulateScenario(const Scenario& scenario,
                                         const ControllerSpec& controller) {
  return SimulateScenario(scenario, controller, scenario.simulation);
}

}  // namespace quadtune
