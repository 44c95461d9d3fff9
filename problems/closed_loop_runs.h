// The two things every controller's problems/ file does with its closed loop,
// written once: simulate the scenario, and linearise at its initial state.
// `with_loop(f)` builds the controller's plant and controller for the
// scenario and returns f(plant, controller) (WithRoacLoop, WithGacLoop, ...).
#pragma once

#include <Eigen/Core>

#include "quadtune/core/linearize.h"
#include "quadtune/core/scenario.h"
#include "quadtune/core/simulator.h"

namespace quadtune::internal {

template <class WithLoop>
SimulationResult SimulateClosedLoop(const Scenario& scenario, const SimulationOptions& options,
                                    StepObserver* observer, WithLoop&& with_loop) {
  return with_loop([&](const auto& plant, const auto& controller) {
    return Simulate(plant, controller, scenario.references, scenario.initial, options,
                    scenario.measurement, observer, scenario.signal_table.get());
  });
}

template <class WithLoop>
Eigen::MatrixXd LinearizeScenarioLoop(const Scenario& scenario, WithLoop&& with_loop) {
  return with_loop([&](const auto& plant, const auto& controller) {
    return LinearizeClosedLoop(plant, controller, scenario.references, scenario.initial);
  });
}

}  // namespace quadtune::internal
