// One simulation entry point per adaptive controller, each in its own file
// (simulate_roac.cc, simulate_gac.cc), so that each controller chooses its
// plant (full, design model, attitude-only rigid body) and template arguments.
#pragma once

#include <Eigen/Core>

#include "quadtune/core/scenario.h"
#include "quadtune/problems/gac_spec.h"
#include "quadtune/problems/roac_spec.h"

namespace quadtune {

class StepObserver;  // core/simulator.h

// The closed-loop Jacobians at the scenario's initial state (core/linearize.h).
Eigen::MatrixXd LinearizeRoac(const Scenario& scenario, const RoacSpec& spec);
Eigen::MatrixXd LinearizeGac(const Scenario& scenario, const GacSpec& spec);

SimulationResult SimulateRoac(const Scenario& scenario, const RoacSpec& spec,
                              const SimulationOptions& options, StepObserver* observer = nullptr);
// The controller's nominal inertia diag(Ixx, Iyy, Izz), as GAC's bound uses it.
Mat3<double> DiagonalInertia(const VehicleParams& p);
SimulationResult SimulateGac(const Scenario& scenario, const GacSpec& spec,
                             const SimulationOptions& options, StepObserver* observer = nullptr);

}  // namespace quadtune
